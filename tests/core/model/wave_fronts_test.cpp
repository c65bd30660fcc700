#include "core/model/wave_fronts.h"

#include <gtest/gtest.h>

#include <set>

namespace dk {
namespace {

TEST(WaveFronts, SizesAreThreeJAwayFromPentagons) {
  const TessellatedSphere s = buildTessellatedSphere(3);
  const WaveFronts wf(s.neighbors, 10);
  std::set<int> pentagon_nodes;
  for (const auto& p : s.patches)
    if (p.size() == 5) pentagon_nodes.insert(p.begin(), p.end());
  const int order = 6;
  int checked = 0;
  for (int i = 0; i < s.nodeCount(); ++i) {
    bool clear = true;
    for (int j = 0; j <= order + 1 && clear; ++j)
      for (int m : wf.layer(i, j)) clear = clear && !pentagon_nodes.count(m);
    if (!clear) continue;
    ++checked;
    ASSERT_EQ(wf.layer(i, 0).size(), 1u);
    ASSERT_EQ(wf.layer(i, 0)[0], i);
    for (int j = 1; j <= order; ++j)
      ASSERT_EQ(wf.layer(i, j).size(), 3u * j) << "node " << i << " order " << j;
  }
  EXPECT_GT(checked, 100);
}

TEST(WaveFronts, LayersPartitionTheBallAndAreHopDistances) {
  const TessellatedSphere s = buildTessellatedSphere(2);
  const WaveFronts wf(s.neighbors, 10);
  for (int i = 0; i < s.nodeCount(); i += 7) {
    std::set<int> seen;
    for (int j = 0; j <= 10; ++j)
      for (int m : wf.layer(i, j)) {
        ASSERT_TRUE(seen.insert(m).second) << "node in two layers";
        if (j == 0) continue;
        // Some neighbour of m lies in layer j-1, none in a layer below j-1.
        bool prev = false;
        for (int k = 0; k < 3; ++k) {
          const int nb = s.neighbors(m, k);
          for (int jj = 0; jj < j - 1; ++jj)
            for (int x : wf.layer(i, jj)) ASSERT_NE(x, nb);
          for (int x : wf.layer(i, j - 1)) prev = prev || x == nb;
        }
        ASSERT_TRUE(prev);
      }
  }
}

TEST(WaveFronts, WalkerMatchesStoredLayers) {
  const TessellatedSphere s = buildTessellatedSphere(2);
  const WaveFronts wf(s.neighbors, 10);
  WaveFrontWalker walker(s.neighbors);
  for (int i = 0; i < s.nodeCount(); i += 11) {
    int last = 0;
    walker.walk(i, [&](int order, std::span<const int> layer) {
      if (order <= 10) {
        auto stored = wf.layer(i, order);
        EXPECT_EQ(std::set<int>(layer.begin(), layer.end()),
                  std::set<int>(stored.begin(), stored.end()));
      }
      last = order;
      return true;
    });
    EXPECT_GT(last, 10);  // the walk goes on to the graph's diameter
  }
}

}  // namespace
}  // namespace dk
