// Why F is zero: for every candidate pair, the first check that rules it out, counted over all
// n(n-1)/2 pairs. The empty-grasp-list warning names its cause from these counts.
#pragma once

#include <string>

#include "core/grasp/grasp_search.h"

namespace dk {

/// Pairs counted under the first check, in this order, that zeroes F or rejects them. The
/// counts sum to pairs_total. The finger check is not counted: it runs only on pairs that
/// could enter a list, so `passed` still holds the pairs the fingers may reject. The
/// node-level counts (bridging, sigma, rho) are always exact and cheap; the pair-level ones
/// (tau and after) only when `pair_level`, since they walk the pairs no bound settles.
struct PairRejections {
  bool pair_level = false;  ///< tau, lambda, width, underflow and passed were counted
  long long bridging = 0;   ///< a node that cannot be a contact (bridging, or in no kernel)
  long long sigma = 0;      ///< both contacts in one kernel region (σ = 0)
  long long rho = 0;        ///< ρ(P, Q) = 0
  long long tau = 0;        ///< normals not opposed within the friction cone (τ = 0)
  long long lambda = 0;     ///< Fλ = 0 (λ >= 1)
  long long width = 0;      ///< wider than the gripper's opening
  long long underflow = 0;  ///< F below the smallest double (an exp factor with a huge a or b)
  long long passed = 0;     ///< F > 0 and within the opening
};

/// Pairs the counts cover: n(n-1)/2 when pair_level.
long long pairsCounted(const PairRejections& rejections);

/// Counts `field`'s pairs by the first check that rules each out. Exact: every pair that no
/// bound settles is evaluated with evaluatePair; a kernel pair whose normal cones cannot meet
/// within the friction cone, or whose every pair provably passes, is counted in bulk.
/// `pair_level` false: the node-level counts only (the rest 0), in O(n).
PairRejections countPairRejections(const GraspField& field, const QualityOptions& quality,
                                   const SearchOptions& search, bool pair_level = true);

/// The first check, in the counts' order, that rules out the pair (p, q) of `field` whose
/// evaluatePair result is `pq` and whose contacts are `width` apart (unit frame): "bridging",
/// "sigma", "rho", "tau", "lambda", "width" or "underflow", the names of `search.rejected_by`;
/// empty when it passes them all. The finger check is the caller's, as in the search.
std::string pairRejection(const GraspField& field, int p, int q, const PairQuality& pq,
                          double width, const SearchOptions& search);

/// Why the grasp list is empty, as a clause: the check that removed the last pairs, with what
/// to try. `wave_front_rho`: ρ is the paper's (suggest --rho surface when ρ is the cause);
/// `fingers`: the finger check ran (the cause when pairs passed every other check).
/// `opening` names the opening limit in the message (the gripper's, when one is on).
std::string emptyListCause(const PairRejections& rejections, bool wave_front_rho, bool fingers,
                           const std::string& opening = "--max-opening");

}  // namespace dk
