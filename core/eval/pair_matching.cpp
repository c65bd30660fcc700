#include "core/eval/pair_matching.h"

#include <stdexcept>
#include <string>

#include "core/model/wave_fronts.h"

namespace dk {

PairMatcher::PairMatcher(const Points& positions, const std::vector<int>& kernel,
                         const NodeNeighbors& neighbors, std::vector<NodePair> truth,
                         const MatchOptions& options)
    : positions_(positions),
      kernel_(kernel),
      truth_(std::move(truth)),
      order_(options.wave_front_order) {
  const int n = static_cast<int>(positions.rows());
  if (order_ < 0 || order_ > 100) throw std::invalid_argument("match order must be in [0, 100]");
  if (static_cast<int>(kernel.size()) != n || neighbors.rows() != n)
    throw std::invalid_argument("pair matcher: positions, kernels and graph disagree in size");
  WaveFrontWalker walker(neighbors);
  for (const NodePair& t : truth_) {
    for (int node : {t.p, t.q}) {
      if (node < 0 || node >= n)
        throw std::invalid_argument("pair matcher: node " + std::to_string(node) + " out of range");
      std::vector<signed char>& h = hops_.emplace_back(n, static_cast<signed char>(-1));
      h[node] = 0;
      walker.walk(node, [&](int order, std::span<const int> layer) {
        if (order > order_) return false;
        for (int m : layer) h[m] = static_cast<signed char>(order);
        return true;
      });
    }
  }
}

int PairMatcher::hops(int truth, int end, int node) const { return hops_[2 * truth + end][node]; }

PairMatch PairMatcher::match(int p, int q) const {
  PairMatch best;
  double best_distance = 0.0;
  const int kp = kernel_[p], kq = kernel_[q];
  if (kp < 0 || kq < 0) return best;
  auto distance = [&](int a, int b) { return (positions_.row(a) - positions_.row(b)).norm(); };
  for (int t = 0; t < truthCount(); ++t) {
    const NodePair& g = truth_[t];
    for (bool swapped : {false, true}) {
      const int g1 = swapped ? g.q : g.p, g2 = swapped ? g.p : g.q;
      if (kernel_[g1] != kp || kernel_[g2] != kq) continue;
      const double d = distance(p, g1) + distance(q, g2);
      if (best.truth >= 0 && !(d < best_distance)) continue;
      best.truth = t;
      best.swapped = swapped;
      best_distance = d;
    }
  }
  if (best.truth < 0) return best;
  const int end_p = best.swapped ? 1 : 0;
  const bool near = hops(best.truth, end_p, p) >= 0 && hops(best.truth, 1 - end_p, q) >= 0;
  best.label = near ? MatchLabel::kTruePositive : MatchLabel::kFalsePositive;
  return best;
}

void PrecisionRecall::add(MatchLabel label) {
  switch (label) {
    case MatchLabel::kTruePositive:
      ++tp;
      break;
    case MatchLabel::kFalsePositive:
      ++fp;
      break;
    case MatchLabel::kFalseNegative:
      ++fn;
      break;
  }
}

double PrecisionRecall::precision() const {
  return tp + fp > 0 ? static_cast<double>(tp) / static_cast<double>(tp + fp) : 0.0;
}

double PrecisionRecall::recall() const {
  return tp + fn > 0 ? static_cast<double>(tp) / static_cast<double>(tp + fn) : 0.0;
}

double PrecisionRecall::fMeasure() const {
  const double p = precision(), r = recall();
  return p + r > 0.0 ? 2.0 * p * r / (p + r) : 0.0;
}

}  // namespace dk
