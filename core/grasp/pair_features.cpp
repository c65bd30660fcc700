#include "core/grasp/pair_features.h"

#include <algorithm>
#include <cmath>

namespace dk {

namespace {

double safeAcos(double x) { return std::acos(std::clamp(x, -1.0, 1.0)); }

// χ of spec §8 (v): among CC_2, CC_3 at P and Q the value of largest magnitude (ties: the
// first in that order), or the literal signed maximum.
double chiOf(const GraspField& f, int p, int q, bool literal) {
  const double values[4] = {f.cc2[p], f.cc3[p], f.cc2[q], f.cc3[q]};
  double chosen = values[0];
  for (double v : values)
    if (literal ? v > chosen : std::abs(v) > std::abs(chosen)) chosen = v;
  return chosen;
}

}  // namespace

double frictionHalfAngle(const QualityOptions& o) { return std::atan(o.mu); }

double facingAngle(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& n_p,
                   const Eigen::Vector3d& n_q) {
  const Eigen::Vector3d pq = q - p;
  const double width = pq.norm();
  const Eigen::Vector3d d = width > 0 ? Eigen::Vector3d(pq / width) : Eigen::Vector3d::Zero();
  return std::max(safeAcos(-n_p.dot(d)), safeAcos(n_q.dot(d)));
}

PairQuality evaluatePair(const GraspField& f, int p, int q, const QualityOptions& o) {
  PairQuality r;
  const Eigen::Vector3d P = f.positions.row(p), Q = f.positions.row(q);
  const Eigen::Vector3d np = f.normals.row(p), nq = f.normals.row(q);
  const Eigen::Vector3d pq = Q - P;
  const double width = pq.norm();
  const Eigen::Vector3d d = width > 0 ? Eigen::Vector3d(pq / width) : Eigen::Vector3d::Zero();
  const double theta = frictionHalfAngle(o);

  PairFeatures& x = r.features;
  x.alpha = facingAngle(P, Q, np, nq);
  const double beta = safeAcos(-np.dot(nq));  // oriented: equal normals give β = π
  x.tau = (o.strict_antipodal ? x.alpha <= theta : beta <= 2.0 * theta) && width > 0 ? 1.0 : 0.0;
  x.sigma = f.kernel[p] >= 0 && f.kernel[q] >= 0 && f.kernel[p] != f.kernel[q] ? 1.0 : 0.0;
  x.lambda = P.cross(d).norm();  // distance from O (the origin of the unit frame) to line PQ
  x.chi = chiOf(f, p, q, o.chi_literal_max);
  x.rho = std::min(f.rho[p], f.rho[q]);

  PairFactors& F = r.factors;
  F.tau = x.tau;
  F.sigma = x.sigma;
  F.alpha = std::exp(-o.a * x.alpha);
  // λ <= 1 in the unit frame (both points lie in the unit ball); clamp the rounding.
  F.lambda = o.lambda_exponential ? std::exp(-x.lambda * x.lambda)
                                  : std::max(0.0, 1.0 - x.lambda * x.lambda);
  F.chi = std::exp(-o.b * x.chi * x.chi);
  F.rho = 1.0 - std::exp(-o.c * x.rho);
  r.quality = F.tau * F.sigma * F.alpha * F.lambda * F.chi * F.rho;
  if (!f.eligible[p] || !f.eligible[q]) r.quality = 0.0;
  return r;
}

double nodeQualityBound(const GraspField& f, int p, const QualityOptions& o) {
  if (!f.eligible[p] || f.kernel[p] < 0) return 0.0;
  double chi_bound;
  if (o.chi_literal_max) {
    // χ = max(...) >= s_P, so if s_P >= 0 then χ² >= s_P²; a negative s_P bounds nothing.
    const double s = std::max(f.cc2[p], f.cc3[p]);
    chi_bound = s >= 0 ? std::exp(-o.b * s * s) : 1.0;
  } else {
    const double m = std::max(std::abs(f.cc2[p]), std::abs(f.cc3[p]));
    chi_bound = std::exp(-o.b * m * m);
  }
  return chi_bound * (1.0 - std::exp(-o.c * f.rho[p]));
}

}  // namespace dk
