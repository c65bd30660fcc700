#include "core/grasp/closest_rejected_pair.h"

#include <gtest/gtest.h>

#include "tests/core/support/test_pipeline.h"
#include "tests/core/support/test_shapes.h"

namespace dk {
namespace {

// The pair shown when the list is empty follows the cause: with pairs of F > 0 that are all
// wider than the opening it is the best of them, marked "width"; with the opening wide enough
// it would have been listed, so only a gripper can have rejected it.
TEST(ClosestRejectedPair, WhenEveryPairIsTooWideItIsTheBestPairByF) {
  const auto cube = test::analyzeMesh(test::makeCube(), 2);
  const GraspField& field = cube.grasps.field;
  SearchOptions narrow;
  narrow.max_width = 0.01;  // the unit cube's faces are 1.15 apart
  const auto closest = closestRejectedPair(field, {}, narrow);
  ASSERT_TRUE(closest);
  EXPECT_EQ(closest->by, RejectedBy::kWidth);
  SearchOptions wide;
  const SearchResult found = searchGrasps(field, {}, wide);
  ASSERT_FALSE(found.top.empty());
  EXPECT_EQ(closest->pair.quality.quality, found.top.front().quality.quality);
  EXPECT_EQ(closest->nonzero_product, found.top.front().quality.quality);
  const auto reachable = closestRejectedPair(field, {}, wide);
  ASSERT_TRUE(reachable);
  EXPECT_EQ(reachable->by, RejectedBy::kGripper);
}

// Without any pair of F > 0 (ρ = 0 everywhere) it is the pair whose other factors are best.
TEST(ClosestRejectedPair, WhenAFactorZeroesEveryPairItNamesTheFactor) {
  const auto cube = test::analyzeMesh(test::makeCube(), 2);
  GraspField field = cube.grasps.field;
  for (double& rho : field.rho) rho = 0.0;
  const auto closest = closestRejectedPair(field, {}, {});
  ASSERT_TRUE(closest);
  EXPECT_EQ(closest->by, RejectedBy::kFactor);
  EXPECT_EQ(closest->pair.quality.quality, 0.0);
  EXPECT_EQ(closest->pair.quality.factors.rho, 0.0);
  EXPECT_GT(closest->nonzero_product, 0.0);
}

}  // namespace
}  // namespace dk
