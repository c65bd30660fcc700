#include "tests/core/support/gripper_shapes.h"

#include <cmath>
#include <numbers>

#include "tests/core/support/test_shapes.h"

namespace dk::test {

TriangleMesh merged(const std::vector<TriangleMesh>& parts) {
  TriangleMesh m;
  int v = 0, t = 0;
  for (const TriangleMesh& p : parts) {
    v += p.vertexCount();
    t += p.triangleCount();
  }
  m.vertices.resize(v, 3);
  m.triangles.resize(t, 3);
  v = t = 0;
  for (const TriangleMesh& p : parts) {
    m.vertices.middleRows(v, p.vertexCount()) = p.vertices;
    m.triangles.middleRows(t, p.triangleCount()) = p.triangles.array() + v;
    v += p.vertexCount();
    t += p.triangleCount();
  }
  return m;
}

TriangleMesh makeBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  TriangleMesh m = makeCube(1.0);
  for (int i = 0; i < m.vertexCount(); ++i)
    for (int k = 0; k < 3; ++k) m.vertices(i, k) = m.vertices(i, k) < 0 ? lo[k] : hi[k];
  return m;
}

namespace {

// The surface swept by a closed profile (r, z) about the z axis; points with r = 0 become one
// pole each. Faces are flipped at the end if the volume came out negative.
TriangleMesh revolved(const std::vector<Eigen::Vector2d>& profile, int segments) {
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3i> faces;
  std::vector<std::vector<int>> ring(profile.size());
  for (size_t i = 0; i < profile.size(); ++i) {
    const auto [r, z] = std::pair{profile[i].x(), profile[i].y()};
    if (r == 0.0) {
      ring[i].assign(segments, static_cast<int>(points.size()));
      points.emplace_back(0, 0, z);
      continue;
    }
    for (int j = 0; j < segments; ++j) {
      const double phi = 2 * std::numbers::pi * j / segments;
      ring[i].push_back(static_cast<int>(points.size()));
      points.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
    }
  }
  for (size_t i = 0; i < profile.size(); ++i) {
    const size_t k = (i + 1) % profile.size();
    for (int j = 0; j < segments; ++j) {
      const int jn = (j + 1) % segments;
      const int a = ring[i][j], b = ring[i][jn], c = ring[k][jn], d = ring[k][j];
      if (a != b) faces.emplace_back(a, b, c);
      if (c != d) faces.emplace_back(a, c, d);
    }
  }
  TriangleMesh m = makeMesh(points, faces);
  double volume = 0;
  for (int t = 0; t < m.triangleCount(); ++t)
    volume += Eigen::Vector3d(m.vertices.row(m.triangles(t, 0)))
                  .dot(Eigen::Vector3d(m.vertices.row(m.triangles(t, 1)))
                           .cross(Eigen::Vector3d(m.vertices.row(m.triangles(t, 2)))));
  if (volume < 0) m.triangles.col(1).swap(m.triangles.col(2));
  return m;
}

}  // namespace

TriangleMesh makeCupWithHandle(int segments) {
  TriangleMesh cup = revolved(
      {{0, 0}, {0.04, 0}, {0.04, 0.1}, {0.035, 0.1}, {0.035, 0.006}, {0, 0.006}}, segments);
  // The handle: a circle of radius 0.005 about the ring's centre line, revolved about the y
  // axis through (0.071, 0, 0.05): the tube's inner side is 1 mm from the wall at x = 0.04.
  const double major = 0.025, tube = 0.005;
  const Eigen::Vector3d centre(0.04 + major + tube + 0.001, 0, 0.05);
  std::vector<Eigen::Vector2d> circle;
  for (int k = 0; k < 16; ++k) {
    const double a = 2 * std::numbers::pi * k / 16;
    circle.emplace_back(major + tube * std::cos(a), tube * std::sin(a));
  }
  TriangleMesh ring = revolved(circle, segments / 2);
  // revolved() turns about z: map its (x, y, z) to (x, z, y) (the ring in the xz plane), which
  // mirrors, so flip the faces back, and move it into place.
  for (int i = 0; i < ring.vertexCount(); ++i) {
    const Eigen::Vector3d v = ring.vertices.row(i);
    ring.vertices.row(i) = Eigen::Vector3d(v.x(), v.z(), v.y()) + centre;
  }
  ring.triangles.col(1).swap(ring.triangles.col(2));
  return merged({cup, ring});
}

bool insideByWinding(const TriangleMesh& mesh, const Eigen::Vector3d& p) {
  // Van Oosterom and Strackee's solid angle of each triangle seen from p.
  double total = 0;
  for (int t = 0; t < mesh.triangleCount(); ++t) {
    const Eigen::Vector3d a = Eigen::Vector3d(mesh.vertices.row(mesh.triangles(t, 0))) - p;
    const Eigen::Vector3d b = Eigen::Vector3d(mesh.vertices.row(mesh.triangles(t, 1))) - p;
    const Eigen::Vector3d c = Eigen::Vector3d(mesh.vertices.row(mesh.triangles(t, 2))) - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    total += 2 * std::atan2(a.dot(b.cross(c)),
                            la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb);
  }
  return total > 2 * std::numbers::pi;  // winding number > 1/2
}

std::vector<Eigen::Vector3d> boxSamples(const AxisBox& box, const Eigen::Matrix4d& pose,
                                        double spacing) {
  std::vector<Eigen::Vector3d> out;
  Eigen::Vector3i n;
  for (int k = 0; k < 3; ++k)
    n[k] = std::max(1, static_cast<int>(std::ceil((box.hi[k] - box.lo[k]) / spacing)));
  for (int i = 0; i <= n.x(); ++i)
    for (int j = 0; j <= n.y(); ++j)
      for (int k = 0; k <= n.z(); ++k) {
        const Eigen::Vector3d f(double(i) / n.x(), double(j) / n.y(), double(k) / n.z());
        const Eigen::Vector3d p_G = box.lo + (box.hi - box.lo).cwiseProduct(f);
        out.push_back(pose.block<3, 3>(0, 0) * p_G + pose.block<3, 1>(0, 3));
      }
  return out;
}

bool boxTouchesMesh(const TriangleMesh& mesh, const AxisBox& box, const Eigen::Matrix4d& pose) {
  const Eigen::Matrix3d R = pose.block<3, 3>(0, 0);
  const Eigen::Vector3d t = pose.block<3, 1>(0, 3);
  for (int f = 0; f < mesh.triangleCount(); ++f) {
    Eigen::Vector3d v[3];
    for (int k = 0; k < 3; ++k)
      v[k] = R.transpose() * (Eigen::Vector3d(mesh.vertices.row(mesh.triangles(f, k))) - t);
    if (boxOverlapsTriangle(box, v[0], v[1], v[2])) return true;
  }
  return false;
}

}  // namespace dk::test
