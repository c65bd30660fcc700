#include "core/mesh/normalization.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/io/mesh_loading.h"
#include "core/mesh/mesh_topology.h"
#include "tests/core/support/test_pipeline.h"
#include "tests/core/support/test_shapes.h"

namespace dk {
namespace {

using test::dataPath;
using test::makeMesh;

// An irregular, outward-oriented tetrahedron: its volume centroid (the vertex mean) differs
// from its area-weighted surface centroid.
TriangleMesh skewTetrahedron() {
  return makeMesh({{0, 0, 0}, {4, 0, 0}, {0, 1, 0}, {0, 0, 2}},
                  {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}});
}

Eigen::Vector3d areaCentroid(const TriangleMesh& mesh) {
  double area = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (int f = 0; f < mesh.triangleCount(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(f, 0)).transpose();
    const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(f, 1)).transpose();
    const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(f, 2)).transpose();
    const double w = 0.5 * (b - a).cross(c - a).norm();
    area += w;
    moment += w * (a + b + c) / 3.0;
  }
  return moment / area;
}

double farthestUnitDistance(const TriangleMesh& mesh, const Normalization& n) {
  double farthest = 0.0;
  for (int i = 0; i < mesh.vertexCount(); ++i) {
    farthest = std::max(farthest, n.toUnit(mesh.vertices.row(i).transpose()).norm());
  }
  return farthest;
}

class NormalizationMeshTest : public ::testing::TestWithParam<const char*> {};

TEST_P(NormalizationMeshTest, FarthestVertexLiesOnTheUnitSphere) {
  const TriangleMesh mesh = loadMesh(dataPath(GetParam())).mesh;
  const bool closed = analyzeTopology(mesh).watertight;
  const Normalization n = computeNormalization(mesh, closed);
  EXPECT_NEAR(farthestUnitDistance(mesh, n), 1.0, 1e-12);

  const TriangleMesh mesh_unit = normalized(mesh, n);
  EXPECT_EQ(mesh_unit.triangles, mesh.triangles);
  EXPECT_NEAR(mesh_unit.vertices.rowwise().norm().maxCoeff(), 1.0, 1e-12);
  EXPECT_LE(mesh_unit.vertices.rowwise().norm().maxCoeff(), 1.0 + 1e-12);
}

INSTANTIATE_TEST_SUITE_P(NormalizationData, NormalizationMeshTest,
                         ::testing::Values("box_25mm.stl", "torus.stl", "bunny_npm.obj",
                                           "ycb_006_mustard_bottle.obj", "teapot_npm.obj",
                                           "stanford_bunny_open.obj"),
                         [](const ::testing::TestParamInfo<const char*>& param_info) {
                           std::string name = param_info.param;
                           return name.substr(0, name.find('.'));
                         });

TEST(NormalizationTest, VolumeCentroidOfTheBoxIsItsCentre) {
  const TriangleMesh mesh = loadMesh(dataPath("box_25mm.stl")).mesh;
  Eigen::AlignedBox3d box;
  for (int i = 0; i < mesh.vertexCount(); ++i) box.extend(mesh.vertices.row(i).transpose());
  const Normalization n = computeNormalization(mesh, true);
  EXPECT_LT((n.centroid - box.center()).norm(), 1e-9);
  // Centre to corner of the (nearly 25 mm, float32) cube.
  EXPECT_NEAR(n.lengthToInput(1.0), 0.5 * box.diagonal().norm(), 1e-9);
  EXPECT_NEAR(n.lengthToInput(1.0), 12.5 * std::sqrt(3.0), 1e-5);
}

TEST(NormalizationTest, VolumeCentroidOfATetrahedronIsTheVertexMean) {
  const TriangleMesh mesh = skewTetrahedron();
  const Eigen::Vector3d mean = mesh.vertices.colwise().mean().transpose();
  const Normalization n = computeNormalization(mesh, true);
  EXPECT_LT((n.centroid - mean).norm(), 1e-12);
  // The choice matters: the surface centroid is elsewhere.
  ASSERT_GT((areaCentroid(mesh) - mean).norm(), 0.05);
}

TEST(NormalizationTest, OpenOrUnorientedMeshesUseTheSurfaceCentroid) {
  const TriangleMesh mesh = skewTetrahedron();
  const Normalization n = computeNormalization(mesh, false);
  EXPECT_LT((n.centroid - areaCentroid(mesh)).norm(), 1e-12);
}

TEST(NormalizationTest, VolumeCentroidDoesNotDependOnTheWinding) {
  TriangleMesh inside_out = skewTetrahedron();
  inside_out.triangles.col(1).swap(inside_out.triangles.col(2));
  const Normalization a = computeNormalization(skewTetrahedron(), true);
  const Normalization b = computeNormalization(inside_out, true);
  EXPECT_LT((a.centroid - b.centroid).norm(), 1e-12);
  EXPECT_NEAR(a.scale, b.scale, 1e-12);
}

TEST(NormalizationTest, SurfaceCentroidDoesNotDependOnTessellation) {
  // A unit square split into 2 triangles on one half and 32 on the other: a vertex average
  // would move towards the fine half, the area-weighted centroid stays at the centre.
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3i> faces;
  points = {{0, 0, 0}, {0.5, 0, 0}, {0.5, 1, 0}, {0, 1, 0}};
  faces = {{0, 1, 2}, {0, 2, 3}};
  const int n = 4;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) points.emplace_back(0.5 + 0.5 * i / n, 1.0 * j / n, 0.0);
  }
  auto at = [&](int i, int j) { return 4 + j * (n + 1) + i; };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      faces.emplace_back(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      faces.emplace_back(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  }
  const TriangleMesh mesh = makeMesh(points, faces);
  // closed_and_oriented is a promise the caller may get wrong: a flat sheet has no volume.
  const Normalization normalization = computeNormalization(mesh, true);
  EXPECT_LT((normalization.centroid - Eigen::Vector3d(0.5, 0.5, 0.0)).norm(), 1e-12);
  EXPECT_NEAR(normalization.scale, 1.0 / std::sqrt(0.5), 1e-12);
}

TEST(NormalizationTest, RoundTripsBetweenFrames) {
  const TriangleMesh mesh = loadMesh(dataPath("duck.obj")).mesh;
  const Normalization n = computeNormalization(mesh, true);
  for (const Eigen::Vector3d& p_input :
       {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1.5, -2.0, 0.25), n.centroid,
        Eigen::Vector3d(mesh.vertices.row(17).transpose())}) {
    EXPECT_LT((n.toInput(n.toUnit(p_input)) - p_input).norm(), 1e-12 * (1.0 + p_input.norm()));
  }
  const Eigen::Vector3d p = mesh.vertices.row(3).transpose();
  const Eigen::Vector3d q = mesh.vertices.row(99).transpose();
  EXPECT_NEAR(n.lengthToInput((n.toUnit(p) - n.toUnit(q)).norm()), (p - q).norm(), 1e-12);
  EXPECT_LT(n.toUnit(n.centroid).norm(), 1e-15);
}

TEST(NormalizationTest, FollowsTranslationAndScaleOfTheObject) {
  const TriangleMesh mesh = loadMesh(dataPath("bunny_npm.obj")).mesh;
  TriangleMesh moved = mesh;
  const Eigen::RowVector3d shift(1000.0, -20.0, 3.5);
  moved.vertices = (moved.vertices * 3.0).rowwise() + shift;
  const Normalization a = computeNormalization(mesh, true);
  const Normalization b = computeNormalization(moved, true);
  EXPECT_LT((b.centroid - (3.0 * a.centroid + shift.transpose())).norm(), 1e-9);
  EXPECT_NEAR(b.scale * 3.0, a.scale, 1e-12 * a.scale);
  // The unit-frame shapes coincide.
  EXPECT_LT((normalized(mesh, a).vertices - normalized(moved, b).vertices).cwiseAbs().maxCoeff(),
            1e-9);
}

TEST(NormalizationTest, RejectsMeshesWithoutTriangles) {
  EXPECT_THROW(computeNormalization(TriangleMesh{}, true), std::invalid_argument);
}

}  // namespace
}  // namespace dk
