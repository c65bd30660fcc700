#include "core/model/chart/spherical_parameterization.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "core/io/mesh_loading.h"
#include "core/util/errors.h"
#include "tests/core/support/test_shapes.h"

namespace dk {
namespace {

std::string dataPath(const std::string& name) {
  return std::string(DKGRASP_TEST_DATA) + "/" + name;
}

// The unit frame of the callers: bounding-box centre at the origin, farthest vertex at 1.
TriangleMesh toUnitFrame(TriangleMesh mesh) {
  const Eigen::RowVector3d centre =
      0.5 * (mesh.vertices.colwise().minCoeff() + mesh.vertices.colwise().maxCoeff());
  mesh.vertices.rowwise() -= centre;
  mesh.vertices /= mesh.vertices.rowwise().norm().maxCoeff();
  return mesh;
}

TriangleMesh loadUnit(const std::string& name) {
  return toUnitFrame(loadMesh(dataPath(name)).mesh);
}

struct TimedMap {
  SphericalParameterization map;
  double milliseconds = 0.0;
};

TimedMap timedParameterization(const TriangleMesh& mesh,
                               const SphericalParameterizationOptions& options = {}) {
  const auto start = std::chrono::steady_clock::now();
  TimedMap timed{parameterizeOnSphere(mesh, options)};
  timed.milliseconds =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return timed;
}

// One line per mesh in the test log, so that a regression in speed or quality shows.
void printFigures(const std::string& name, const TriangleMesh& mesh, const TimedMap& timed) {
  const double distortion = timed.map.sphere_positions.rows() == mesh.vertexCount()
                                ? areaDistortion(mesh, timed.map.sphere_positions)
                                : std::nan("");
  std::printf(
      "[ sphere   ] %-28s V=%6d iterations=%3d sphericity=%.1e inverted=%d untangled=%d "
      "distortion=%.3g centroid=%.1e time=%.0f ms%s%s\n",
      name.c_str(), mesh.vertexCount(), timed.map.iterations, timed.map.sphericity,
      timed.map.inverted_triangles, timed.map.untangled_vertices, distortion,
      timed.map.centroid_offset, timed.milliseconds,
      timed.map.valid ? "" : " INVALID: ", timed.map.failure.c_str());
}

// Largest angle (radians) between corresponding rows of a and b.
double largestAngle(const Points& a, const Points& b) {
  double largest = 0.0;
  for (int i = 0; i < a.rows(); ++i) {
    const Eigen::Vector3d p = a.row(i).transpose();
    const Eigen::Vector3d q = b.row(i).transpose();
    largest = std::max(largest, std::atan2(p.cross(q).norm(), p.dot(q)));
  }
  return largest;
}

void expectUnitRows(const Points& u) {
  ASSERT_GT(u.rows(), 0);
  EXPECT_LT((u.rowwise().norm().array() - 1.0).abs().maxCoeff(), 1e-12);
}

// Each vertex's share of the surface area (a third of every incident triangle).
Eigen::VectorXd areaWeights(const TriangleMesh& mesh) {
  Eigen::VectorXd w = Eigen::VectorXd::Zero(mesh.vertexCount());
  for (int f = 0; f < mesh.triangleCount(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(f, 0)).transpose();
    const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(f, 1)).transpose();
    const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(f, 2)).transpose();
    for (int k = 0; k < 3; ++k) w[mesh.triangles(f, k)] += (b - a).cross(c - a).norm() / 6.0;
  }
  return w / w.sum();
}

TriangleMesh withoutTriangle(const TriangleMesh& mesh, int f) {
  TriangleMesh open = mesh;
  open.triangles.resize(mesh.triangleCount() - 1, 3);
  open.triangles << mesh.triangles.topRows(f),
      mesh.triangles.bottomRows(mesh.triangleCount() - f - 1);
  return open;
}

TEST(SphericalParameterizationTest, UvSphereMapsToItself) {
  const TriangleMesh sphere = test::makeUvSphere(24, 48);
  const TimedMap timed = timedParameterization(sphere);
  printFigures("uv sphere 24x48", sphere, timed);
  ASSERT_TRUE(timed.map.valid) << timed.map.failure;
  EXPECT_EQ(timed.map.inverted_triangles, 0);
  expectUnitRows(timed.map.sphere_positions);
  // Already round and centred: neither the flow nor the centring may turn or slide it.
  EXPECT_LT(largestAngle(timed.map.sphere_positions, sphere.vertices), 1e-6);
  EXPECT_LT(areaDistortion(sphere, timed.map.sphere_positions), 1.02);
}

TEST(SphericalParameterizationTest, BumpySphereMapsNearlyRadially) {
  TriangleMesh bumpy = test::makeUvSphere(32, 64);
  for (int i = 0; i < bumpy.vertexCount(); ++i) {
    const Eigen::Vector3d p = bumpy.vertices.row(i).transpose();
    bumpy.vertices.row(i) *= 1.0 + 0.1 * p.x() * p.y() * p.z();
  }
  const TimedMap timed = timedParameterization(bumpy);
  printFigures("bumpy sphere 32x64", bumpy, timed);
  ASSERT_TRUE(timed.map.valid) << timed.map.failure;
  EXPECT_GT(timed.map.iterations, 0);
  // The conformal map of a slightly bumpy sphere is nearly the radial one (measured 1.4e-3).
  EXPECT_LT(largestAngle(timed.map.sphere_positions, bumpy.vertices), 0.01);
}

TEST(SphericalParameterizationTest, CubeIsValid) {
  const TriangleMesh cube = test::makeCube(1.0 / std::sqrt(3.0));
  const TimedMap timed = timedParameterization(cube);
  printFigures("cube", cube, timed);
  ASSERT_TRUE(timed.map.valid) << timed.map.failure;
  EXPECT_EQ(timed.map.inverted_triangles, 0);
  expectUnitRows(timed.map.sphere_positions);
  // By symmetry the eight corners go to the corners of a cube inscribed in the sphere.
  EXPECT_LT(largestAngle(timed.map.sphere_positions, cube.vertices), 1e-6);
}

TEST(SphericalParameterizationTest, LPrismIsValid) {
  const TriangleMesh prism = toUnitFrame(test::makeLPrism());
  const TimedMap timed = timedParameterization(prism);
  printFigures("L prism", prism, timed);
  ASSERT_TRUE(timed.map.valid) << timed.map.failure;
  EXPECT_EQ(timed.map.inverted_triangles, 0);
  expectUnitRows(timed.map.sphere_positions);
}

TEST(SphericalParameterizationTest, TetrahedronIsValid) {
  const TriangleMesh tetrahedron = test::makeTetrahedron();
  const TimedMap timed = timedParameterization(tetrahedron);
  ASSERT_TRUE(timed.map.valid) << timed.map.failure;
  EXPECT_LT(largestAngle(timed.map.sphere_positions, tetrahedron.vertices), 1e-6);
}

class SphericalParameterizationRealMeshTest : public ::testing::TestWithParam<const char*> {};

TEST_P(SphericalParameterizationRealMeshTest, GivesAValidMap) {
  const TriangleMesh mesh = loadUnit(GetParam());
  const TimedMap timed = timedParameterization(mesh);
  printFigures(GetParam(), mesh, timed);
  ASSERT_TRUE(timed.map.valid) << timed.map.failure;
  EXPECT_EQ(timed.map.inverted_triangles, 0);
  EXPECT_TRUE(timed.map.failure.empty());
  expectUnitRows(timed.map.sphere_positions);
  EXPECT_TRUE(std::isfinite(areaDistortion(mesh, timed.map.sphere_positions)));
  EXPECT_LT(timed.map.centroid_offset, 1e-5);
}

// The protrusions the shrink-wrap cannot reach (dino legs, bunny ears) are what this is for.
INSTANTIATE_TEST_SUITE_P(SphericalParameterization, SphericalParameterizationRealMeshTest,
                         ::testing::Values("spool.off", "bunny_npm.obj", "duck.obj", "dino.off",
                                           "ycb_006_mustard_bottle.obj", "ycb_004_sugar_box.obj"),
                         [](const auto& param_info) {
                           std::string name = param_info.param;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

TEST(SphericalParameterizationTest, MobiusCentringBalancesTheSurface) {
  const TriangleMesh bunny = loadUnit("bunny_npm.obj");
  const Eigen::VectorXd w = areaWeights(bunny);
  SphericalParameterizationOptions uncentred;
  uncentred.mobius_iterations = 0;
  const SphericalParameterization raw = parameterizeOnSphere(bunny, uncentred);
  const SphericalParameterization centred = parameterizeOnSphere(bunny);
  ASSERT_TRUE(raw.valid) << raw.failure;
  ASSERT_TRUE(centred.valid) << centred.failure;
  const double raw_offset = (w.transpose() * raw.sphere_positions).norm();
  const double centred_offset = (w.transpose() * centred.sphere_positions).norm();
  std::printf("[ sphere   ] bunny centroid offset %.2e -> %.2e, distortion %.3g -> %.3g\n",
              raw_offset, centred_offset, areaDistortion(bunny, raw.sphere_positions),
              areaDistortion(bunny, centred.sphere_positions));
  EXPECT_GT(raw_offset, 1e-3);  // else this test shows nothing
  EXPECT_LT(centred_offset, 1e-5);
  EXPECT_NEAR(centred.centroid_offset, centred_offset, 1e-12);
}

TEST(SphericalParameterizationTest, IsDeterministic) {
  const TriangleMesh duck = loadUnit("duck.obj");
  const SphericalParameterization first = parameterizeOnSphere(duck);
  const SphericalParameterization second = parameterizeOnSphere(duck);
  ASSERT_TRUE(first.valid) << first.failure;
  EXPECT_EQ(first.iterations, second.iterations);
  EXPECT_TRUE(first.sphere_positions == second.sphere_positions);  // bit for bit
}

TEST(SphericalParameterizationTest, RotatingAndScalingTheInputRotatesTheMap) {
  // The flow, the centring and the checks are all rotation-equivariant and scale-invariant.
  const TriangleMesh duck = loadUnit("duck.obj");
  const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, -2.0, 0.5).normalized()).toRotationMatrix();
  const TriangleMesh moved =
      test::transformed(duck, rotation, Eigen::Vector3d(0.3, -0.1, 0.2), 0.5);
  const SphericalParameterization original = parameterizeOnSphere(duck);
  const SphericalParameterization turned = parameterizeOnSphere(moved);
  ASSERT_TRUE(original.valid) << original.failure;
  ASSERT_TRUE(turned.valid) << turned.failure;
  const Points expected = original.sphere_positions * rotation.transpose();
  EXPECT_LT(largestAngle(turned.sphere_positions, expected), 1e-6);
}

TEST(SphericalParameterizationTest, OpenMeshIsRejected) {
  const TriangleMesh open = withoutTriangle(test::makeUvSphere(12, 24), 5);
  SphericalParameterization map;
  ASSERT_NO_THROW(map = parameterizeOnSphere(open));
  EXPECT_FALSE(map.valid);
  EXPECT_NE(map.failure.find("open surface"), std::string::npos) << map.failure;
  EXPECT_EQ(map.sphere_positions.rows(), 0);
}

TEST(SphericalParameterizationTest, OpenStanfordBunnyIsRejected) {
  const TriangleMesh bunny = loadUnit("stanford_bunny_open.obj");
  const TimedMap timed = timedParameterization(bunny);
  printFigures("stanford_bunny_open.obj", bunny, timed);
  EXPECT_FALSE(timed.map.valid);
  EXPECT_NE(timed.map.failure.find("open surface"), std::string::npos) << timed.map.failure;
}

TEST(SphericalParameterizationTest, TorusIsRejected) {
  const TriangleMesh torus = loadUnit("torus.stl");
  const SphericalParameterization map = parameterizeOnSphere(torus);
  EXPECT_FALSE(map.valid);
  EXPECT_NE(map.failure.find("genus 1"), std::string::npos) << map.failure;
}

TEST(SphericalParameterizationTest, InwardMeshIsRejected) {
  TriangleMesh inward = test::makeCube();
  inward.triangles.col(1).swap(inward.triangles.col(2));
  const SphericalParameterization map = parameterizeOnSphere(inward);
  EXPECT_FALSE(map.valid);
  EXPECT_NE(map.failure.find("inward"), std::string::npos) << map.failure;
}

TEST(SphericalParameterizationTest, UnusedVertexIsRejected) {
  TriangleMesh cube = test::makeCube();
  cube.vertices.conservativeResize(9, 3);
  cube.vertices.row(8) << 0.0, 0.0, 0.0;
  const SphericalParameterization map = parameterizeOnSphere(cube);
  EXPECT_FALSE(map.valid);
  EXPECT_NE(map.failure.find("used by no triangle"), std::string::npos) << map.failure;
}

TEST(SphericalParameterizationTest, TooFewIterationsAreReported) {
  const TriangleMesh dino = loadUnit("dino.off");
  SphericalParameterizationOptions options;
  options.max_iterations = 1;
  const SphericalParameterization map = parameterizeOnSphere(dino, options);
  EXPECT_FALSE(map.valid);
  EXPECT_EQ(map.iterations, 1);
  EXPECT_NE(map.failure.find("had not settled"), std::string::npos) << map.failure;
  EXPECT_EQ(map.sphere_positions.rows(), dino.vertexCount());  // still there to inspect
}

TEST(SphericalParameterizationTest, ZeroAreaTriangleDoesNotBreakTheFlow) {
  // Cube with vertex 8 at the midpoint of edge 0-1: the triangle (0, 1, 8) has zero area and
  // infinite cotangents, the case the clamp is for.
  TriangleMesh cube = test::makeCube(1.0 / std::sqrt(3.0));
  int split = -1;
  for (int f = 0; f < cube.triangleCount() && split < 0; ++f)
    for (int k = 0; k < 3; ++k)
      if (cube.triangles(f, k) == 0 && cube.triangles(f, (k + 1) % 3) == 1) split = f;
  ASSERT_GE(split, 0);
  const int c = cube.triangles(split, 0) + cube.triangles(split, 1) + cube.triangles(split, 2) - 1;
  cube.vertices.conservativeResize(9, 3);
  cube.vertices.row(8) = 0.5 * (cube.vertices.row(0) + cube.vertices.row(1));
  cube.triangles.conservativeResize(14, 3);
  cube.triangles.row(split) << 0, 8, c;
  cube.triangles.row(12) << 8, 1, c;
  cube.triangles.row(13) << 0, 1, 8;
  SphericalParameterization map;
  ASSERT_NO_THROW(map = parameterizeOnSphere(cube));
  printFigures("cube + zero-area triangle", cube, TimedMap{map});
  ASSERT_EQ(map.sphere_positions.rows(), 9) << map.failure;
  EXPECT_TRUE(map.sphere_positions.allFinite());
  // The flow rounds the cube, which lifts vertex 8 off the edge to the outside.
  EXPECT_TRUE(map.valid) << map.failure;
}

TEST(SphericalParameterizationTest, BadInputThrows) {
  EXPECT_THROW(parameterizeOnSphere(TriangleMesh{}), std::invalid_argument);
  TriangleMesh bad_index = test::makeCube();
  bad_index.triangles(3, 1) = 8;
  EXPECT_THROW(parameterizeOnSphere(bad_index), std::invalid_argument);
  TriangleMesh nan = test::makeCube();
  nan.vertices(2, 0) = std::nan("");
  EXPECT_THROW(parameterizeOnSphere(nan), std::invalid_argument);
  SphericalParameterizationOptions options;
  options.time_step = 0.0;
  EXPECT_THROW(parameterizeOnSphere(test::makeCube(), options), OptionError);
}

TEST(SphericalParameterizationTest, AreaDistortionMeasuresUnevenArea) {
  const TriangleMesh sphere = test::makeUvSphere(24, 48);
  EXPECT_LT(areaDistortion(sphere, sphere.vertices), 1.02);
  // Squashing the directions towards the equator crowds the caps' area onto a band.
  Points squashed = sphere.vertices;
  squashed.col(2) *= 0.3;
  const double uneven = areaDistortion(sphere, squashed);
  EXPECT_GT(uneven, 2.0);
  EXPECT_THROW(areaDistortion(sphere, squashed.topRows(3)), std::invalid_argument);
}

}  // namespace
}  // namespace dk
