// The pair nearest to a grasp when the search found none: what a reviewer looks at to see which
// factor of F (eq. 12) zeroed the object's best candidates.
#pragma once

#include <optional>

#include "core/grasp/grasp_search.h"
#include "core/grasp/pair_features.h"

namespace dk {

/// A pair of contacts that F rejects, and F without its zero factors.
struct RejectedPair {
  Grasp pair;                  ///< p < q and their features, factors and F (0)
  double nonzero_product = 0;  ///< the product of the factors that are not 0
};

/// Among the pairs of eligible nodes in two different kernels (σ = 1) that F rejects (F = 0),
/// the one whose nonzero factors multiply to the most (ties: lower p, then lower q); nullopt if
/// there is no such pair. At most about `max_pairs` pairs are evaluated: beyond that every
/// k-th node is taken, k as small as keeps within the budget.
std::optional<RejectedPair> closestRejectedPair(const GraspField& field,
                                                const QualityOptions& options,
                                                long long max_pairs = 2'000'000);

}  // namespace dk
