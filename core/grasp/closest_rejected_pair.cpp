#include "core/grasp/closest_rejected_pair.h"

#include <cmath>
#include <vector>

namespace dk {

std::optional<RejectedPair> closestRejectedPair(const GraspField& field,
                                                const QualityOptions& options,
                                                const SearchOptions& search, long long max_pairs) {
  std::vector<int> nodes;
  for (size_t i = 0; i < field.eligible.size(); ++i)
    if (field.eligible[i] && field.kernel[i] >= 0) nodes.push_back(static_cast<int>(i));
  // A stride over the nodes keeps a fine model's n^2 within the budget; the pairs still span
  // every kernel.
  const long long count = static_cast<long long>(nodes.size());
  size_t stride = 1;
  while (count / static_cast<long long>(stride) * (count / static_cast<long long>(stride)) / 2 >
         max_pairs)
    ++stride;
  // A pair with F > 0 outranks every pair a factor zeroed: the list is empty because of what
  // came after F, and that is what the reviewer should see.
  std::optional<RejectedPair> best;
  auto rank = [](const RejectedPair& r) {
    return std::pair(r.by != RejectedBy::kFactor, r.nonzero_product);
  };
  for (size_t i = 0; i < nodes.size(); i += stride)
    for (size_t j = i + stride; j < nodes.size(); j += stride) {
      const int p = nodes[i], q = nodes[j];
      if (field.kernel[static_cast<size_t>(p)] == field.kernel[static_cast<size_t>(q)]) continue;
      RejectedPair candidate{{p, q, evaluatePair(field, p, q, options)}, 1.0};
      const PairFactors& f = candidate.pair.quality.factors;
      for (double factor : {f.tau, f.sigma, f.alpha, f.lambda, f.chi, f.rho})
        if (factor > 0) candidate.nonzero_product *= factor;
      if (candidate.pair.quality.quality > 0) {
        candidate.nonzero_product = candidate.pair.quality.quality;
        const double width = (field.positions.row(p) - field.positions.row(q)).norm();
        candidate.by = width > search.max_width ? RejectedBy::kWidth : RejectedBy::kGripper;
      }
      if (!best || rank(candidate) > rank(*best)) best = candidate;
    }
  return best;
}

}  // namespace dk
