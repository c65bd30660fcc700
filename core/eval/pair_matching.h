// The paper's precision/recall protocol for contact pairs (spec §10; paper §3.2, eq. 15):
// a computed pair is associated with the nearest ground-truth pair whose points lie in the same
// Direction Kernels as its own, and labelled by how close it came.
#pragma once

#include <vector>

#include "core/mesh/triangle_mesh.h"
#include "core/model/tessellated_sphere.h"

namespace dk {

/// Two TR nodes (a ground-truth pair mapped onto TR, or a computed pair). Unordered.
struct NodePair {
  int p = 0, q = 0;
};

/// How a computed pair is labelled (spec §10).
enum class MatchLabel : char {
  kTruePositive,   ///< associated, and both points within the first wave-fronts of theirs
  kFalsePositive,  ///< associated, but a point lies farther
  kFalseNegative,  ///< no ground-truth pair has its points in the pair's two kernels
};

/// The label of one computed pair and the ground-truth pair it was associated with.
struct PairMatch {
  MatchLabel label = MatchLabel::kFalseNegative;
  int truth = -1;        ///< index of the associated ground-truth pair; -1 for kFalseNegative
  bool swapped = false;  ///< true: the computed p went with the ground truth's q
};

/// What "close" means.
struct MatchOptions {
  /// A true positive has each point in WF_0 ... WF_order of its ground-truth point (the paper:
  /// "in the first wave front", order 1: the node itself or one of its three neighbours).
  int wave_front_order = 1;
};

/// Labels computed pairs against the ground truth of one object.
class PairMatcher {
 public:
  /// `positions` and `kernel` are TR's (unit frame; kernel -1 outside every DK), `neighbors` its
  /// graph, `truth` the ground-truth pairs mapped onto TR nodes. Throws std::invalid_argument
  /// for a node index out of range or a negative order.
  PairMatcher(const Points& positions, const std::vector<int>& kernel,
              const NodeNeighbors& neighbors, std::vector<NodePair> truth,
              const MatchOptions& options = {});

  /// The label of the computed pair (p, q). Association: among the ground-truth pairs (g1, g2)
  /// with kernel(p) = kernel(g1) and kernel(q) = kernel(g2) (or swapped), both >= 0, the one
  /// with the least |P - G1| + |Q - G2|; ties go to the lower index, then to the unswapped.
  PairMatch match(int p, int q) const;

  /// Hop distance from ground-truth point `end` (0: g1, 1: g2) of pair `truth` to `node`, or
  /// -1 if it is more than the options' order.
  int hops(int truth, int end, int node) const;

  int truthCount() const { return static_cast<int>(truth_.size()); }

 private:
  Points positions_;
  std::vector<int> kernel_;
  std::vector<NodePair> truth_;
  int order_ = 1;
  // Per ground-truth point (2 per pair): node -> hops if within order_, else -1.
  std::vector<std::vector<signed char>> hops_;
};

/// True/false positive and false negative counts, and eq. 15.
struct PrecisionRecall {
  long long tp = 0, fp = 0, fn = 0;

  void add(MatchLabel label);
  /// tp / (tp + fp); 0 when nothing was associated.
  double precision() const;
  /// tp / (tp + fn); 0 when there was nothing to count.
  double recall() const;
  /// The F-measure 2 P R / (P + R); 0 when P + R = 0.
  double fMeasure() const;
};

}  // namespace dk
