#include "core/model/chart/area_equalization.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "core/model/chart/sphere_chart.h"
#include "core/model/chart/spherical_parameterization.h"
#include "tests/core/support/test_pipeline.h"
#include "tests/core/support/test_shapes.h"

namespace dk {
namespace {

int invertedTriangles(const TriangleMesh& mesh, const Points& u) {
  int inverted = 0;
  for (int t = 0; t < mesh.triangleCount(); ++t) {
    const auto tri = mesh.triangles.row(t);
    if (!(sphereOrientation(u.row(tri(0)), u.row(tri(1)), u.row(tri(2))) > 0.0)) ++inverted;
  }
  return inverted;
}

// The case it is for: the conformal map shrinks half of the dino's triangles by more than 1e-8
// in area (areaDistortion 5e10); corrected, the spread of the area ratio is about 8.
TEST(AreaEqualization, BringsTheDinoChartCloseToEquiarealWithoutInvertingATriangle) {
  const TriangleMesh dino = test::loadUnitTestMesh("dino.off");
  SphericalParameterization map = parameterizeOnSphere(dino);
  ASSERT_TRUE(map.valid) << map.failure;
  const AreaEqualizationReport report = equalizeSphereAreas(dino, map.sphere_positions);
  std::printf("[ equalize ] dino: distortion %.3g -> %.3g, %d sweeps, %ld updates\n",
              report.distortion_before, report.distortion_after, report.sweeps, report.updates);
  EXPECT_GT(report.distortion_before, 1e9);
  EXPECT_LT(report.distortion_after, 20.0);
  EXPECT_DOUBLE_EQ(report.distortion_after, areaDistortion(dino, map.sphere_positions));
  EXPECT_EQ(invertedTriangles(dino, map.sphere_positions), 0);
  for (int i = 0; i < map.sphere_positions.rows(); ++i)
    ASSERT_NEAR(map.sphere_positions.row(i).norm(), 1.0, 1e-12) << i;
}

// An equiareal, nearly isometric map is where the energy is lowest: it must stay so.
TEST(AreaEqualization, LeavesAnEquiarealMapEquiareal) {
  const TriangleMesh sphere = test::makeUvSphere(16, 32);
  Points u = sphere.vertices.rowwise().normalized();
  const AreaEqualizationReport report = equalizeSphereAreas(sphere, u);
  EXPECT_LT(report.distortion_before, 1.05);
  EXPECT_LT(report.distortion_after, 1.05);
  EXPECT_EQ(invertedTriangles(sphere, u), 0);
}

TEST(AreaEqualization, IsDeterministic) {
  const TriangleMesh bunny = test::loadUnitTestMesh("bunny_npm.obj");
  const SphericalParameterization map = parameterizeOnSphere(bunny);
  ASSERT_TRUE(map.valid) << map.failure;
  Points a = map.sphere_positions, b = map.sphere_positions;
  AreaEqualizationOptions options;
  options.balance_sweeps = 50;
  options.energy_sweeps = 50;
  equalizeSphereAreas(bunny, a, options);
  equalizeSphereAreas(bunny, b, options);
  EXPECT_TRUE(a == b);
  EXPECT_FALSE(a == map.sphere_positions);
}

// The work budget bounds the time on a large mesh: the step stops within a sweep of it.
TEST(AreaEqualization, StopsAtItsWorkBudget) {
  const TriangleMesh dino = test::loadUnitTestMesh("dino.off");
  SphericalParameterization map = parameterizeOnSphere(dino);
  ASSERT_TRUE(map.valid) << map.failure;
  AreaEqualizationOptions options;
  options.max_updates = 20'000;
  const AreaEqualizationReport report = equalizeSphereAreas(dino, map.sphere_positions, options);
  EXPECT_GE(report.updates, options.max_updates);
  EXPECT_LT(report.updates, options.max_updates + dino.vertexCount());
  EXPECT_LT(report.sweeps, options.balance_sweeps);
  EXPECT_EQ(invertedTriangles(dino, map.sphere_positions), 0);
}

}  // namespace
}  // namespace dk
