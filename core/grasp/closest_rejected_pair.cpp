#include "core/grasp/closest_rejected_pair.h"

#include <cmath>
#include <vector>

namespace dk {

std::optional<RejectedPair> closestRejectedPair(const GraspField& field,
                                                const QualityOptions& options,
                                                long long max_pairs) {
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
  std::optional<RejectedPair> best;
  for (size_t i = 0; i < nodes.size(); i += stride)
    for (size_t j = i + stride; j < nodes.size(); j += stride) {
      const int p = nodes[i], q = nodes[j];
      if (field.kernel[static_cast<size_t>(p)] == field.kernel[static_cast<size_t>(q)]) continue;
      const PairQuality quality = evaluatePair(field, p, q, options);
      if (quality.quality > 0) continue;
      const PairFactors& f = quality.factors;
      double product = 1;
      for (double factor : {f.tau, f.sigma, f.alpha, f.lambda, f.chi, f.rho})
        if (factor > 0) product *= factor;
      if (!best || product > best->nonzero_product) best = RejectedPair{{p, q, quality}, product};
    }
  return best;
}

}  // namespace dk
