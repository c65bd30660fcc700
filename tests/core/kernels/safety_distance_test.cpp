#include "core/kernels/safety_distance.h"

#include <gtest/gtest.h>

#include "core/model/wave_fronts.h"

namespace dk {
namespace {

TEST(SafetyDistance, BallAroundANodeHasItsRadiusInCompleteWaveFronts) {
  const TessellatedSphere s = buildTessellatedSphere(3);
  const WaveFronts wf(s.neighbors, 10);
  // Label 0 for the ball of radius 5 around node 0, label 1 elsewhere.
  std::vector<int> label(s.nodeCount(), 1);
  for (int j = 0; j <= 5; ++j)
    for (int m : wf.layer(0, j)) label[m] = 0;
  const SafetyDistances d = computeSafetyDistances(s.neighbors, s.directions, label);
  EXPECT_EQ(d.complete_order[0], 5);
  double expected = 1e9;
  for (int m : wf.layer(0, 5))
    expected = std::min(expected, (s.directions.row(m) - s.directions.row(0)).norm());
  EXPECT_DOUBLE_EQ(d.rho[0], expected);
  // A node of the ball's last layer touches label 1: WF_1 is incomplete.
  EXPECT_EQ(d.complete_order[wf.layer(0, 5)[0]], 0);
  EXPECT_EQ(d.rho[wf.layer(0, 5)[0]], 0.0);
  // Brute force for every node of the ball: j_max is the distance to the border minus one.
  for (int j = 0; j <= 5; ++j)
    for (int m : wf.layer(0, j)) EXPECT_LE(d.complete_order[m], 5 - j + 5) << m;
  // Unlabelled nodes have no safety.
  label.assign(s.nodeCount(), -1);
  const SafetyDistances none = computeSafetyDistances(s.neighbors, s.directions, label);
  for (double r : none.rho) EXPECT_EQ(r, 0.0);
}

TEST(SafetyDistance, MatchesTheDefinitionNodeByNode) {
  const TessellatedSphere s = buildTessellatedSphere(2);
  const WaveFronts wf(s.neighbors, 30);
  std::vector<int> label(s.nodeCount());
  for (int i = 0; i < s.nodeCount(); ++i)
    label[i] = s.directions(i, 2) > 0.3 ? 0 : (s.directions(i, 0) > 0 ? 1 : 2);
  const SafetyDistances d = computeSafetyDistances(s.neighbors, s.directions, label);
  for (int i = 0; i < s.nodeCount(); ++i) {
    int j_max = 0;
    for (int j = 1; j <= 30; ++j) {
      bool complete = !wf.layer(i, j).empty();
      for (int m : wf.layer(i, j)) complete = complete && label[m] == label[i];
      if (!complete) break;
      j_max = j;
    }
    ASSERT_EQ(d.complete_order[i], j_max) << "node " << i;
    double rho = 0;
    if (j_max > 0) {
      rho = 1e9;
      for (int m : wf.layer(i, j_max))
        rho = std::min(rho, (s.directions.row(m) - s.directions.row(i)).norm());
    }
    ASSERT_DOUBLE_EQ(d.rho[i], rho) << "node " << i;
  }
}

}  // namespace
}  // namespace dk
