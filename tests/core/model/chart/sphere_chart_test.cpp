#include "core/model/chart/sphere_chart.h"

#include <gtest/gtest.h>

#include <random>

#include "core/model/chart/spherical_fit.h"
#include "core/model/chart/spherical_parameterization.h"
#include "core/model/implosion.h"
#include "tests/core/support/test_pipeline.h"
#include "tests/core/support/test_shapes.h"

namespace dk {
namespace {

// A mesh in the unit frame (centred, farthest vertex at 1).
TriangleMesh unitFrame(TriangleMesh m) {
  const Eigen::RowVector3d c = m.vertices.colwise().mean();
  m.vertices.rowwise() -= c;
  m.vertices /= m.vertices.rowwise().norm().maxCoeff();
  return m;
}

// Random points of the mesh go to the sphere and back to themselves: all within `worst` of the
// object's size, and a share `exact_share` within 1e-9 of it.
void expectRoundTrips(const TriangleMesh& mesh, const SphereChart& chart, double worst,
                      double exact_share) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> pick(0, mesh.triangleCount() - 1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double size = mesh.vertices.rowwise().norm().maxCoeff();
  const int count = 500;
  int exact = 0;
  for (int k = 0; k < count; ++k) {
    const int t = pick(rng);
    double a = u(rng), b = u(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    const ChartPoint p{t, Eigen::Vector3d(1 - a - b, a, b)};
    const Eigen::Vector3d on_surface = chart.toSurface(p);
    const ChartPoint back = chart.locate(chart.toSphere(p), (t * 7) % mesh.triangleCount());
    const double error = (chart.toSurface(back) - on_surface).norm() / size;
    ASSERT_LT(error, worst) << "sample " << k;
    exact += error < 1e-9;
  }
  EXPECT_GE(exact, exact_share * count);
}

TEST(SphereChart, LocatesEveryDirectionEvenWhereTheImageDoesNotTileTheSphere) {
  // Regression (fuzzer, cube_vertex_pulled_far.obj): a poor parameterisation can leave
  // directions in no image triangle's cone; locate returned triangle -1 for them, which the
  // fit then read out of bounds. Here a tetrahedron's image lies in the upper hemisphere.
  const TriangleMesh tetra = test::makeTetrahedron();
  Points image = tetra.vertices;
  image.col(2).array() += 3.0;
  image.rowwise().normalize();
  const SphereChart chart(tetra, image);
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d u = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    for (const int hint : {-1, k % tetra.triangleCount()}) {
      const ChartPoint p = chart.locate(u, hint);
      ASSERT_GE(p.triangle, 0) << "direction " << u.transpose();
      ASSERT_LT(p.triangle, tetra.triangleCount());
      EXPECT_TRUE(p.barycentric.allFinite());
      EXPECT_GE(p.barycentric.minCoeff(), 0.0);
      EXPECT_NEAR(p.barycentric.sum(), 1.0, 1e-12);
      EXPECT_TRUE(chart.toSurface(p).allFinite());
    }
  }
}

TEST(SphereChart, SphereMapsToItself) {
  const TriangleMesh sphere = test::makeUvSphere(16, 32);
  Points directions = sphere.vertices;
  directions.rowwise().normalize();
  const SphereChart chart(sphere, directions);
  expectRoundTrips(sphere, chart, 1e-12, 1.0);
  const Eigen::Vector3d u = Eigen::Vector3d(0.3, -0.2, 0.9).normalized();
  EXPECT_LT((chart.toSphere(chart.locate(u)) - u).norm(), 1e-12);
}

TEST(SphereChart, WalksStayPreciseWhereTheConformalMapShrinksAFoot) {
  // dino.off's feet come out 1e-10 of the sphere's area, with images of triangles 1e-7 across
  // and less: far below a float BVH's precision (6e-8 at 1), near double's for unit vectors
  // (1e-16), which bounds the round trip there: 1e-5 of the size at worst; 13% of the samples,
  // on the limbs, come back between 1e-9 and that.
  const TriangleMesh dino = unitFrame(test::loadTestMesh("dino.off"));
  const SphericalParameterization map = parameterizeOnSphere(dino);
  ASSERT_TRUE(map.valid) << map.failure;
  expectRoundTrips(dino, SphereChart(dino, map.sphere_positions), 1e-5, 0.8);
}

TEST(SphereChart, OpenMeshIsRejected) {
  TriangleMesh m = test::makeCube();
  m.triangles.conservativeResize(m.triangleCount() - 1, 3);
  Points u = m.vertices;
  u.rowwise().normalize();
  EXPECT_THROW(SphereChart(m, u), std::invalid_argument);
}

// The fit through the sphere is one-to-one by construction and spreads nodes by area: on the
// dino it must cover the limbs much better than TI pulled back through the conformal map
// (no Lloyd steps), and leave no node on the surface folded.
TEST(SphericalFit, CoversTheDinoBetterThanTheConformalMap) {
  const TriangleMesh dino = unitFrame(test::loadTestMesh("dino.off"));
  const SphericalParameterization map = parameterizeOnSphere(dino);
  ASSERT_TRUE(map.valid) << map.failure;
  const SphereChart chart(dino, map.sphere_positions);
  const SurfaceQuery surface(dino);
  const std::vector<TessellatedSphere> hierarchy = buildTessellatedSphereHierarchy(3);
  SphericalFitOptions conformal;
  conformal.coarse_iterations = conformal.level_iterations = 0;
  const ImplosionResult start = fitThroughSphere(hierarchy, surface, chart, conformal);
  const ImplosionResult fit = fitThroughSphere(hierarchy, surface, chart);
  EXPECT_EQ(fit.quality.folded_nodes, 0);
  EXPECT_LT(fit.quality.coverage_mean, 0.6 * start.quality.coverage_mean);
  EXPECT_LT(fit.quality.coverage_max, start.quality.coverage_max);
  for (int i = 0; i < hierarchy.back().nodeCount(); ++i)
    if (!fit.bridging[i]) {
      ASSERT_LT(fit.node_distance[i], 1e-9) << "node " << i;
    }
}

}  // namespace
}  // namespace dk
