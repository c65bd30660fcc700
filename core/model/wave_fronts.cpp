#include "core/model/wave_fronts.h"

#include <algorithm>
#include <stdexcept>

namespace dk {

WaveFronts::WaveFronts(const NodeNeighbors& neighbors, int max_order)
    : node_count_(static_cast<int>(neighbors.rows())), max_order_(max_order) {
  if (max_order < 0) throw std::invalid_argument("wave-front order must be >= 0");
  const int stride = max_order + 2;
  offsets_.resize(static_cast<size_t>(node_count_) * stride);
  // Away from pentagons WF_j has 3j nodes, so the whole ball holds about 1.5 j^2 nodes.
  nodes_.reserve(static_cast<size_t>(node_count_) * (1 + 3 * max_order * (max_order + 1) / 2));
  WaveFrontWalker walker(neighbors);
  for (int node = 0; node < node_count_; ++node) {
    int* off = &offsets_[static_cast<size_t>(node) * stride];
    off[0] = static_cast<int>(nodes_.size());
    nodes_.push_back(node);
    int filled = 1;
    walker.walk(node, [&](int order, std::span<const int> layer) {
      if (order > max_order) return false;
      off[order] = static_cast<int>(nodes_.size());
      nodes_.insert(nodes_.end(), layer.begin(), layer.end());
      filled = order + 1;
      return order < max_order;
    });
    // Orders past the graph's diameter are empty layers.
    for (int order = filled; order <= max_order + 1; ++order)
      off[order] = static_cast<int>(nodes_.size());
  }
}

std::span<const int> WaveFronts::layer(int node, int order) const {
  const int stride = max_order_ + 2;
  const int* off = &offsets_[static_cast<size_t>(node) * stride];
  return {nodes_.data() + off[order], static_cast<size_t>(off[order + 1] - off[order])};
}

WaveFrontWalker::WaveFrontWalker(const NodeNeighbors& neighbors)
    : neighbors_(neighbors), stamp_(neighbors.rows(), -1) {}

}  // namespace dk
