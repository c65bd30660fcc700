#include "core/grasp/pair_rejections.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace dk {

namespace {

long long pairsOf(long long n) { return n * (n - 1) / 2; }

double angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// The nodes of one kernel that pass the node-level checks: the cone of their normals, their
// bounding sphere and their largest distance from O (λ <= that for any line through them).
struct KernelNodes {
  std::vector<int> nodes;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double cone = std::numbers::pi;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0, reach = 0;
  double chi = 0;  // the largest |CC_2|, |CC_3| (χ's magnitude for any pair it is part of)
};

}  // namespace

PairRejections countPairRejections(const GraspField& f, const QualityOptions& quality,
                                   const SearchOptions& search, bool pair_level) {
  const int n = static_cast<int>(f.positions.rows());
  int kernels = 0;
  for (int k : f.kernel) kernels = std::max(kernels, k + 1);
  // Node-level checks first: eligibility, then the kernel, then ρ > 0.
  std::vector<long long> eligible_in(kernels, 0);
  std::vector<KernelNodes> with_rho(kernels);
  long long eligible = 0, positive = 0;
  for (int i = 0; i < n; ++i) {
    if (!f.eligible[i] || f.kernel[i] < 0) continue;
    ++eligible;
    ++eligible_in[f.kernel[i]];
    if (f.rho[i] > 0.0) {
      ++positive;
      with_rho[f.kernel[i]].nodes.push_back(i);
    }
  }
  PairRejections r;
  r.bridging = pairsOf(n) - pairsOf(eligible);
  for (long long count : eligible_in) r.sigma += pairsOf(count);
  long long across_positive = pairsOf(positive);
  for (const KernelNodes& k : with_rho)
    across_positive -= pairsOf(static_cast<long long>(k.nodes.size()));
  r.rho = pairsOf(eligible) - r.sigma - across_positive;
  r.pair_level = pair_level;
  if (!pair_level) return r;

  for (KernelNodes& k : with_rho) {
    if (k.nodes.empty()) continue;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int i : k.nodes) {
      sum += f.normals.row(i).transpose();
      k.centre += f.positions.row(i).transpose();
    }
    k.centre /= static_cast<double>(k.nodes.size());
    for (int i : k.nodes) {
      k.radius = std::max(k.radius, (f.positions.row(i).transpose() - k.centre).norm());
      k.reach = std::max(k.reach, f.positions.row(i).norm());
      k.chi = std::max({k.chi, std::abs(f.cc2[i]), std::abs(f.cc3[i])});
    }
    if (sum.norm() <= 1e-12) continue;
    k.axis = sum.normalized();
    k.cone = 0;
    for (int i : k.nodes) k.cone = std::max(k.cone, angle(k.axis, f.normals.row(i).transpose()));
  }
  // Pair-level checks, kernel pair by kernel pair. The paper's τ needs the angle between -n_P
  // and n_Q within 2θ, and the strict τ (both facing angles within θ) implies it; that angle
  // lies within the two cones of the angle between -axis_A and axis_B, so a kernel pair beyond
  // that by a margin has τ = 0 throughout.
  const double two_theta = 2.0 * frictionHalfAngle(quality);
  constexpr double kMargin = 1e-9;
  for (int a = 0; a < kernels; ++a)
    for (int b = a + 1; b < kernels; ++b) {
      const KernelNodes& ka = with_rho[a];
      const KernelNodes& kb = with_rho[b];
      const long long count = static_cast<long long>(ka.nodes.size()) * kb.nodes.size();
      if (count == 0) continue;
      const double facing = angle(-ka.axis, kb.axis);
      if (facing - ka.cone - kb.cone > two_theta + kMargin) {
        r.tau += count;
        continue;
      }
      // Settled in bulk the other way too: τ = 1 throughout (and |PQ| > 0: the spheres are
      // apart), λ < 1 (every node strictly inside the unit ball), all within the opening.
      const double gap = (ka.centre - kb.centre).norm() - ka.radius - kb.radius;
      const bool all_facing =
          !quality.strict_antipodal && facing + ka.cone + kb.cone < two_theta - kMargin && gap > 0;
      const bool lambda_positive =
          quality.lambda_exponential || std::max(ka.reach, kb.reach) < 1.0 - kMargin;
      const bool all_narrow =
          (ka.centre - kb.centre).norm() + ka.radius + kb.radius < search.max_width - kMargin;
      // F's exponentials stay far from underflow (e^-745) and Fρ > 0.
      const double chi = std::max(ka.chi, kb.chi);
      const bool no_underflow =
          quality.c > 0.0 && quality.a * std::numbers::pi + quality.b * chi * chi < 600.0;
      if (all_facing && lambda_positive && all_narrow && no_underflow) {
        r.passed += count;
        continue;
      }
      for (int p : ka.nodes)
        for (int q : kb.nodes) {
          const PairQuality pq = evaluatePair(f, std::min(p, q), std::max(p, q), quality);
          if (pq.features.tau == 0.0) {
            ++r.tau;
          } else if (pq.factors.lambda == 0.0) {
            ++r.lambda;
          } else if ((f.positions.row(p) - f.positions.row(q)).norm() > search.max_width) {
            ++r.width;
          } else if (pq.quality == 0.0) {
            ++r.underflow;
          } else {
            ++r.passed;
          }
        }
    }
  return r;
}

std::string pairRejection(const GraspField& f, int p, int q, const PairQuality& pq, double width,
                          const SearchOptions& search) {
  if (!f.eligible[p] || !f.eligible[q] || f.kernel[p] < 0 || f.kernel[q] < 0) return "bridging";
  if (f.kernel[p] == f.kernel[q]) return "sigma";
  if (pq.features.rho == 0.0) return "rho";
  if (pq.features.tau == 0.0) return "tau";
  if (pq.factors.lambda == 0.0) return "lambda";
  if (width > search.max_width) return "width";
  if (pq.quality == 0.0) return "underflow";
  return {};
}

long long pairsCounted(const PairRejections& r) {
  return r.bridging + r.sigma + r.rho + r.tau + r.lambda + r.width + r.underflow + r.passed;
}

std::string emptyListCause(const PairRejections& r, bool wave_front_rho, bool fingers,
                           const std::string& opening) {
  const long long eligible_pairs = pairsCounted(r) - r.bridging;
  const long long across = eligible_pairs - r.sigma;
  const long long with_rho = across - r.rho;
  const long long facing = with_rho - r.tau - r.lambda - r.underflow;
  const auto of = [](long long part, long long whole) {
    return std::to_string(part) + " of " + std::to_string(whole);
  };
  if (eligible_pairs == 0)
    return "no node can be a contact (every node bridges or lies in no kernel region)";
  if (across == 0)
    return "every contact candidate lies in one kernel region (sigma = 0 for every pair)";
  if (with_rho == 0)
    return "every pair between two kernels has rho = 0 (" + of(r.rho, across) + " pairs)" +
           (wave_front_rho ? ": the kernel regions hold no complete wave-front; try --rho surface"
                           : "");
  if (facing == 0)
    return "no pair between two kernels with rho > 0 faces within the friction cone (tau = 0 "
           "for " +
           of(r.tau, with_rho) + "; try a larger --mu)";
  if (r.passed == 0)
    return "every pair that faces within the friction cone is wider than " + opening + " (" +
           of(r.width, facing) + ")";
  return fingers ? "the finger boxes collide at every one of the " + std::to_string(r.passed) +
                       " pairs that pass every other check"
                 : "no pair has F > 0";
}

}  // namespace dk
