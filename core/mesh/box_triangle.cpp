#include "core/mesh/box_triangle.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/mesh/surface_query.h"

namespace dk {

namespace {

// True if the projections of the triangle (vertices relative to the box centre) and of the box
// (half sizes h) on `axis` are disjoint.
bool separates(const Eigen::Vector3d& axis, const Eigen::Vector3d& v0, const Eigen::Vector3d& v1,
               const Eigen::Vector3d& v2, const Eigen::Vector3d& h) {
  if (axis.squaredNorm() < 1e-24) return false;  // parallel edges: no axis
  const double p0 = axis.dot(v0), p1 = axis.dot(v1), p2 = axis.dot(v2);
  const double r =
      h.x() * std::abs(axis.x()) + h.y() * std::abs(axis.y()) + h.z() * std::abs(axis.z());
  return std::min({p0, p1, p2}) > r || std::max({p0, p1, p2}) < -r;
}

// The squared distance between segments p1q1 and p2q2 (Ericson §5.1.9).
double segmentDistanceSquared(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1,
                              const Eigen::Vector3d& p2, const Eigen::Vector3d& q2) {
  const Eigen::Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  constexpr double kTiny = 1e-30;
  double s = 0, t = 0;
  if (a <= kTiny && e <= kTiny) return r.squaredNorm();
  if (a <= kTiny) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= kTiny) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > kTiny ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return (p1 + d1 * s - (p2 + d2 * t)).squaredNorm();
}

}  // namespace

bool boxOverlapsTriangle(const AxisBox& box, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         const Eigen::Vector3d& c) {
  const Eigen::Vector3d centre = box.centre(), h = 0.5 * (box.hi - box.lo);
  const Eigen::Vector3d v0 = a - centre, v1 = b - centre, v2 = c - centre;
  // The box's three face normals.
  for (int k = 0; k < 3; ++k)
    if (std::min({v0[k], v1[k], v2[k]}) > h[k] || std::max({v0[k], v1[k], v2[k]}) < -h[k])
      return false;
  // The triangle's normal, then the nine edge cross products.
  const std::array<Eigen::Vector3d, 3> edges{v1 - v0, v2 - v1, v0 - v2};
  if (separates(edges[0].cross(edges[1]), v0, v1, v2, h)) return false;
  for (const Eigen::Vector3d& e : edges)
    for (int k = 0; k < 3; ++k)
      if (separates(Eigen::Vector3d::Unit(k).cross(e), v0, v1, v2, h)) return false;
  return true;
}

double boxTriangleDistance(const AxisBox& box, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                           const Eigen::Vector3d& c) {
  if (boxOverlapsTriangle(box, a, b, c)) return 0.0;
  // Two disjoint convex polytopes are nearest at a vertex-face or an edge-edge pair.
  double best = 1e300;
  const std::array<Eigen::Vector3d, 3> tri{a, b, c};
  for (const Eigen::Vector3d& v : tri)
    best = std::min(best, (v - v.cwiseMax(box.lo).cwiseMin(box.hi)).squaredNorm());
  std::array<Eigen::Vector3d, 8> corners;
  for (int k = 0; k < 8; ++k)
    corners[k] = {k & 1 ? box.hi.x() : box.lo.x(), k & 2 ? box.hi.y() : box.lo.y(),
                  k & 4 ? box.hi.z() : box.lo.z()};
  for (const Eigen::Vector3d& p : corners)
    best = std::min(best, (p - closestPointOnTriangle(p, a, b, c)).squaredNorm());
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 8; ++k)
      for (int axis = 0; axis < 3; ++axis) {
        const int bit = 1 << axis;
        if (k & bit) continue;  // each of the 12 edges once: from the corner with the bit clear
        best = std::min(
            best, segmentDistanceSquared(tri[i], tri[(i + 1) % 3], corners[k], corners[k | bit]));
      }
  return std::sqrt(best);
}

}  // namespace dk
