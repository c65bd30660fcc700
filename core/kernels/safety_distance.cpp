#include "core/kernels/safety_distance.h"

#include <algorithm>
#include <limits>

#include "core/model/wave_fronts.h"

namespace dk {

SafetyDistances computeSafetyDistances(const NodeNeighbors& nb, const Points& x,
                                       const std::vector<int>& label) {
  const int n = static_cast<int>(x.rows());
  constexpr int kUnreached = std::numeric_limits<int>::max();
  // hops[i]: hop distance from i to the nearest node with another label. The nearest such
  // node is reached through nodes of i's own label only, so a BFS restricted to each label,
  // started from its border nodes (hops = 1), finds every distance exactly.
  std::vector<int> hops(n, kUnreached);
  std::vector<int> frontier, next;
  for (int i = 0; i < n; ++i) {
    if (label[i] < 0) continue;
    for (int k = 0; k < 3; ++k)
      if (label[nb(i, k)] != label[i]) {
        hops[i] = 1;
        frontier.push_back(i);
        break;
      }
  }
  for (int d = 2; !frontier.empty(); ++d) {
    next.clear();
    for (int i : frontier)
      for (int k = 0; k < 3; ++k) {
        const int j = nb(i, k);
        if (label[j] == label[i] && hops[j] == kUnreached) {
          hops[j] = d;
          next.push_back(j);
        }
      }
    frontier.swap(next);
  }

  SafetyDistances s;
  s.complete_order.assign(n, 0);
  s.rho.assign(n, 0.0);
#pragma omp parallel
  {
    WaveFrontWalker walker(nb);
#pragma omp for schedule(dynamic, 64)
    for (int i = 0; i < n; ++i) {
      if (label[i] < 0) continue;
      // A label covering the whole graph has no border: every wave-front is complete.
      const int j_max = hops[i] == kUnreached ? n : hops[i] - 1;
      if (j_max == 0) continue;
      int reached = 0;
      double rho = 0.0;
      walker.walk(i, [&](int order, std::span<const int> layer) {
        reached = order;
        if (order < j_max) return true;
        rho = std::numeric_limits<double>::infinity();
        for (int m : layer) rho = std::min(rho, (x.row(m) - x.row(i)).norm());
        return false;
      });
      if (reached < j_max) {  // the whole graph in one label: its last layer counts
        s.complete_order[i] = reached;
        walker.walk(i, [&](int order, std::span<const int> layer) {
          if (order < reached) return true;
          rho = std::numeric_limits<double>::infinity();
          for (int m : layer) rho = std::min(rho, (x.row(m) - x.row(i)).norm());
          return false;
        });
      } else {
        s.complete_order[i] = j_max;
      }
      s.rho[i] = rho;
    }
  }
  return s;
}

}  // namespace dk
