#include "core/model/tessellated_sphere.h"

#include <gtest/gtest.h>

#include <set>

#include "core/model/node_normals.h"

namespace dk {
namespace {

TEST(TessellatedSphere, NodeCountsPerLevel) {
  const auto levels = buildTessellatedSphereHierarchy(6);
  const int expected[] = {20, 80, 320, 1280, 5120, 20480, 81920};
  for (int l = 0; l <= 6; ++l) {
    EXPECT_EQ(levels[l].nodeCount(), expected[l]) << "level " << l;
    EXPECT_EQ(tessellatedSphereNodeCount(l), expected[l]);
    EXPECT_EQ(levels[l].level, l);
  }
  // The paper's model: 1280 nodes, 642 patches of which 12 pentagons.
  EXPECT_EQ(levels[3].patchCount(), 642);
}

TEST(TessellatedSphere, RejectsLevelsOutOfRange) {
  EXPECT_THROW(buildTessellatedSphereHierarchy(-1), std::invalid_argument);
  EXPECT_THROW(buildTessellatedSphereHierarchy(9), std::invalid_argument);
}

class TessellatedSphereLevel : public ::testing::TestWithParam<int> {};

TEST_P(TessellatedSphereLevel, ThreeDistinctSymmetricNeighbours) {
  const TessellatedSphere s = buildTessellatedSphere(GetParam());
  for (int i = 0; i < s.nodeCount(); ++i) {
    const std::set<int> nb{s.neighbors(i, 0), s.neighbors(i, 1), s.neighbors(i, 2)};
    ASSERT_EQ(nb.size(), 3u) << "node " << i;
    ASSERT_EQ(nb.count(i), 0u);
    for (int j : nb) {
      const bool back = s.neighbors(j, 0) == i || s.neighbors(j, 1) == i || s.neighbors(j, 2) == i;
      ASSERT_TRUE(back) << i << " -> " << j << " is not symmetric";
    }
  }
}

TEST_P(TessellatedSphereLevel, DirectionsAreUnitAndCcwOrderGivesOutwardNormals) {
  const TessellatedSphere s = buildTessellatedSphere(GetParam());
  const Points normals = nodeNormals(s.neighbors, s.directions);
  for (int i = 0; i < s.nodeCount(); ++i) {
    ASSERT_NEAR(s.directions.row(i).norm(), 1.0, 1e-12);
    ASSERT_GT(normals.row(i).dot(s.directions.row(i)), 0.99) << "node " << i;
  }
}

TEST_P(TessellatedSphereLevel, EveryNodeInExactlyThreePatchesOfFiveOrSix) {
  const TessellatedSphere s = buildTessellatedSphere(GetParam());
  std::vector<int> membership(s.nodeCount(), 0);
  int pentagons = 0;
  for (const auto& patch : s.patches) {
    ASSERT_TRUE(patch.size() == 5 || patch.size() == 6);
    pentagons += patch.size() == 5;
    for (int node : patch) ++membership[node];
  }
  EXPECT_EQ(pentagons, 12);
  for (int i = 0; i < s.nodeCount(); ++i) {
    ASSERT_EQ(membership[i], 3) << "node " << i;
    const Eigen::Vector3i p = s.nodePatches(i);
    for (int k = 0; k < 3; ++k) {
      const auto& patch = s.patches[p(k)];
      ASSERT_NE(std::find(patch.begin(), patch.end(), i), patch.end());
    }
  }
}

TEST_P(TessellatedSphereLevel, PatchesAreCcwCycles) {
  const TessellatedSphere s = buildTessellatedSphere(GetParam());
  for (const auto& patch : s.patches) {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int node : patch) centre += s.directions.row(node).transpose();
    for (size_t k = 0; k < patch.size(); ++k) {
      const int a = patch[k], b = patch[(k + 1) % patch.size()];
      const bool adjacent =
          s.neighbors(a, 0) == b || s.neighbors(a, 1) == b || s.neighbors(a, 2) == b;
      ASSERT_TRUE(adjacent);
      const Eigen::Vector3d pa = s.directions.row(a), pb = s.directions.row(b);
      ASSERT_GT((pa - centre / patch.size()).cross(pb - centre / patch.size()).dot(centre), 0.0);
    }
  }
}

TEST_P(TessellatedSphereLevel, ChildrenLieNearTheirParent) {
  const int level = GetParam();
  const auto levels = buildTessellatedSphereHierarchy(level);
  if (level == 0) GTEST_SKIP();
  const auto& fine = levels[level];
  const auto& coarse = levels[level - 1];
  for (int c = 0; c < fine.nodeCount(); ++c) {
    const double angle =
        std::acos(std::min(1.0, fine.directions.row(c).dot(coarse.directions.row(c / 4))));
    ASSERT_LT(angle, 0.7 * 1.1 / (1 << level)) << "child " << c;  // within the parent's triangle
  }
}

INSTANTIATE_TEST_SUITE_P(Levels, TessellatedSphereLevel, ::testing::Values(0, 1, 2, 3, 4, 5));

}  // namespace
}  // namespace dk
