#include "core/eval/pair_matching.h"

#include <gtest/gtest.h>

namespace dk {
namespace {

// The cube's vertex graph: 3-regular like TR. Node i sits at (±1, ±1, ±1) from its bits
// (x = bit 0, y = bit 1, z = bit 2); its neighbours differ in one bit.
struct CubeGraph {
  Points positions{8, 3};
  NodeNeighbors neighbors{8, 3};
  // Kernel 0 on {0, 2, 4}, kernel 1 on {1, 3, 5, 7}, node 6 in no kernel.
  std::vector<int> kernel{0, 1, 0, 1, 0, 1, -1, 1};
  CubeGraph() {
    for (int i = 0; i < 8; ++i) {
      for (int b = 0; b < 3; ++b) {
        positions(i, b) = (i >> b) & 1 ? 1.0 : -1.0;
        neighbors(i, b) = i ^ (1 << b);
      }
    }
  }
};

// Ground truth T0 = (0, 1), T1 = (4, 7). Worked by hand (cube side 2, order 1):
//  (2, 3): T0 at 2 + 2 = 4, T1 at 2√2 + 2; 2 ~ 0 and 3 ~ 1 are neighbours  -> TP of T0
//  (3, 4): only swapped fits: T0 at 2 + 2, T1 at 2 + 0; 3 ~ 7, 4 = 4       -> TP of T1, swapped
//  (2, 7): T0 at 2 + 2√2, T1 at 2√2 + 0; 2 is two hops from 4               -> FP of T1
//  (0, 2): both in kernel 0, no ground-truth pair spans (0, 0)            -> FN
//  (6, 1): node 6 is in no kernel                                           -> FN
// So tp = 2, fp = 1, fn = 2: P = 2/3, R = 1/2, F = 4/7.
TEST(PairMatching, HandComputedCubeCase) {
  const CubeGraph g;
  const PairMatcher matcher(g.positions, g.kernel, g.neighbors, {{0, 1}, {4, 7}});
  const PairMatch m23 = matcher.match(2, 3), m34 = matcher.match(3, 4), m27 = matcher.match(2, 7),
                  m02 = matcher.match(0, 2), m61 = matcher.match(6, 1);
  EXPECT_EQ(m23.label, MatchLabel::kTruePositive);
  EXPECT_EQ(m23.truth, 0);
  EXPECT_FALSE(m23.swapped);
  EXPECT_EQ(m34.label, MatchLabel::kTruePositive);
  EXPECT_EQ(m34.truth, 1);
  EXPECT_TRUE(m34.swapped);
  EXPECT_EQ(m27.label, MatchLabel::kFalsePositive);
  EXPECT_EQ(m27.truth, 1);
  EXPECT_EQ(m02.label, MatchLabel::kFalseNegative);
  EXPECT_EQ(m02.truth, -1);
  EXPECT_EQ(m61.label, MatchLabel::kFalseNegative);

  PrecisionRecall pr;
  for (const PairMatch& m : {m23, m34, m27, m02, m61}) pr.add(m.label);
  EXPECT_EQ(pr.tp, 2);
  EXPECT_EQ(pr.fp, 1);
  EXPECT_EQ(pr.fn, 2);
  EXPECT_DOUBLE_EQ(pr.precision(), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(pr.recall(), 0.5);
  EXPECT_DOUBLE_EQ(pr.fMeasure(), 4.0 / 7.0);
}

TEST(PairMatching, OrderZeroNeedsTheGroundTruthNodesThemselves) {
  const CubeGraph g;
  MatchOptions exact;
  exact.wave_front_order = 0;
  const PairMatcher matcher(g.positions, g.kernel, g.neighbors, {{0, 1}, {4, 7}}, exact);
  EXPECT_EQ(matcher.match(2, 3).label, MatchLabel::kFalsePositive);  // neighbours, not the nodes
  EXPECT_EQ(matcher.match(1, 0).label, MatchLabel::kTruePositive);   // the pair itself, swapped
  EXPECT_EQ(matcher.hops(0, 0, 0), 0);
  EXPECT_EQ(matcher.hops(0, 0, 2), -1);
}

TEST(PairMatching, TiesGoToTheFirstGroundTruthPair) {
  const CubeGraph g;
  const PairMatcher matcher(g.positions, g.kernel, g.neighbors, {{0, 1}, {1, 0}});
  // (0, 1) is at distance 0 from T0 unswapped and from T1 swapped: T0 wins.
  const PairMatch m = matcher.match(0, 1);
  EXPECT_EQ(m.truth, 0);
  EXPECT_FALSE(m.swapped);
}

TEST(PairMatching, EmptyCountsGiveZeroNotNaN) {
  const PrecisionRecall none;
  EXPECT_EQ(none.precision(), 0.0);
  EXPECT_EQ(none.recall(), 0.0);
  EXPECT_EQ(none.fMeasure(), 0.0);
}

TEST(PairMatching, RejectsNodesOutOfRange) {
  const CubeGraph g;
  EXPECT_THROW(PairMatcher(g.positions, g.kernel, g.neighbors, {{0, 8}}), std::invalid_argument);
}

}  // namespace
}  // namespace dk
