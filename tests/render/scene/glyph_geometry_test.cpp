#include "render/scene/glyph_geometry.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <map>
#include <stdexcept>
#include <utility>

namespace dk::render {
namespace {

// Signed volume by the divergence theorem: positive for a closed mesh wound outwards.
double signedVolume(const Mesh& mesh) {
  double volume = 0.0;
  for (Eigen::Index f = 0; f < mesh.triangles.rows(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(f, 0));
    const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(f, 1));
    const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(f, 2));
    volume += a.dot(b.cross(c)) / 6.0;
  }
  return volume;
}

TEST(GlyphGeometry, IcosphereIsClosedUnitAndOutward) {
  for (int level = 0; level <= 3; ++level) {
    const Mesh sphere = unitSphereMesh(level);
    EXPECT_EQ(sphere.triangles.rows(), 20 * (1 << (2 * level)));
    // Euler: V - E + F = 2 with E = 3F / 2.
    EXPECT_EQ(sphere.vertices.rows() - sphere.triangles.rows() * 3 / 2 + sphere.triangles.rows(),
              2);
    std::map<std::pair<int, int>, int> edges;
    for (Eigen::Index f = 0; f < sphere.triangles.rows(); ++f) {
      for (int k = 0; k < 3; ++k) {
        ++edges[{sphere.triangles(f, k), sphere.triangles(f, (k + 1) % 3)}];
      }
    }
    for (const auto& [edge, count] : edges) {
      EXPECT_EQ(count, 1);
      EXPECT_EQ(edges.count({edge.second, edge.first}), 1u) << "edge without its twin";
    }
    EXPECT_LT((sphere.vertices.rowwise().norm().array() - 1.0).abs().maxCoeff(), 1e-12);
    EXPECT_GT(signedVolume(sphere), 0.0);
  }
  // The volume converges to 4/3 pi from below as the sphere is refined.
  const double exact = 4.0 / 3.0 * 3.14159265358979323846;
  EXPECT_LT(exact - signedVolume(unitSphereMesh(4)), exact - signedVolume(unitSphereMesh(2)));
  EXPECT_LT(exact - signedVolume(unitSphereMesh(4)), 0.01 * exact);
  EXPECT_THROW(unitSphereMesh(8), std::invalid_argument);
}

TEST(GlyphGeometry, CylinderConeAndCubeAreOutwardWithUnitNormals) {
  for (const Mesh& mesh : {unitCylinderMesh(24), unitConeMesh(24), unitCubeMesh()}) {
    EXPECT_GT(signedVolume(mesh), 0.0);
    EXPECT_LT((mesh.vertex_normals.rowwise().norm().array() - 1.0).abs().maxCoeff(), 1e-12);
    // Every face's winding agrees with its vertices' normals.
    for (Eigen::Index f = 0; f < mesh.triangles.rows(); ++f) {
      const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(f, 0));
      const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(f, 1));
      const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(f, 2));
      const Eigen::Vector3d n = mesh.vertex_normals.row(mesh.triangles(f, 0));
      EXPECT_GT((b - a).cross(c - a).dot(n), 0.0);
    }
  }
  EXPECT_NEAR(signedVolume(unitCubeMesh()), 1.0, 1e-12);
  EXPECT_NEAR(signedVolume(unitCylinderMesh(64)), 3.14159265358979323846, 0.01);
  EXPECT_THROW(unitConeMesh(2), std::invalid_argument);
}

TEST(GlyphGeometry, GripperFingersSitOutsideTheContactsAndThePalmBehind) {
  ParallelGripper gripper;
  gripper.p = Eigen::Vector3d(0.0, 0.0, 0.0);
  gripper.q = Eigen::Vector3d(0.1, 0.0, 0.0);
  gripper.approach = Eigen::Vector3d(0.3, 0.0, -1.0);  // tilted: only its part orthogonal to q-p
  gripper.finger_width = 0.02;
  gripper.finger_depth = 0.05;
  const auto boxes = gripperBoxes(gripper);
  const Eigen::Vector3d closing = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d approach = -Eigen::Vector3d::UnitZ();
  auto extentAlong = [](const OrientedBox& box, const Eigen::Vector3d& axis) {
    const double c = box.center.dot(axis);
    const double h = (box.axes.transpose() * axis).cwiseAbs().dot(box.half_extents);
    return std::pair{c - h, c + h};
  };
  // Finger 0 lies entirely on the far side of p from q, touching p; finger 1 likewise for q.
  EXPECT_NEAR(extentAlong(boxes[0], closing).second, 0.0, 1e-12);
  EXPECT_LT(extentAlong(boxes[0], closing).first, 0.0);
  EXPECT_NEAR(extentAlong(boxes[1], closing).first, 0.1, 1e-12);
  // Both fingers straddle the contacts along the approach, reaching past them by the overshoot.
  for (int i : {0, 1}) {
    const auto [back, tip] = extentAlong(boxes[static_cast<size_t>(i)], approach);
    EXPECT_NEAR(tip, gripper.tip_overshoot * gripper.finger_depth, 1e-12);
    EXPECT_NEAR(tip - back, gripper.finger_depth, 1e-12);
  }
  // The palm spans both fingers and lies behind them (against the approach).
  const auto palm_closing = extentAlong(boxes[2], closing);
  EXPECT_LE(palm_closing.first, extentAlong(boxes[0], closing).first + 1e-12);
  EXPECT_GE(palm_closing.second, extentAlong(boxes[1], closing).second - 1e-12);
  EXPECT_NEAR(extentAlong(boxes[2], approach).second, extentAlong(boxes[0], approach).first, 1e-12);

  gripper.approach = closing;
  EXPECT_THROW(gripperBoxes(gripper), std::invalid_argument);
  gripper.approach = approach;
  gripper.q = gripper.p;
  EXPECT_THROW(gripperBoxes(gripper), std::invalid_argument);
}

}  // namespace
}  // namespace dk::render
