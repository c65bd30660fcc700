#include "core/quality/epsilon_ground_truth.h"

#include <gtest/gtest.h>

#include "core/mesh/normalization.h"
#include "core/mesh/surface_query.h"
#include "core/mesh/surface_samples.h"
#include "core/quality/pair_epsilon.h"
#include "tests/core/support/test_shapes.h"

namespace dk {
namespace {

TriangleMesh unitBox() {
  // A box with three different sides, in the unit frame (centred, farthest corner at 1).
  TriangleMesh box = test::makeCube();
  const Eigen::Vector3d sides(1.0, 0.8, 0.6);
  for (int i = 0; i < box.vertexCount(); ++i)
    box.vertices.row(i) = (box.vertices.row(i).transpose().cwiseProduct(sides) / sides.norm());
  return box;
}

// The search is exhaustive: its best pair is the best of all sample pairs, the friction-cone
// prefilter drops no pair with ε > 0, and ε is pairEpsilon's.
TEST(EpsilonGroundTruth, BestPairIsTheBestOfAllSamplePairs) {
  const TriangleMesh box = unitBox();
  GroundTruthOptions o;
  o.samples = 120;
  o.pairs = 1;
  const GroundTruthSearch r = searchGroundTruth(box, o);
  ASSERT_EQ(r.pairs.size(), 1u);
  EXPECT_EQ(r.pairs_total, 120 * 119 / 2);

  const SurfaceQuery surface(box);
  const WrenchFrame frame = wrenchFrame(box, Eigen::Vector3d::Zero());
  const SurfaceSamples s = sampleSurface(box, o.samples, o.seed);
  double best = 0.0;
  long long positive = 0;
  for (int i = 0; i < o.samples; ++i)
    for (int j = i + 1; j < o.samples; ++j) {
      const double e = pairEpsilon(surface, frame, s.points.row(i).transpose(),
                                   s.points.row(j).transpose(), o.epsilon);
      best = std::max(best, e);
      positive += e > 0.0;
    }
  EXPECT_EQ(r.pairs_positive, positive) << "the prefilter dropped a pair with eps > 0";
  EXPECT_LT(r.pairs_in_cones, r.pairs_total / 4) << "the prefilter should drop most pairs";
  EXPECT_EQ(r.pairs[0].epsilon, best);
  EXPECT_EQ(pairEpsilon(surface, frame, r.pairs[0].p, r.pairs[0].q, o.epsilon), best);
}

TEST(EpsilonGroundTruth, KeptPairsAreSortedSeparatedAntipodalAndDeterministic) {
  const TriangleMesh box = unitBox();
  GroundTruthOptions o;
  o.samples = 300;
  o.pairs = 6;
  o.separation = 0.3;
  const GroundTruthSearch r = searchGroundTruth(box, o);
  ASSERT_EQ(r.pairs.size(), 6u);
  const Eigen::Vector3d half =
      Eigen::Vector3d(1.0, 0.8, 0.6) / Eigen::Vector3d(1.0, 0.8, 0.6).norm();
  for (size_t k = 0; k < r.pairs.size(); ++k) {
    const GroundTruthPair& g = r.pairs[k];
    EXPECT_GT(g.epsilon, 0.0);
    if (k > 0) {
      EXPECT_LE(g.epsilon, r.pairs[k - 1].epsilon);
    }
    // On a box the only force-closure pairs (μ = 0.5) join opposite faces.
    int opposite = 0;
    for (int axis = 0; axis < 3; ++axis)
      opposite += std::abs(std::abs(g.p[axis]) - half[axis]) < 1e-9 &&
                  std::abs(std::abs(g.q[axis]) - half[axis]) < 1e-9 && g.p[axis] * g.q[axis] < 0;
    EXPECT_EQ(opposite, 1) << "pair " << k;
    for (size_t j = 0; j < k; ++j) {
      const GroundTruthPair& h = r.pairs[j];
      const double straight = std::max((g.p - h.p).norm(), (g.q - h.q).norm());
      const double crossed = std::max((g.p - h.q).norm(), (g.q - h.p).norm());
      EXPECT_GE(std::min(straight, crossed), o.separation) << k << " vs " << j;
    }
  }
  const GroundTruthSearch again = searchGroundTruth(box, o);
  ASSERT_EQ(again.pairs.size(), r.pairs.size());
  for (size_t k = 0; k < r.pairs.size(); ++k) {
    EXPECT_EQ(again.pairs[k].p, r.pairs[k].p);
    EXPECT_EQ(again.pairs[k].q, r.pairs[k].q);
    EXPECT_EQ(again.pairs[k].epsilon, r.pairs[k].epsilon);
  }
}

TEST(EpsilonGroundTruth, HardFingersOnTwoContactsGiveNoGroundTruth) {
  // Two point contacts cannot resist a torque about the line joining them: ε = 0 always.
  GroundTruthOptions o;
  o.samples = 100;
  o.epsilon.torsion = 0.0;
  const GroundTruthSearch r = searchGroundTruth(unitBox(), o);
  EXPECT_TRUE(r.pairs.empty());
  EXPECT_EQ(r.pairs_positive, 0);
}

}  // namespace
}  // namespace dk
