// The safety distance ρ of a contact: how far its region extends around it in complete
// wave-fronts (spec §8 (vi); paper §3.1 (vi), Fig. 9).
#pragma once

#include <vector>

#include "core/model/tessellated_sphere.h"

namespace dk {

/// Per TR node: j_max and ρ.
struct SafetyDistances {
  /// j_max(P): the largest J such that WF_1 ... WF_J of P all carry P's kernel label
  /// (0 when WF_1 is incomplete or P is in no kernel).
  std::vector<int> complete_order;
  /// ρ(P): the least Euclidean distance from P to a node of WF_jmax(P); 0 when j_max = 0.
  /// Unit frame.
  std::vector<double> rho;
};

/// Computes j_max and ρ for every node. j_max + 1 is the hop distance to the nearest node
/// with another label, found for all nodes at once by a breadth-first search from the
/// region borders; ρ then needs one walk of j_max wave-fronts per node.
SafetyDistances computeSafetyDistances(const NodeNeighbors& neighbors, const Points& node_positions,
                                       const std::vector<int>& node_kernel);

}  // namespace dk
