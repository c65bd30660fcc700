#include "core/mesh/surface_patches.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <tuple>
#include <utility>
#include <vector>

#include "core/mesh/surface_query.h"
#include "core/mesh/vertex_triangles.h"

namespace dk {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

double segmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

// The distance from `p` to the part of triangle (a, b, c) where the linear function with the
// values fa, fb, fc at the corners is positive (a convex polygon of up to four corners); infinity
// where there is none. `p` lies outside the triangle or on its positive side's complement, so
// the distance is to the polygon's edges.
double distanceToPositivePart(const Eigen::Vector2d& p, const Eigen::Vector2d (&corner)[3],
                              const double (&f)[3]) {
  Eigen::Vector2d polygon[4];
  int count = 0;
  for (int k = 0; k < 3; ++k) {  // Sutherland-Hodgman against f > 0
    const int next = (k + 1) % 3;
    if (f[k] > 0.0) polygon[count++] = corner[k];
    if ((f[k] > 0.0) != (f[next] > 0.0)) {
      const double t = f[k] / (f[k] - f[next]);
      polygon[count++] = corner[k] + t * (corner[next] - corner[k]);
    }
  }
  if (count == 0) return kInfinity;
  double best = kInfinity;
  bool inside = count >= 3;
  for (int k = 0; k < count; ++k) {
    const Eigen::Vector2d& a = polygon[k];
    const Eigen::Vector2d& b = polygon[(k + 1) % count];
    best = std::min(best, segmentDistance(p, a, b));
    if (cross2(b - a, p - a) < 0.0) inside = false;  // the polygon is counter-clockwise
  }
  return inside ? 0.0 : best;
}

// The angle at corner `at` of the triangle (a, b, c) = positions of `tri`.
double cornerAngle(const TriangleMesh& mesh, int t, int at) {
  const Eigen::Vector3d x = mesh.vertices.row(mesh.triangles(t, at)).transpose();
  const Eigen::Vector3d u = mesh.vertices.row(mesh.triangles(t, (at + 1) % 3)).transpose() - x;
  const Eigen::Vector3d v = mesh.vertices.row(mesh.triangles(t, (at + 2) % 3)).transpose() - x;
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

// A min-heap on (bound, triangle): the same order however the queue was filled.
struct LaterFront {
  template <typename Front>
  bool operator()(const Front& a, const Front& b) const {
    return a.bound != b.bound ? a.bound > b.bound : a.triangle > b.triangle;
  }
};

}  // namespace

SurfacePatches::SurfacePatches(const TriangleMesh& mesh, double crease_degrees) : mesh_(mesh) {
  const int f_count = mesh.triangleCount();
  normals_.setZero(f_count, 3);
  areas_.assign(f_count, 0.0);
  frames_.resize(f_count);
  corners_.resize(f_count);
  for (int t = 0; t < f_count; ++t) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(t, 0)).transpose();
    const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(t, 1)).transpose();
    const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(t, 2)).transpose();
    const Eigen::Vector3d n = (b - a).cross(c - a);
    areas_[t] = 0.5 * n.norm();
    if (n.norm() > 0.0) normals_.row(t) = n.normalized().transpose();
    // Plane axes: along the first edge, then the normal's turn of it (any pair of axes for a
    // triangle without area, which no path crosses anyway).
    Eigen::Vector3d e1 = b - a;
    if (!(e1.norm() > 0.0)) e1 = c - a;
    e1 = e1.norm() > 0.0 ? Eigen::Vector3d(e1.normalized()) : Eigen::Vector3d::UnitX();
    Eigen::Vector3d e2 = normals_.row(t).transpose().cross(e1);
    if (!(e2.norm() > 0.5)) e2 = e1.unitOrthogonal();
    frames_[t].col(0) = e1;
    frames_[t].col(1) = e2;
    for (int k = 0; k < 3; ++k)
      corners_[t].p[k] = toPlane(t, mesh.vertices.row(mesh.triangles(t, k)).transpose());
  }

  // Neighbours across manifold, consistently oriented edges; anything else is a rim. The
  // triangle sides sorted by their edge's vertices: an edge's sides are then adjacent.
  struct Side {
    int lo, hi, t, k;
  };
  std::vector<Side> sides;
  sides.reserve(3 * static_cast<size_t>(f_count));
  for (int t = 0; t < f_count; ++t)
    for (int k = 0; k < 3; ++k) {
      const int u = mesh.triangles(t, k), v = mesh.triangles(t, (k + 1) % 3);
      sides.push_back({std::min(u, v), std::max(u, v), t, k});
    }
  std::sort(sides.begin(), sides.end(), [](const Side& a, const Side& b) {
    return std::tie(a.lo, a.hi, a.t, a.k) < std::tie(b.lo, b.hi, b.t, b.k);
  });
  unfold_.assign(f_count, {});
  for (size_t i = 0; i < sides.size();) {
    size_t end = i + 1;
    while (end < sides.size() && sides[end].lo == sides[i].lo && sides[end].hi == sides[i].hi)
      ++end;
    const size_t first = i;
    i = end;
    if (end - first != 2) continue;
    const int t = sides[first].t, k = sides[first].k;
    const int g = sides[first + 1].t, kg = sides[first + 1].k;
    if (mesh.triangles(t, k) != mesh.triangles(g, (kg + 1) % 3)) continue;  // same direction
    auto link = [&](int from, int from_edge, int to, int to_edge) {
      // The shared edge runs U -> V in `from` and V -> U in `to`.
      const Eigen::Vector2d u_from = corners_[from].p[from_edge];
      const Eigen::Vector2d v_from = corners_[from].p[(from_edge + 1) % 3];
      const Eigen::Vector2d u_to = corners_[to].p[(to_edge + 1) % 3];
      const Eigen::Vector2d v_to = corners_[to].p[to_edge];
      const Eigen::Vector2d d_from = v_from - u_from, d_to = v_to - u_to;
      const double turn = std::atan2(cross2(d_from, d_to), d_from.dot(d_to));
      Unfold& m = unfold_[from][from_edge];
      m.neighbour = to;
      m.rotation = Eigen::Rotation2Dd(turn).toRotationMatrix();
      m.shift = u_to - m.rotation * u_from;
    };
    link(t, k, g, kg);
    link(g, kg, t, k);
  }

  // Corner normals: the angle-weighted normals of the triangles around the corner's vertex
  // that turn less than the crease angle from the corner's own triangle.
  const double cos_crease = std::cos(crease_degrees * std::numbers::pi / 180.0);
  const VertexTriangles around = vertexTriangles(mesh.triangles, mesh.vertexCount());
  corner_normals_.setZero(3 * f_count, 3);
  for (int t = 0; t < f_count; ++t)
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.triangles(t, k);
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (int i = around.begin[v]; i < around.begin[v + 1]; ++i) {
        const int g = around.triangles[i];
        if (normals_.row(g).dot(normals_.row(t)) < cos_crease) continue;
        int at = 0;
        while (mesh.triangles(g, at) != v) ++at;
        sum += cornerAngle(mesh, g, at) * normals_.row(g).transpose();
      }
      if (sum.norm() > 0.0)
        corner_normals_.row(3 * t + k) = sum.normalized().transpose();
      else
        corner_normals_.row(3 * t + k) = normals_.row(t);
    }
}

Eigen::Vector2d SurfacePatches::toPlane(int t, const Eigen::Vector3d& x) const {
  const Eigen::Vector3d d = x - mesh_.vertices.row(mesh_.triangles(t, 0)).transpose();
  return frames_[t].transpose() * d;
}

void SurfacePatches::beginQuery(PatchWorkspace& w) const {
  const size_t f_count = static_cast<size_t>(triangleCount());
  if (w.stamp_.size() != f_count || w.query_ == std::numeric_limits<unsigned>::max()) {
    w.stamp_.assign(f_count, 0);
    w.reached_.assign(f_count, kInfinity);
    w.done_.assign(f_count, 0);
    w.query_ = 0;
  }
  ++w.query_;
  w.heap_.clear();
}

double SurfacePatches::normalConeRadius(const SurfacePoint& p, const Eigen::Vector3d& reference,
                                        double cos_angle, double max_radius,
                                        PatchWorkspace& w) const {
  const int t0 = p.triangle;
  auto cosines = [&](int t, double(&c)[3]) {
    for (int k = 0; k < 3; ++k) c[k] = corner_normals_.row(3 * t + k).dot(reference);
  };
  // The cosine at p, interpolated in its triangle's plane.
  const Eigen::Vector2d x = toPlane(t0, p.point);
  const Corner2& c0 = corners_[t0];
  const double area2 = cross2(c0.p[1] - c0.p[0], c0.p[2] - c0.p[0]);
  double c[3];
  cosines(t0, c);
  if (area2 > 0.0) {
    const double l1 = cross2(x - c0.p[0], c0.p[2] - c0.p[0]) / area2;
    const double l2 = cross2(c0.p[1] - c0.p[0], x - c0.p[0]) / area2;
    if ((1.0 - l1 - l2) * c[0] + l1 * c[1] + l2 * c[2] < cos_angle) return 0.0;
  } else if (std::min({c[0], c[1], c[2]}) < cos_angle) {
    return 0.0;
  }

  beginQuery(w);
  const unsigned q = w.query_;
  auto touch = [&](int t) {
    if (w.stamp_[t] != q) {
      w.stamp_[t] = q;
      w.reached_[t] = kInfinity;
      w.done_[t] = 0;
    }
  };
  // Each triangle is swept once, from the source that reached it with the least bound. That
  // choice is what rounding can flip (docs/safety-distance.md); keeping every source within a
  // tie band of the least, up to 30 per triangle, was tried and measured no better.
  double best = max_radius;
  touch(t0);
  w.reached_[t0] = 0.0;
  w.heap_.push_back({0.0, t0, x});
  while (!w.heap_.empty()) {
    std::pop_heap(w.heap_.begin(), w.heap_.end(), LaterFront{});
    const PatchWorkspace::Front front = w.heap_.back();
    w.heap_.pop_back();
    if (front.bound >= best) break;  // every triangle left is at least this far
    const int t = front.triangle;
    if (w.done_[t]) continue;
    w.done_[t] = 1;
    const Corner2& corner = corners_[t];
    cosines(t, c);
    const double outside[3] = {cos_angle - c[0], cos_angle - c[1], cos_angle - c[2]};
    best = std::min(best, distanceToPositivePart(front.source, corner.p, outside));
    for (int k = 0; k < 3; ++k) {
      const double e = segmentDistance(front.source, corner.p[k], corner.p[(k + 1) % 3]);
      if (e >= best) continue;
      const Unfold& m = unfold_[t][k];
      if (m.neighbour < 0) {  // S ends here: the contact can slide no further
        best = e;
        continue;
      }
      const int g = m.neighbour;
      touch(g);
      if (w.done_[g] || e >= w.reached_[g]) continue;
      w.reached_[g] = e;
      w.heap_.push_back({e, g, m.rotation * front.source + m.shift});
      std::push_heap(w.heap_.begin(), w.heap_.end(), LaterFront{});
    }
  }
  return best;
}

Eigen::Vector3d SurfacePatches::smoothedNormal(const SurfacePoint& p, double radius,
                                               PatchWorkspace& w) const {
  const int t0 = p.triangle;
  if (!(radius > 0.0)) return triangleNormal(t0);
  beginQuery(w);
  const unsigned q = w.query_;
  const double disc = std::numbers::pi * radius * radius;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::vector<int>& open = w.open_;
  open.assign(1, t0);
  w.stamp_[t0] = q;
  for (size_t i = 0; i < open.size(); ++i) {
    const int t = open[i];
    const Eigen::Vector3d a = mesh_.vertices.row(mesh_.triangles(t, 0)).transpose();
    const Eigen::Vector3d b = mesh_.vertices.row(mesh_.triangles(t, 1)).transpose();
    const Eigen::Vector3d c = mesh_.vertices.row(mesh_.triangles(t, 2)).transpose();
    const double d = (closestPointOnTriangle(p.point, a, b, c) - p.point).norm();
    if (d >= radius) continue;
    sum += std::min(areas_[t], disc) * (1.0 - d / radius) * normals_.row(t).transpose();
    for (int k = 0; k < 3; ++k) {
      const int g = unfold_[t][k].neighbour;
      if (g >= 0 && w.stamp_[g] != q) {
        w.stamp_[g] = q;
        open.push_back(g);
      }
    }
  }
  return sum.norm() > 0.0 ? Eigen::Vector3d(sum.normalized()) : triangleNormal(t0);
}

}  // namespace dk
