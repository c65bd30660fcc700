#include "core/mesh/mesh_topology.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/mesh_loading.h"
#include "core/mesh/mesh_repair.h"
#include "tests/core/support/test_pipeline.h"
#include "tests/core/support/test_shapes.h"

namespace dk {
namespace {

using test::dataPath;
using test::makeMesh;

constexpr double kPi = 3.14159265358979323846;

// Outward-oriented tetrahedron with its apex on +z, shifted by `offset`.
TriangleMesh tetrahedron(const Eigen::Vector3d& offset = Eigen::Vector3d::Zero()) {
  return makeMesh({offset, offset + Eigen::Vector3d(1, 0, 0), offset + Eigen::Vector3d(0, 1, 0),
                   offset + Eigen::Vector3d(0, 0, 1)},
                  {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}});
}

TriangleMesh concatenate(const TriangleMesh& a, const TriangleMesh& b) {
  TriangleMesh mesh;
  mesh.vertices.resize(a.vertexCount() + b.vertexCount(), 3);
  mesh.vertices << a.vertices, b.vertices;
  mesh.triangles.resize(a.triangleCount() + b.triangleCount(), 3);
  mesh.triangles << a.triangles, (b.triangles.array() + a.vertexCount()).matrix();
  return mesh;
}

double signedVolume(const TriangleMesh& mesh) {
  double volume = 0.0;
  for (int f = 0; f < mesh.triangleCount(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(f, 0)).transpose();
    const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(f, 1)).transpose();
    const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(f, 2)).transpose();
    volume += a.dot(b.cross(c)) / 6.0;
  }
  return volume;
}

void flipAll(TriangleMesh& mesh) { mesh.triangles.col(1).swap(mesh.triangles.col(2)); }

bool contains(const std::vector<std::string>& lines, const std::string& line) {
  return std::find(lines.begin(), lines.end(), line) != lines.end();
}

// The OBJ's own indexed faces, read without the loader so that nothing is cleaned.
TriangleMesh readRawObj(const std::string& path) {
  std::ifstream in(path);
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3i> faces;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string kind;
    words >> kind;
    if (kind == "v") {
      Eigen::Vector3d p;
      words >> p.x() >> p.y() >> p.z();
      points.push_back(p);
    } else if (kind == "f") {
      Eigen::Vector3i t;
      words >> t[0] >> t[1] >> t[2];
      faces.push_back(t.array() - 1);
    }
  }
  return makeMesh(points, faces);
}

TEST(MeshTopologyTest, TetrahedronIsWatertightGenusZero) {
  const MeshTopology topology = analyzeTopology(tetrahedron());
  EXPECT_EQ(topology.components, 1);
  EXPECT_EQ(topology.boundary_edges, 0);
  EXPECT_EQ(topology.boundary_loops, 0);
  EXPECT_EQ(topology.non_manifold_edges, 0);
  EXPECT_EQ(topology.non_manifold_vertices, 0);
  EXPECT_EQ(topology.inconsistent_edges, 0);
  EXPECT_TRUE(topology.watertight);
  ASSERT_TRUE(topology.genus.has_value());
  EXPECT_EQ(*topology.genus, 0);
  EXPECT_TRUE(topologyWarnings(topology).empty());
}

TEST(MeshTopologyTest, EmptyMeshHasNothing) {
  const MeshTopology topology = analyzeTopology(TriangleMesh{});
  EXPECT_EQ(topology.components, 0);
  EXPECT_FALSE(topology.watertight);
  EXPECT_FALSE(topology.genus.has_value());
}

TEST(MeshTopologyTest, BoxIsWatertightGenusZero) {
  const MeshTopology topology = analyzeTopology(loadMesh(dataPath("box_25mm.stl")).mesh);
  EXPECT_TRUE(topology.watertight);
  EXPECT_EQ(topology.components, 1);
  ASSERT_TRUE(topology.genus.has_value());
  EXPECT_EQ(*topology.genus, 0);
}

TEST(MeshTopologyTest, TorusHasGenusOne) {
  const MeshTopology topology = analyzeTopology(loadMesh(dataPath("torus.stl")).mesh);
  EXPECT_TRUE(topology.watertight);
  ASSERT_TRUE(topology.genus.has_value());
  EXPECT_EQ(*topology.genus, 1);
  EXPECT_TRUE(
      contains(topologyWarnings(topology), "genus 1 (not genus 0: the model may bridge holes)"));
}

TEST(MeshTopologyTest, GenusSumsOverComponents) {
  TriangleMesh two =
      concatenate(loadMesh(dataPath("torus.stl")).mesh, loadMesh(dataPath("torus.stl")).mesh);
  two.vertices.bottomRows(two.vertexCount() / 2).col(2).array() += 100.0;
  const MeshTopology topology = analyzeTopology(two);
  EXPECT_EQ(topology.components, 2);
  ASSERT_TRUE(topology.genus.has_value());
  EXPECT_EQ(*topology.genus, 2);
}

TEST(MeshTopologyTest, OpenStanfordBunnyHasFiveHoles) {
  const MeshTopology topology = analyzeTopology(loadMesh(dataPath("stanford_bunny_open.obj")).mesh);
  EXPECT_EQ(topology.boundary_edges, 223);
  EXPECT_EQ(topology.boundary_loops, 5);
  EXPECT_EQ(topology.components, 1);
  EXPECT_FALSE(topology.watertight);
  EXPECT_FALSE(topology.genus.has_value());
  EXPECT_TRUE(contains(topologyWarnings(topology), "open surface: 223 boundary edges in 5 loops"));
}

TEST(MeshTopologyTest, TeapotIsOpenWithThreeComponentsAndAPinch) {
  const MeshTopology topology = analyzeTopology(loadMesh(dataPath("teapot_npm.obj")).mesh);
  EXPECT_EQ(topology.components, 3);
  EXPECT_EQ(topology.boundary_edges, 64);
  EXPECT_EQ(topology.boundary_loops, 6);
  EXPECT_EQ(topology.non_manifold_edges, 0);
  EXPECT_EQ(topology.non_manifold_vertices, 1);
  EXPECT_FALSE(topology.watertight);
  EXPECT_FALSE(topology.genus.has_value());
  const std::vector<std::string> warnings = topologyWarnings(topology);
  EXPECT_TRUE(contains(warnings, "3 components"));
  EXPECT_TRUE(contains(warnings, "open surface: 64 boundary edges in 6 loops"));
  EXPECT_TRUE(contains(warnings, "non-manifold: 1 vertex"));
}

TEST(MeshTopologyTest, HolesTouchingAtAPinchAreTwoLoops) {
  // A quad (0 3 4 5) and a triangle (1 2 4) touching at vertex 4 only. The walk from edge 0-3
  // reaches 4 first; it must continue along the quad, not into the triangle's edges, which are
  // listed first at vertex 4.
  const TriangleMesh pinch =
      makeMesh({{0, 0, 0}, {2, 1, 0}, {2, 2, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}},
               {{0, 3, 4}, {0, 4, 5}, {1, 2, 4}});
  const MeshTopology topology = analyzeTopology(pinch);
  EXPECT_EQ(topology.components, 1);
  EXPECT_EQ(topology.boundary_edges, 7);
  EXPECT_EQ(topology.boundary_loops, 2);
  EXPECT_EQ(topology.non_manifold_vertices, 1);
  EXPECT_FALSE(topology.watertight);
}

TEST(MeshTopologyTest, TetrahedraSharingAVertexAreNotManifold) {
  TriangleMesh two = concatenate(tetrahedron(), tetrahedron(Eigen::Vector3d(0, 0, -1)));
  // Weld the apex of the second onto the base corner of the first.
  TriangleMesh welded = two;
  cleanMesh(welded, 1e-7);
  ASSERT_EQ(welded.vertexCount(), 7);
  const MeshTopology topology = analyzeTopology(welded);
  EXPECT_EQ(topology.components, 1);
  EXPECT_EQ(topology.non_manifold_vertices, 1);
  EXPECT_EQ(topology.boundary_edges, 0);
  EXPECT_FALSE(topology.watertight);
  EXPECT_FALSE(topology.genus.has_value());
}

TEST(MeshTopologyTest, ThreeTrianglesOnOneEdgeAreNonManifold) {
  const TriangleMesh fins = makeMesh({{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {-1, -1, 0}},
                                     {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}});
  const MeshTopology topology = analyzeTopology(fins);
  EXPECT_EQ(topology.non_manifold_edges, 1);
  EXPECT_EQ(topology.boundary_edges, 6);
  EXPECT_TRUE(contains(topologyWarnings(topology), "non-manifold: 1 edge"));
}

TEST(MeshTopologyTest, CountsInconsistentEdgesOncePerEdge) {
  TriangleMesh mesh = tetrahedron();
  std::swap(mesh.triangles(3, 1), mesh.triangles(3, 2));  // one face turned over: 3 bad edges
  const MeshTopology topology = analyzeTopology(mesh);
  EXPECT_EQ(topology.inconsistent_edges, 3);
  EXPECT_FALSE(topology.watertight);
  ASSERT_TRUE(topology.genus.has_value());  // closed and orientable, just badly wound
  EXPECT_EQ(*topology.genus, 0);
}

TEST(MeshTopologyTest, ShuffledBlobbyIsRepairedConsistentAndOutward) {
  TriangleMesh mesh = readMeshFile(dataPath("blobby_shuffled_orientation.off")).mesh;
  cleanMesh(mesh, LoadOptions{}.weld_tolerance);
  const MeshTopology before = analyzeTopology(mesh);
  EXPECT_GT(before.inconsistent_edges, 0);
  EXPECT_EQ(before.boundary_edges, 0);
  EXPECT_FALSE(before.watertight);

  const OrientationRepair repair = repairOrientation(mesh);
  EXPECT_TRUE(repair.consistent);
  EXPECT_GT(repair.faces_flipped, 0);
  const MeshTopology after = analyzeTopology(mesh);
  EXPECT_EQ(after.inconsistent_edges, 0);
  EXPECT_TRUE(after.watertight);
  ASSERT_TRUE(after.genus.has_value());
  EXPECT_EQ(*after.genus, 0);
  EXPECT_GT(signedVolume(mesh), 0.0);
}

// The loader hands on the repaired mesh with its repair and topology (the pipeline reads them).
TEST(MeshTopologyTest, LoadMeshRepairsTheOrientationAndFindsTheTopology) {
  const LoadedMesh loaded = loadMesh(dataPath("blobby_shuffled_orientation.off"));
  EXPECT_GT(loaded.orientation.faces_flipped, 0);
  EXPECT_TRUE(loaded.orientation.consistent);
  EXPECT_TRUE(loaded.topology.watertight);
  EXPECT_TRUE(loaded.topology.closedGenusZero());
  EXPECT_EQ(analyzeTopology(loaded.mesh).inconsistent_edges, 0);
  const std::vector<std::string> warnings = loaded.warnings();
  EXPECT_NE(std::find_if(warnings.begin(), warnings.end(),
                         [](const std::string& w) { return w.rfind("orientation: ", 0) == 0; }),
            warnings.end());
}

TEST(MeshTopologyTest, RepairIsDeterministic) {
  const TriangleMesh input = loadMesh(dataPath("blobby_shuffled_orientation.off")).mesh;
  TriangleMesh a = input;
  TriangleMesh b = input;
  repairOrientation(a);
  repairOrientation(b);
  EXPECT_EQ(a.triangles, b.triangles);
}

TEST(MeshTopologyTest, InsideOutBoxIsTurnedOutward) {
  TriangleMesh mesh = loadMesh(dataPath("box_25mm.stl")).mesh;
  ASSERT_GT(signedVolume(mesh), 0.0);
  flipAll(mesh);
  const OrientationRepair repair = repairOrientation(mesh);
  EXPECT_TRUE(repair.consistent);
  EXPECT_TRUE(repair.outward_flipped);
  EXPECT_EQ(repair.faces_flipped, 12);
  EXPECT_NEAR(signedVolume(mesh), 25.0 * 25.0 * 25.0, 1e-2);  // float32 corners
}

TEST(MeshTopologyTest, OnlyTheInvertedComponentIsFlipped) {
  TriangleMesh inverted = tetrahedron(Eigen::Vector3d(5, 0, 0));
  flipAll(inverted);
  TriangleMesh mesh = concatenate(tetrahedron(), inverted);
  const OrientationRepair repair = repairOrientation(mesh);
  EXPECT_TRUE(repair.outward_flipped);
  EXPECT_EQ(repair.faces_flipped, 4);
  EXPECT_EQ(mesh.triangles.topRows(4), tetrahedron().triangles);
  EXPECT_NEAR(signedVolume(mesh), 2.0 / 6.0, 1e-12);
}

TEST(MeshTopologyTest, CorrectMeshIsLeftAlone) {
  TriangleMesh mesh = loadMesh(dataPath("torus.stl")).mesh;
  const Triangles before = mesh.triangles;
  const OrientationRepair repair = repairOrientation(mesh);
  EXPECT_TRUE(repair.consistent);
  EXPECT_FALSE(repair.outward_flipped);
  EXPECT_EQ(repair.faces_flipped, 0);
  EXPECT_EQ(mesh.triangles, before);
}

TEST(MeshTopologyTest, MoebiusStripCannotBeOriented) {
  // A strip of 6 quads whose ends are joined with a half twist.
  const int n = 6;
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < n; ++i) {
    const double angle = 2.0 * kPi * i / n;
    const double twist = angle / 2.0;
    const Eigen::Vector3d centre(std::cos(angle), std::sin(angle), 0.0);
    const Eigen::Vector3d across(std::cos(twist) * std::cos(angle),
                                 std::cos(twist) * std::sin(angle), std::sin(twist));
    points.push_back(centre - 0.3 * across);
    points.push_back(centre + 0.3 * across);
  }
  std::vector<Eigen::Vector3i> faces;
  for (int i = 0; i < n; ++i) {
    int a = 2 * i, b = 2 * i + 1;
    int c = 2 * ((i + 1) % n), d = 2 * ((i + 1) % n) + 1;
    if (i == n - 1) std::swap(c, d);  // the half twist
    faces.push_back({a, c, b});
    faces.push_back({b, c, d});
  }
  TriangleMesh strip = makeMesh(points, faces);
  const MeshTopology topology = analyzeTopology(strip);
  EXPECT_EQ(topology.boundary_loops, 1);  // a Moebius strip has a single boundary
  const OrientationRepair repair = repairOrientation(strip);
  EXPECT_FALSE(repair.consistent);
  EXPECT_GT(analyzeTopology(strip).inconsistent_edges, 0);
}

TEST(MeshTopologyTest, WedgeFinIsDroppedOnLoadLeavingAClosedGenusZeroSolid) {
  const LoadedMesh loaded = loadMesh(dataPath("toy_wedge_block_dupface.obj"));
  EXPECT_EQ(loaded.report.fin_faces_dropped, 2);
  EXPECT_EQ(loaded.mesh.triangleCount(), 48);

  const TriangleMesh raw = readRawObj(dataPath("toy_wedge_block_dupface.obj"));
  ASSERT_EQ(raw.triangleCount(), 50);
  const MeshTopology before = analyzeTopology(raw);
  EXPECT_EQ(before.non_manifold_edges, 2);
  EXPECT_FALSE(before.watertight);
  // The doubled triangle is a coplanar fin across a quad diagonal, wound both ways: without
  // either copy the wedge is closed.
  TriangleMesh mesh = loaded.mesh;
  const OrientationRepair repair = repairOrientation(mesh);
  EXPECT_TRUE(repair.consistent);
  EXPECT_EQ(repair.faces_flipped, 0);
  const MeshTopology after = analyzeTopology(mesh);
  EXPECT_EQ(after.boundary_edges, 0);
  EXPECT_EQ(after.non_manifold_edges, 0);
  EXPECT_EQ(after.non_manifold_vertices, 0);
  EXPECT_EQ(after.components, 1);
  EXPECT_TRUE(after.watertight);
  ASSERT_TRUE(after.genus.has_value());
  EXPECT_EQ(*after.genus, 0);
  EXPECT_TRUE(topologyWarnings(after).empty());
  EXPECT_GT(signedVolume(mesh), 0.0);
}

TEST(MeshTopologyTest, EdgeTableOrderDoesNotDependOnAHubVertex) {
  // A fan of 2000 triangles around one hub vertex (a cone, closed by a base fan): the bucket
  // of the hub is large, the result is the same closed genus-0 surface.
  const int n = 1000;
  std::vector<Eigen::Vector3d> points{{0, 0, 1}, {0, 0, 0}};
  std::vector<Eigen::Vector3i> faces;
  for (int i = 0; i < n; ++i) {
    const double angle = 2.0 * kPi * i / n;
    points.emplace_back(std::cos(angle), std::sin(angle), 0.0);
  }
  for (int i = 0; i < n; ++i) {
    const int a = 2 + i;
    const int b = 2 + (i + 1) % n;
    faces.push_back({0, a, b});
    faces.push_back({1, b, a});
  }
  const MeshTopology topology = analyzeTopology(makeMesh(points, faces));
  EXPECT_TRUE(topology.watertight);
  ASSERT_TRUE(topology.genus.has_value());
  EXPECT_EQ(*topology.genus, 0);
}

}  // namespace
}  // namespace dk
