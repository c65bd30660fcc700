#include "render/scene/glyph_geometry.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

namespace dk::render {

namespace {

constexpr double kPi = 3.14159265358979323846;

// A glyph mesh under construction: positions and their normals, and triangles.
struct GlyphParts {
  std::vector<Eigen::Vector3d> positions;
  std::vector<Eigen::Vector3d> normals;
  std::vector<Eigen::Vector3i> triangles;
};

Mesh meshFrom(const std::vector<Eigen::Vector3d>& positions,
              const std::vector<Eigen::Vector3d>& normals,
              const std::vector<Eigen::Vector3i>& triangles) {
  Mesh mesh;
  mesh.vertices.resize(static_cast<Eigen::Index>(positions.size()), 3);
  mesh.vertex_normals.resize(static_cast<Eigen::Index>(normals.size()), 3);
  mesh.triangles.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (size_t i = 0; i < positions.size(); ++i) {
    mesh.vertices.row(static_cast<Eigen::Index>(i)) = positions[i].transpose();
    mesh.vertex_normals.row(static_cast<Eigen::Index>(i)) = normals[i].transpose();
  }
  for (size_t i = 0; i < triangles.size(); ++i) {
    mesh.triangles.row(static_cast<Eigen::Index>(i)) = triangles[i].transpose();
  }
  return mesh;
}

Mesh meshFrom(const GlyphParts& parts) {
  return meshFrom(parts.positions, parts.normals, parts.triangles);
}

// Appends a disc of radius 1 about the z axis at height z, facing down (-z) or up (+z): a centre
// and a rim of `segments` vertices of its own, so that its normals are the axis.
void appendCap(int segments, double z, bool up, GlyphParts& parts) {
  const Eigen::Vector3d normal(0, 0, up ? 1.0 : -1.0);
  const int center = static_cast<int>(parts.positions.size());
  parts.positions.emplace_back(0, 0, z);
  parts.normals.push_back(normal);
  for (int i = 0; i < segments; ++i) {
    const double angle = 2.0 * kPi * i / segments;
    parts.positions.emplace_back(std::cos(angle), std::sin(angle), z);
    parts.normals.push_back(normal);
  }
  for (int i = 0; i < segments; ++i) {
    const int a = center + 1 + i;
    const int b = center + 1 + (i + 1) % segments;
    if (up) {
      parts.triangles.emplace_back(center, a, b);
    } else {
      parts.triangles.emplace_back(center, b, a);
    }
  }
}

}  // namespace

Mesh unitSphereMesh(int subdivisions) {
  if (subdivisions < 0 || subdivisions > 7) {
    throw std::invalid_argument("unitSphereMesh: subdivisions must be in [0, 7]");
  }
  // Icosahedron: the vertices are the cyclic permutations of (0, +-1, +-phi).
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> v = {{-1, phi, 0}, {1, phi, 0}, {-1, -phi, 0}, {1, -phi, 0},
                                    {0, -1, phi}, {0, 1, phi}, {0, -1, -phi}, {0, 1, -phi},
                                    {phi, 0, -1}, {phi, 0, 1}, {-phi, 0, -1}, {-phi, 0, 1}};
  for (auto& p : v) p.normalize();
  std::vector<Eigen::Vector3i> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                    {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                    {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                    {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int level = 0; level < subdivisions; ++level) {
    // Each edge is split once; the map keyed by the sorted vertex pair shares the midpoint
    // between the two faces on either side, so the sphere stays watertight.
    std::map<std::pair<int, int>, int> midpoints;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto found = midpoints.find(key);
      if (found != midpoints.end()) return found->second;
      v.push_back((v[static_cast<size_t>(a)] + v[static_cast<size_t>(b)]).normalized());
      const int index = static_cast<int>(v.size()) - 1;
      midpoints.emplace(key, index);
      return index;
    };
    std::vector<Eigen::Vector3i> next;
    next.reserve(f.size() * 4);
    for (const auto& t : f) {
      const int ab = midpoint(t[0], t[1]);
      const int bc = midpoint(t[1], t[2]);
      const int ca = midpoint(t[2], t[0]);
      next.emplace_back(t[0], ab, ca);
      next.emplace_back(t[1], bc, ab);
      next.emplace_back(t[2], ca, bc);
      next.emplace_back(ab, bc, ca);
    }
    f = std::move(next);
  }
  return meshFrom(v, v, f);
}

Mesh unitCylinderMesh(int segments) {
  if (segments < 3) throw std::invalid_argument("unitCylinderMesh: need at least 3 segments");
  GlyphParts parts;
  // Sides: a ring at z = 0 and one at z = 1 with radial normals.
  for (int i = 0; i < segments; ++i) {
    const double angle = 2.0 * kPi * i / segments;
    const Eigen::Vector3d radial(std::cos(angle), std::sin(angle), 0.0);
    parts.positions.push_back(radial);
    parts.normals.push_back(radial);
    parts.positions.push_back(radial + Eigen::Vector3d::UnitZ());
    parts.normals.push_back(radial);
  }
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    parts.triangles.emplace_back(2 * i, 2 * j, 2 * j + 1);
    parts.triangles.emplace_back(2 * i, 2 * j + 1, 2 * i + 1);
  }
  appendCap(segments, 0.0, false, parts);
  appendCap(segments, 1.0, true, parts);
  return meshFrom(parts);
}

Mesh unitConeMesh(int segments) {
  if (segments < 3) throw std::invalid_argument("unitConeMesh: need at least 3 segments");
  GlyphParts parts;
  // The side normal of a cone of radius 1 and height 1 leans 45 degrees up from radial.
  auto sideNormal = [](double angle) {
    return Eigen::Vector3d(std::cos(angle), std::sin(angle), 1.0).normalized();
  };
  for (int i = 0; i < segments; ++i) {
    const double angle = 2.0 * kPi * i / segments;
    const double next = 2.0 * kPi * (i + 1) / segments;
    const int base = static_cast<int>(parts.positions.size());
    parts.positions.emplace_back(std::cos(angle), std::sin(angle), 0.0);
    parts.normals.push_back(sideNormal(angle));
    parts.positions.emplace_back(std::cos(next), std::sin(next), 0.0);
    parts.normals.push_back(sideNormal(next));
    // One apex vertex per face, with the normal of the face's middle: a shared apex normal
    // (straight up) would shade the tip wrongly.
    parts.positions.emplace_back(0.0, 0.0, 1.0);
    parts.normals.push_back(sideNormal(0.5 * (angle + next)));
    parts.triangles.emplace_back(base, base + 1, base + 2);
  }
  appendCap(segments, 0.0, false, parts);
  return meshFrom(parts);
}

Mesh unitCubeMesh() {
  GlyphParts parts;
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      const double sign = side == 0 ? -1.0 : 1.0;
      Eigen::Vector3d normal = Eigen::Vector3d::Zero();
      normal[axis] = sign;
      // (u, v, normal) right-handed, so the corners below run counter-clockwise from outside.
      Eigen::Vector3d u = Eigen::Vector3d::Zero();
      u[(axis + 1) % 3] = 1.0;
      const Eigen::Vector3d v = normal.cross(u);
      const int base = static_cast<int>(parts.positions.size());
      for (const auto& [a, b] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
        parts.positions.push_back(0.5 * (normal + a * u + b * v));
        parts.normals.push_back(normal);
      }
      parts.triangles.emplace_back(base, base + 1, base + 2);
      parts.triangles.emplace_back(base, base + 2, base + 3);
    }
  }
  return meshFrom(parts);
}

std::array<OrientedBox, 3> gripperBoxes(const ParallelGripper& gripper) {
  const Eigen::Vector3d span = gripper.q - gripper.p;
  const double opening = span.norm();
  if (!(opening > 0.0)) throw std::invalid_argument("gripper: contacts p and q coincide");
  const Eigen::Vector3d closing = span / opening;
  Eigen::Vector3d approach = gripper.approach - gripper.approach.dot(closing) * closing;
  if (!(approach.norm() > 1e-9 * std::max(1.0, gripper.approach.norm()))) {
    throw std::invalid_argument("gripper: approach direction is parallel to q - p");
  }
  approach.normalize();
  const Eigen::Vector3d lateral = closing.cross(approach);
  if (!(gripper.finger_width > 0.0) || !(gripper.finger_depth > 0.0) ||
      gripper.finger_thickness < 0.0) {
    throw std::invalid_argument("gripper: finger width and depth must be > 0");
  }
  const double thickness =
      gripper.finger_thickness > 0.0 ? gripper.finger_thickness : 0.3 * gripper.finger_width;
  const double depth = gripper.finger_depth;
  // The hand moves along +approach, so fingertips lie ahead of the contacts and the palm
  // behind them.
  const double tip_ahead = gripper.tip_overshoot * depth;

  Eigen::Matrix3d axes;
  axes.col(0) = closing;
  axes.col(1) = approach;
  axes.col(2) = lateral;
  std::array<OrientedBox, 3> boxes;
  const Eigen::Vector3d fingerHalf(0.5 * thickness, 0.5 * depth, 0.5 * gripper.finger_width);
  const Eigen::Vector3d along_approach = (tip_ahead - 0.5 * depth) * approach;
  boxes[0] = {gripper.p - 0.5 * thickness * closing + along_approach, axes, fingerHalf};
  boxes[1] = {gripper.q + 0.5 * thickness * closing + along_approach, axes, fingerHalf};
  boxes[2] = {
      0.5 * (gripper.p + gripper.q) + (tip_ahead - depth - 0.5 * thickness) * approach, axes,
      Eigen::Vector3d(0.5 * opening + thickness, 0.5 * thickness, 0.5 * gripper.finger_width)};
  return boxes;
}

}  // namespace dk::render
