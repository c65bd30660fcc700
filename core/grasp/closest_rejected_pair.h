// The pair nearest to a grasp when the search found none: what a reviewer looks at to see which
// factor of F (eq. 12) zeroed the object's best candidates.
#pragma once

#include <optional>

#include "core/grasp/grasp_search.h"
#include "core/grasp/pair_features.h"

namespace dk {

/// What ruled the closest pair out.
enum class RejectedBy {
  kFactor,   ///< a factor of F is 0
  kWidth,    ///< F > 0, but the pair is wider than the gripper's opening
  kGripper,  ///< F > 0 within the opening: the gripper check (fingers, approach) rejected it
};

/// A pair of contacts the search rejects, and F without its zero factors.
struct RejectedPair {
  Grasp pair;                  ///< p < q and their features, factors and F
  double nonzero_product = 0;  ///< the product of the factors that are not 0 (F when F > 0)
  RejectedBy by = RejectedBy::kFactor;
};

/// The pair nearest to a grasp when the search found none, for the cause the search's counts
/// name: when some pair of eligible nodes in two different kernels (σ = 1) has F > 0 (so the
/// opening or the gripper emptied the list), the one of highest F; otherwise the one whose
/// nonzero factors multiply to the most. Ties: lower p, then lower q; nullopt if there is no
/// such pair. At most about `max_pairs` pairs are evaluated: beyond that every k-th node is
/// taken, k as small as keeps within the budget.
std::optional<RejectedPair> closestRejectedPair(const GraspField& field,
                                                const QualityOptions& options,
                                                const SearchOptions& search,
                                                long long max_pairs = 2'000'000);

}  // namespace dk
