#include "core/mesh/surface_samples.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "core/mesh/surface_query.h"
#include "tests/core/support/test_shapes.h"

namespace dk {
namespace {

double area(const TriangleMesh& m) {
  double total = 0;
  for (int t = 0; t < m.triangleCount(); ++t) {
    const Eigen::Vector3d a = m.vertices.row(m.triangles(t, 0)),
                          b = m.vertices.row(m.triangles(t, 1)),
                          c = m.vertices.row(m.triangles(t, 2));
    total += 0.5 * (b - a).cross(c - a).norm();
  }
  return total;
}

// Each sample lies on its triangle, at its barycentric weights, with its face normal.
void expectOnTriangles(const TriangleMesh& m, const SurfaceSamples& s) {
  for (int k = 0; k < s.points.rows(); ++k) {
    const auto tri = m.triangles.row(s.triangles(k));
    ASSERT_GE(s.barycentric.row(k).minCoeff(), 0.0);
    ASSERT_NEAR(s.barycentric.row(k).sum(), 1.0, 1e-12);
    const Eigen::Vector3d p = s.barycentric(k, 0) * m.vertices.row(tri(0)) +
                              s.barycentric(k, 1) * m.vertices.row(tri(1)) +
                              s.barycentric(k, 2) * m.vertices.row(tri(2));
    ASSERT_LT((p - s.points.row(k).transpose()).norm(), 1e-12);
    const Eigen::Vector3d a = m.vertices.row(tri(0)), b = m.vertices.row(tri(1)),
                          c = m.vertices.row(tri(2));
    ASSERT_GT(s.normals.row(k).dot((b - a).cross(c - a).normalized()), 1.0 - 1e-12);
  }
}

TEST(EvenSamples, BigTrianglesGetGridsWhoseWeightsAddUpToTheArea) {
  const TriangleMesh cube = test::makeCube();
  const SurfaceSamples s = evenSamples(cube, 600);
  EXPECT_GE(s.points.rows(), 600);  // k^2 >= a triangle's share
  EXPECT_LT(s.points.rows(), 1200);
  EXPECT_NEAR(s.weights.sum(), area(cube), 1e-9 * area(cube));
  expectOnTriangles(cube, s);
}

TEST(EvenSamples, SmallTrianglesArePickedSystematically) {
  const TriangleMesh sphere = test::makeUvSphere(64, 128);  // 16k triangles
  const int count = 2000;
  const SurfaceSamples s = evenSamples(sphere, count);
  EXPECT_NEAR(static_cast<double>(s.points.rows()), count, 0.01 * count);
  EXPECT_NEAR(s.weights.sum(), area(sphere), 0.01 * area(sphere));
  expectOnTriangles(sphere, s);
}

TEST(EvenSamples, CellAreasAreFarMoreAccurateThanWithRandomSamples) {
  // What a Lloyd step reads: the area of a cell as the weights of its samples. Over caps of
  // the unit sphere holding about 16 samples, random samples miss by 1/sqrt(16) = 25% (RMS);
  // Morton-order systematic picks spread out and miss by about half that.
  const TriangleMesh sphere = test::makeUvSphere(64, 128);
  const int count = 4000;
  const double theta = std::sqrt(16.0 * 4.0 / count);  // pi theta^2 = 16 * 4 pi / count
  const double cap = 2.0 * std::numbers::pi * (1.0 - std::cos(theta));
  auto rmsError = [&](const SurfaceSamples& s) {
    std::mt19937 rng(7);
    std::normal_distribution<double> g;
    double sum2 = 0;
    const int caps = 400;
    for (int c = 0; c < caps; ++c) {
      const Eigen::Vector3d u = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
      double w = 0;
      for (int k = 0; k < s.points.rows(); ++k)
        if (s.points.row(k).normalized().dot(u) > std::cos(theta)) w += s.weights(k);
      sum2 += (w / cap - 1.0) * (w / cap - 1.0);
    }
    return std::sqrt(sum2 / caps);
  };
  const double even = rmsError(evenSamples(sphere, count));
  const double random = rmsError(sampleSurface(sphere, count));
  EXPECT_GT(random, 0.18);  // the statistics above hold
  EXPECT_LT(even, 0.6 * random);
}

TEST(EvenSamples, AreDeterministicAndSamplerMatchesTheFunction) {
  const TriangleMesh sphere = test::makeUvSphere(16, 32);
  const SurfaceSamples a = evenSamples(sphere, 300);
  const EvenSampler sampler(sphere);
  const SurfaceSamples b = sampler.sample(300);
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.weights, b.weights);
  EXPECT_THROW(sampler.sample(0), std::invalid_argument);
}

TEST(SurfaceQuery, BoundedClosestPointEqualsTheUnboundedOne) {
  const TriangleMesh sphere = test::makeUvSphere(32, 64);
  const SurfaceQuery q(sphere);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng)), n = p.normalized();
    const ClosestPoint exact = q.closestPoint(p, n);
    // Radii above the distance, equal to it, and too small (the query then falls back).
    for (double radius : {exact.distance * 3.0 + 1e-3, exact.distance, 0.5 * exact.distance, 0.0}) {
      const ClosestPoint bounded = q.closestPoint(p, n, radius);
      ASSERT_EQ(bounded.triangle, exact.triangle) << "radius " << radius;
      ASSERT_EQ(bounded.point, exact.point);
    }
  }
}

}  // namespace
}  // namespace dk
