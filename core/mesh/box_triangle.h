// Exact tests between an axis-aligned box and a triangle, both in the box's own frame: overlap
// by the separating-axis theorem (Akenine-Möller, "Fast 3D triangle-box overlap testing", 2001)
// and the distance between the two convex sets (Ericson, Real-Time Collision Detection, §5.1).
#pragma once

#include <Eigen/Core>

namespace dk {

/// A box [lo, hi] in some frame (the gripper's, for the finger and palm boxes).
struct AxisBox {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero();  ///< smallest corner
  Eigen::Vector3d hi = Eigen::Vector3d::Zero();  ///< largest corner

  Eigen::Vector3d centre() const { return 0.5 * (lo + hi); }
  /// The box grown by `d` on every side.
  AxisBox inflated(double d) const { return {lo.array() - d, hi.array() + d}; }
};

/// True if the closed box and the closed triangle (a, b, c) share a point.
bool boxOverlapsTriangle(const AxisBox& box, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         const Eigen::Vector3d& c);

/// The distance between the box and the triangle (0 when they overlap).
double boxTriangleDistance(const AxisBox& box, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                           const Eigen::Vector3d& c);

}  // namespace dk
