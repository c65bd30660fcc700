// The exact ranked search for contact pairs: both strategies of the paper (§4.1) by
// branch-and-bound, or by brute force (spec §9).
#pragma once

#include <functional>
#include <vector>

#include "core/grasp/pair_features.h"

namespace dk {

/// One contact pair (p < q are TR node indices) and its quality.
struct Grasp {
  int p = 0, q = 0;
  PairQuality quality;
};

/// True if grasp a ranks before b: higher F, then lower p, then lower q.
bool ranksBefore(const Grasp& a, const Grasp& b);

/// Strategy 2's answer for one pair of kernels (a < b).
struct KernelPairGrasps {
  int a = 0, b = 0;
  std::vector<Grasp> grasps;  ///< best first, at most SearchOptions::per_kernel_pair
};

/// An exact yes/no rule beyond F (gripper width, finger clearance): true keeps the pair.
using PairFilter = std::function<bool(int p, int q)>;

/// What to search for and how.
struct SearchOptions {
  int top_k = 20;            ///< strategy 1: the global top K by F
  int per_kernel_pair = 3;   ///< strategy 2: the best pairs of every pair of kernels
  /// Strategy 2 lists at most this many kernel pairs: the strongest that hold a grasp, by
  /// descending m(a) + m(b), ties in (a, b) order; 0 lists every one (the paper's). On
  /// free-form objects with ρ_s nearly every pair of 100-800 kernels holds one, and listing
  /// them all wrote a 1.7 GB analysis.json for the open bunny at L = 5.
  int kernel_pairs = 100;
  bool exhaustive = false;   ///< brute force over all n(n-1)/2 pairs (the reference)
  double max_width = 1e300;  ///< |PQ| limit in the unit frame (the gripper's opening)
  int leaf_size = 8;         ///< nodes per leaf of the per-kernel cluster trees
};

/// The result of both strategies and what the search cost.
struct SearchResult {
  std::vector<Grasp> top;                      ///< strategy 1, best first; only F > 0
  std::vector<KernelPairGrasps> kernel_pairs;  ///< strategy 2, pairs with some F > 0, (a, b) order
  long long kernel_pairs_searched = 0;  ///< kernel pairs strategy 2 looked at before it had enough
  long long pairs_total = 0;                   ///< n(n-1)/2
  long long pairs_evaluated = 0;               ///< pairs whose F was computed (both strategies)
  long long pairs_tested = 0;   ///< pairs looked at in a leaf (incl. cheap rejections)
  long long cluster_pairs = 0;  ///< cluster pairs bounded (0 for brute force)
  bool exhaustive = false;
};

/// Finds the top-K pairs and the best pairs of every kernel pair, exactly: the result is
/// identical to the brute-force maximisation of eq. 14 (same pairs, same order, same bits).
/// `filter`, if set, is applied to every pair that could enter a list.
SearchResult searchGrasps(const GraspField& field, const QualityOptions& quality,
                          const SearchOptions& options, const PairFilter& filter = nullptr);

}  // namespace dk
