// Wave-fronts: breadth-first layers of the 3-connected node graph (spec §4; paper §2.1).
#pragma once

#include <algorithm>
#include <limits>
#include <span>
#include <vector>

#include "core/model/tessellated_sphere.h"

namespace dk {

/// WF_0..WF_max_order of every node, stored flat. WF_j(N) = the nodes at hop distance exactly
/// j from N. The graph (and so the wave-fronts) is the same for TI and TR.
class WaveFronts {
 public:
  WaveFronts() = default;
  /// Computes the layers of every node up to `max_order` (>= 0).
  WaveFronts(const NodeNeighbors& neighbors, int max_order);

  /// The nodes of WF_order(node), in BFS order.
  std::span<const int> layer(int node, int order) const;
  int maxOrder() const { return max_order_; }
  int nodeCount() const { return node_count_; }

 private:
  int node_count_ = 0;
  int max_order_ = 0;
  std::vector<int> offsets_;  // node * (max_order_ + 2) + order -> start in nodes_
  std::vector<int> nodes_;
};

/// Reusable breadth-first walker for wave-fronts of unbounded order around one node at a time
/// (the safety distance needs orders far past 10). Not thread-safe: one per thread.
class WaveFrontWalker {
 public:
  explicit WaveFrontWalker(const NodeNeighbors& neighbors);

  /// Calls visit(order, layer) for WF_1, WF_2, ... around `node` while visit returns true and
  /// the layer is non-empty. `layer` is valid only during the call.
  template <typename Visit>
  void walk(int node, Visit&& visit);

 private:
  const NodeNeighbors& neighbors_;
  std::vector<int> stamp_;
  int current_ = 0;
  std::vector<int> layer_, next_;
};

template <typename Visit>
void WaveFrontWalker::walk(int node, Visit&& visit) {
  if (current_ == std::numeric_limits<int>::max()) {  // stamps exhausted: start again
    std::fill(stamp_.begin(), stamp_.end(), -1);
    current_ = 0;
  }
  ++current_;
  stamp_[node] = current_;
  layer_.assign(1, node);
  for (int order = 1;; ++order) {
    next_.clear();
    for (int m : layer_)
      for (int k = 0; k < 3; ++k) {
        const int nb = neighbors_(m, k);
        if (stamp_[nb] != current_) {
          stamp_[nb] = current_;
          next_.push_back(nb);
        }
      }
    if (next_.empty()) return;
    layer_.swap(next_);
    if (!visit(order, std::span<const int>(layer_))) return;
  }
}

}  // namespace dk
