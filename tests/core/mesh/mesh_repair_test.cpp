#include "core/mesh/mesh_repair.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "tests/core/support/test_pipeline.h"
#include "tests/core/support/test_shapes.h"

namespace dk {
namespace {

using test::makeMesh;

// Two triangles of a unit square as a soup: vertices 3 and 4 repeat vertices 2 and 1, moved by
// `offset` (the diagonal of the square's box is sqrt(2)).
TriangleMesh squareSoup(double offset) {
  const Eigen::Vector3d d(offset, 0.0, 0.0);
  return makeMesh({{0, 0, 0},
                   {1, 0, 0},
                   {1, 1, 0},
                   Eigen::Vector3d(1, 1, 0) + d,
                   Eigen::Vector3d(1, 0, 0) - d,
                   {0, 1, 0}},
                  {{0, 1, 2}, {3, 4, 5}});
}

TEST(MeshRepairTest, WeldsVerticesCloserThanTolerance) {
  TriangleMesh mesh = squareSoup(1e-9);
  const CleanReport report = cleanMesh(mesh, 1e-7);
  EXPECT_EQ(report.vertices_welded, 2);
  EXPECT_EQ(mesh.vertexCount(), 4);
  EXPECT_EQ(mesh.triangleCount(), 2);
  EXPECT_EQ(mesh.triangles(1, 0), mesh.triangles(0, 2));
  EXPECT_EQ(mesh.triangles(1, 1), mesh.triangles(0, 1));
}

TEST(MeshRepairTest, CountsExactCopiesApartFromNearVertices) {
  TriangleMesh mesh = squareSoup(1e-9);
  mesh.vertices.row(4) = mesh.vertices.row(1);  // an exact copy; vertex 3 stays 1e-9 away
  const CleanReport report = cleanMesh(mesh, 1e-7);
  EXPECT_EQ(report.vertices_welded, 2);
  EXPECT_EQ(report.near_vertices_welded, 1);
  EXPECT_NEAR(report.weld_distance, 1e-7 * std::sqrt(2.0), 1e-15);  // the box grows by 1e-9
}

TEST(MeshRepairTest, KeepsVerticesFartherThanTolerance) {
  TriangleMesh mesh = squareSoup(1e-5);
  const CleanReport report = cleanMesh(mesh, 1e-7);
  EXPECT_EQ(report.vertices_welded, 0);
  EXPECT_EQ(mesh.vertexCount(), 6);
}

TEST(MeshRepairTest, ToleranceIsRelativeToTheDiagonal) {
  TriangleMesh small = squareSoup(1e-9);
  TriangleMesh large = squareSoup(1e-9);
  large.vertices *= 1e6;  // the offset becomes 1e-3, still 1e-9 of the diagonal
  EXPECT_EQ(cleanMesh(small, 1e-7).vertices_welded, 2);
  EXPECT_EQ(cleanMesh(large, 1e-7).vertices_welded, 2);
}

TEST(MeshRepairTest, RepresentativeIsLowestIndexAtItsOwnPosition) {
  // Vertices 1, 2 and 4 form one cluster; 1 is the lowest index, so it survives unmoved.
  const Eigen::Vector3d p(0.5, 0.5, 0.0);
  const Eigen::Vector3d e(1e-9, 0.0, 0.0);
  TriangleMesh mesh = makeMesh({{0, 0, 0}, p + e, p, {1, 0, 0}, p - e, {0, 1, 1}},
                               {{0, 3, 4}, {2, 3, 5}, {0, 1, 5}});
  const CleanReport report = cleanMesh(mesh, 1e-7);
  EXPECT_EQ(report.vertices_welded, 2);
  ASSERT_EQ(mesh.vertexCount(), 4);
  EXPECT_EQ(mesh.vertices.row(1).transpose(), p + e);
  for (int f = 0; f < 3; ++f) {
    EXPECT_TRUE((mesh.triangles.row(f).array() == 1).any()) << "face " << f;
  }
}

TEST(MeshRepairTest, OfTwoRepresentativesInReachTheLowerIndexWins) {
  // B and A are 1.2 tolerances apart, so both survive; C lies 0.6 tolerances from each and
  // joins B, the lower index, although A comes first along x.
  const double tolerance = 1e-7 * std::sqrt(2.0);
  const Eigen::Vector3d p(0.5, 0.5, 0.0);
  const Eigen::Vector3d d(0.6 * tolerance, 0.0, 0.0);
  TriangleMesh mesh = makeMesh({{0, 0, 0}, p + d, p - d, p, {1, 0, 0}, {0, 1, 0}},
                               {{0, 4, 1}, {0, 2, 5}, {3, 4, 5}});
  const CleanReport report = cleanMesh(mesh, 1e-7);
  EXPECT_EQ(report.vertices_welded, 1);
  ASSERT_EQ(mesh.vertexCount(), 5);
  EXPECT_EQ(mesh.triangles.row(2), Eigen::RowVector3i(1, 3, 4));
}

TEST(MeshRepairTest, IsDeterministic) {
  TriangleMesh a = squareSoup(1e-9);
  TriangleMesh b = squareSoup(1e-9);
  cleanMesh(a, 1e-7);
  cleanMesh(b, 1e-7);
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(a.triangles, b.triangles);
}

TEST(MeshRepairTest, ZeroToleranceWeldsOnlyIdenticalPositions) {
  TriangleMesh mesh = squareSoup(1e-12);
  mesh.vertices.row(3) = mesh.vertices.row(2);  // exact copy; vertex 4 stays 1e-12 away
  const CleanReport report = cleanMesh(mesh, 0.0);
  EXPECT_EQ(report.vertices_welded, 1);
  EXPECT_EQ(mesh.vertexCount(), 5);
}

TEST(MeshRepairTest, DropsFacesWithRepeatedIndices) {
  TriangleMesh mesh = makeMesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 1, 1}});
  const CleanReport report = cleanMesh(mesh, 1e-7);
  EXPECT_EQ(report.degenerate_faces_dropped, 1);
  EXPECT_EQ(mesh.triangleCount(), 1);
}

TEST(MeshRepairTest, DropsFacesThatCollapseWhenWelded) {
  TriangleMesh mesh =
      makeMesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1e-9, 0, 0}}, {{0, 1, 2}, {0, 3, 2}});
  const CleanReport report = cleanMesh(mesh, 1e-7);
  EXPECT_EQ(report.vertices_welded, 1);
  EXPECT_EQ(report.degenerate_faces_dropped, 1);
  EXPECT_EQ(mesh.triangleCount(), 1);
}

TEST(MeshRepairTest, DropsCollinearFaces) {
  TriangleMesh mesh =
      makeMesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}}, {{0, 1, 2}, {0, 1, 3}});
  const CleanReport report = cleanMesh(mesh, 1e-7);
  EXPECT_EQ(report.degenerate_faces_dropped, 1);
  ASSERT_EQ(mesh.triangleCount(), 1);
  EXPECT_EQ(mesh.vertexCount(), 3);
}

TEST(MeshRepairTest, KeepsThinButNonDegenerateFaces) {
  // Area 5e-11 of diagonal^2: a sliver, not a zero-area face.
  TriangleMesh mesh =
      makeMesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.5, 1e-10, 0}}, {{0, 1, 2}, {0, 1, 3}});
  const CleanReport report = cleanMesh(mesh, 1e-7);
  EXPECT_EQ(report.degenerate_faces_dropped, 0);
  EXPECT_EQ(mesh.triangleCount(), 2);
}

TEST(MeshRepairTest, SameWindingDuplicatesKeepTheFirstCopy) {
  // (0 2 1), (1 0 2) and (2 1 0) are one triangle wound one way: rotations of each other.
  TriangleMesh mesh = makeMesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
                               {{0, 2, 1}, {1, 0, 2}, {0, 1, 3}, {2, 1, 0}});
  const CleanReport report = cleanMesh(mesh, 1e-7);
  EXPECT_EQ(report.duplicate_faces_dropped, 2);
  EXPECT_EQ(report.fin_faces_dropped, 0);
  ASSERT_EQ(mesh.triangleCount(), 2);
  EXPECT_EQ(mesh.triangles.row(0), Eigen::RowVector3i(0, 2, 1));
  EXPECT_EQ(mesh.triangles.row(1), Eigen::RowVector3i(0, 1, 3));
}

TEST(MeshRepairTest, OppositeWindingCopiesAreAFinAndAllGo) {
  // (0 1 3) and (3 1 0) are one triangle wound both ways: a sheet of zero thickness.
  TriangleMesh mesh =
      makeMesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 2, 1}, {0, 1, 3}, {3, 1, 0}});
  const CleanReport report = cleanMesh(mesh, 1e-7);
  EXPECT_EQ(report.duplicate_faces_dropped, 2);
  EXPECT_EQ(report.fin_faces_dropped, 2);
  ASSERT_EQ(mesh.triangleCount(), 1);
  EXPECT_EQ(mesh.triangles.row(0), Eigen::RowVector3i(0, 2, 1));
  EXPECT_EQ(report.unused_vertices_removed, 1);  // vertex 3 belonged to the fin only
}

TEST(MeshRepairTest, AFinWithExtraSameWindingCopiesLosesEveryCopy) {
  TriangleMesh mesh = makeMesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
                               {{0, 2, 1}, {0, 1, 3}, {1, 3, 0}, {0, 3, 1}, {3, 0, 1}});
  const CleanReport report = cleanMesh(mesh, 1e-7);
  EXPECT_EQ(report.duplicate_faces_dropped, 4);
  EXPECT_EQ(report.fin_faces_dropped, 4);
  EXPECT_EQ(mesh.triangleCount(), 1);
}

TEST(MeshRepairTest, FinsAppearWhenWeldingMakesWindingsMeet) {
  // The second triangle repeats the first, reversed, on vertices 1e-9 away.
  TriangleMesh mesh = makeMesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1e-9, 0, 0}, {0, 0, 1}},
                               {{0, 1, 2}, {3, 2, 1}, {0, 4, 1}});
  const CleanReport report = cleanMesh(mesh, 1e-7);
  EXPECT_EQ(report.vertices_welded, 1);
  EXPECT_EQ(report.fin_faces_dropped, 2);
  ASSERT_EQ(mesh.triangleCount(), 1);
}

TEST(MeshRepairTest, TwoTetrahedraSharingAFaceBecomeOneClosedSolid) {
  // Each tetrahedron is closed and outward; the face they share appears once per winding and
  // is the inner wall: dropping both copies leaves the closed surface of the union (6 faces).
  TriangleMesh mesh =
      makeMesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, -1}}, {{0, 2, 1},
                                                                          {0, 1, 3},
                                                                          {0, 3, 2},
                                                                          {1, 2, 3},  // above z = 0
                                                                          {0, 1, 2},
                                                                          {0, 4, 1},
                                                                          {0, 2, 4},
                                                                          {1, 4, 2}});  // below
  const CleanReport report = cleanMesh(mesh, 1e-7);
  EXPECT_EQ(report.fin_faces_dropped, 2);
  ASSERT_EQ(mesh.triangleCount(), 6);
  // Every edge of the union is now shared by exactly two faces, traversed once each way.
  std::vector<std::pair<int, int>> directed;
  for (int f = 0; f < 6; ++f) {
    for (int k = 0; k < 3; ++k)
      directed.emplace_back(mesh.triangles(f, k), mesh.triangles(f, (k + 1) % 3));
  }
  for (const auto& [a, b] : directed) {
    EXPECT_EQ(std::count(directed.begin(), directed.end(), std::make_pair(b, a)), 1);
  }
}

TEST(MeshRepairTest, DropsFacesThatBecomeDuplicatesWhenWelded) {
  TriangleMesh mesh =
      makeMesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1e-9, 0}}, {{0, 1, 2}, {0, 3, 2}});
  const CleanReport report = cleanMesh(mesh, 1e-7);
  EXPECT_EQ(report.duplicate_faces_dropped, 1);
  EXPECT_EQ(mesh.triangleCount(), 1);
}

TEST(MeshRepairTest, RemovesUnreferencedVerticesKeepingOrder) {
  TriangleMesh mesh =
      makeMesh({{9, 9, 9}, {0, 0, 0}, {8, 8, 8}, {1, 0, 0}, {7, 7, 7}, {0, 1, 0}}, {{1, 3, 5}});
  const CleanReport report = cleanMesh(mesh, 1e-7);
  EXPECT_EQ(report.unused_vertices_removed, 3);
  ASSERT_EQ(mesh.vertexCount(), 3);
  EXPECT_EQ(mesh.vertices.row(0), Eigen::RowVector3d(0, 0, 0));
  EXPECT_EQ(mesh.vertices.row(1), Eigen::RowVector3d(1, 0, 0));
  EXPECT_EQ(mesh.vertices.row(2), Eigen::RowVector3d(0, 1, 0));
  EXPECT_EQ(mesh.triangles.row(0), Eigen::RowVector3i(0, 1, 2));
}

TEST(MeshRepairTest, UnreferencedGarbageDoesNotAffectTheTolerance) {
  // A NaN or far-away unreferenced vertex must neither poison nor inflate the bounding box.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  TriangleMesh mesh = squareSoup(1e-9);
  mesh.vertices.conservativeResize(8, 3);
  mesh.vertices.row(6) = Eigen::RowVector3d(nan, 0, 0);
  mesh.vertices.row(7) = Eigen::RowVector3d(1e9, 1e9, 1e9);
  mesh.vertices.row(4) += Eigen::RowVector3d(1e-5, 0, 0);  // must stay apart from vertex 1
  const CleanReport report = cleanMesh(mesh, 1e-7);
  EXPECT_EQ(report.vertices_welded, 1);
  EXPECT_EQ(report.unused_vertices_removed, 2);
  EXPECT_TRUE(mesh.vertices.allFinite());
}

TEST(MeshRepairTest, CountsAddUp) {
  TriangleMesh mesh = makeMesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1e-9, 0, 0}, {5, 5, 5}},
                               {{0, 1, 2}, {3, 1, 2}, {0, 0, 1}});
  const int before = mesh.vertexCount();
  const CleanReport report = cleanMesh(mesh, 1e-7);
  EXPECT_EQ(before, mesh.vertexCount() + report.vertices_welded + report.unused_vertices_removed);
  EXPECT_EQ(report.duplicate_faces_dropped, 1);
  EXPECT_EQ(report.fin_faces_dropped, 0);
  EXPECT_EQ(report.degenerate_faces_dropped, 1);
}

TEST(MeshRepairTest, EmptyMeshStaysEmpty) {
  TriangleMesh mesh;
  const CleanReport report = cleanMesh(mesh, 1e-7);
  EXPECT_EQ(mesh.vertexCount(), 0);
  EXPECT_EQ(mesh.triangleCount(), 0);
  EXPECT_EQ(report.vertices_welded, 0);
}

}  // namespace
}  // namespace dk
