#include "core/model/fold_repair.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "core/model/chart/area_equalization.h"
#include "core/model/chart/spherical_fit.h"
#include "core/model/chart/spherical_parameterization.h"
#include "tests/core/support/test_pipeline.h"
#include "tests/core/support/test_shapes.h"

namespace dk {
namespace {

// TI at level 3 on a fine sphere (its nodes projected onto it), with `count` nodes each pushed
// across its first neighbour: the neighbours' normals turn inside out.
struct FoldedSphere {
  TessellatedSphere ti = buildTessellatedSphere(3);
  SurfaceQuery surface{test::makeUvSphere(64, 128)};
  Points x;
  explicit FoldedSphere(int count) {
    x.resize(ti.nodeCount(), 3);
    for (int i = 0; i < ti.nodeCount(); ++i)
      x.row(i) = surface.closestPoint(ti.directions.row(i).transpose()).point;
    for (int f = 0; f < count; ++f) {
      const int i = 97 * f + 11, a = ti.neighbors(i, 0);
      const Eigen::Vector3d across = 2.0 * x.row(a) - x.row(i);
      x.row(i) = surface.closestPoint(across).point;
    }
  }
  // The largest distance to the surface of a node on it (not bridging).
  double farthestOnSurface(const std::vector<char>& bridging) const {
    double farthest = 0.0;
    for (int i = 0; i < ti.nodeCount(); ++i)
      if (!bridging[i])
        farthest = std::max(farthest, surface.closestPoint(x.row(i).transpose()).distance);
    return farthest;
  }
  int folds(const std::vector<char>& bridging) const {
    const std::vector<char> f = foldedNodes(ti.neighbors, surface, x);
    int count = 0;
    for (size_t i = 0; i < f.size(); ++i) count += f[i] && !bridging[i];
    return count;
  }
};

// Options with no projection round, so that a test sees the later steps alone.
FoldRepairOptions withoutProjectionRounds() {
  FoldRepairOptions o;
  o.max_rounds = 0;
  o.extra_rounds = 0;
  return o;
}

TEST(FoldRepair, ProjectionRoundsUnfoldPushedNodesOnTheSurface) {
  FoldedSphere s(5);
  std::vector<char> bridging(s.ti.nodeCount(), 0);
  ASSERT_GT(s.folds(bridging), 0);
  const FoldRepairReport r = repairFolds(s.ti.neighbors, s.surface, bridging, s.x);
  EXPECT_GT(r.folded_before, 0);
  EXPECT_EQ(r.folded_after, 0);
  EXPECT_EQ(r.released, 0);
  EXPECT_EQ(s.folds(bridging), 0);
  EXPECT_LT(s.farthestOnSurface(bridging), 1e-9);
}

TEST(FoldRepair, MembraneFallbackLeavesNoFoldOnTheSurface) {
  // No projection rounds and no untangling: only the membrane fallback works. Released nodes
  // either go back onto the surface unfolded or stay off it, bridging.
  FoldedSphere s(5);
  std::vector<char> bridging(s.ti.nodeCount(), 0);
  FoldRepairOptions o = withoutProjectionRounds();
  o.untangle_sweeps = 0;
  const FoldRepairReport r = repairFolds(s.ti.neighbors, s.surface, bridging, s.x, o);
  EXPECT_EQ(r.folded_after, 0);
  EXPECT_EQ(s.folds(bridging), 0);
  EXPECT_EQ(std::count(bridging.begin(), bridging.end(), 1), r.released);
  EXPECT_LT(s.farthestOnSurface(bridging), 1e-9);
}

TEST(FoldRepair, UntanglingAloneUnfoldsPushedNodesOnTheSurface) {
  FoldedSphere s(5);
  std::vector<char> bridging(s.ti.nodeCount(), 0);
  FoldRepairOptions o = withoutProjectionRounds();
  o.membrane_rings = {};
  const FoldRepairReport r = repairFolds(s.ti.neighbors, s.surface, bridging, s.x, o);
  EXPECT_GT(r.folded_before, 0);
  EXPECT_GT(r.untangle_sweeps, 0);
  EXPECT_EQ(r.rounds, 0);
  EXPECT_EQ(r.folded_after, 0);
  EXPECT_EQ(s.folds(bridging), 0);
  EXPECT_LT(s.farthestOnSurface(bridging), 1e-9);
}

TEST(FoldRepair, LeavesAnUnfoldedFitAlone) {
  FoldedSphere s(0);
  const Points before = s.x;
  std::vector<char> bridging(s.ti.nodeCount(), 0);
  const FoldRepairReport r = repairFolds(s.ti.neighbors, s.surface, bridging, s.x);
  EXPECT_EQ(r.folded_before, 0);
  EXPECT_EQ(r.rounds, 0);
  EXPECT_EQ(s.x, before);
}

// The fit of the dino at L = 4 through its conformal chart ends with folds on the legs that the
// first 60 projection rounds do not clear. Without the extra rounds the membrane fallback takes
// them off the surface (383 bridging nodes); with them none is left off.
TEST(FoldRepair, ExtraRoundsClearSlowFoldsWithoutBridging) {
  const TriangleMesh dino = test::loadUnitTestMesh("dino.off");
  const SurfaceQuery surface(dino);
  const SphericalParameterization map = parameterizeOnSphere(dino);
  ASSERT_TRUE(map.valid) << map.failure;
  const SphereChart chart(dino, map.sphere_positions);
  const std::vector<TessellatedSphere> hierarchy = buildTessellatedSphereHierarchy(4);
  SphericalFitOptions o;
  o.fold_repair.untangle_sweeps = 0;  // which would clear the folds as well
  const FitQuality with = fitThroughSphere(hierarchy, surface, chart, o).quality;
  o.fold_repair.extra_rounds = 0;
  const FitQuality without = fitThroughSphere(hierarchy, surface, chart, o).quality;
  std::printf("[ repair ] dino L4 conformal: bridging %d -> %d\n", without.bridging_nodes,
              with.bridging_nodes);
  EXPECT_EQ(with.folded_nodes, 0);
  EXPECT_EQ(without.folded_nodes, 0);
  EXPECT_GT(without.bridging_nodes, 100);
  EXPECT_LE(with.bridging_nodes, 10);
}

// The dino's fit at L = 4 through the area-corrected chart, with Lloyd steps on every level,
// ends with folds on the sheared cells of the legs that no projection round clears: the
// membrane then took 563 nodes off the surface and still left 6 folds. The untangling clears
// them all with every node on the surface.
TEST(FoldRepair, UntanglingClearsTheFoldsOfTheDinosLegs) {
  const TriangleMesh dino = test::loadUnitTestMesh("dino.off");
  const SurfaceQuery surface(dino);
  SphericalParameterization map = parameterizeOnSphere(dino);
  ASSERT_TRUE(map.valid) << map.failure;
  equalizeSphereAreas(dino, map.sphere_positions);
  const SphereChart chart(dino, map.sphere_positions);
  const std::vector<TessellatedSphere> hierarchy = buildTessellatedSphereHierarchy(4);
  SphericalFitOptions o;
  const FitQuality with = fitThroughSphere(hierarchy, surface, chart, o).quality;
  o.fold_repair.untangle_sweeps = 0;
  const FitQuality without = fitThroughSphere(hierarchy, surface, chart, o).quality;
  std::printf("[ repair ] dino L4 corrected: folded %d -> %d, bridging %d -> %d\n",
              without.folded_nodes, with.folded_nodes, without.bridging_nodes, with.bridging_nodes);
  EXPECT_GT(without.folded_nodes + without.bridging_nodes, 100);
  EXPECT_EQ(with.folded_nodes, 0);
  EXPECT_LE(with.bridging_nodes, 10);
  EXPECT_LT(with.coverage_max, without.coverage_max);
}

}  // namespace
}  // namespace dk
