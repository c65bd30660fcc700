#include "core/grasp/gripper_clearance.h"

#include <cmath>
#include <numbers>

namespace dk {

GripperClearance::GripperClearance(const SurfaceQuery& surface_unit,
                                   const GripperGeometry& geometry)
    : surface_(surface_unit), geometry_(geometry) {}

bool GripperClearance::boxIsFree(const Eigen::Vector3d& contact, const Eigen::Vector3d& outward,
                                 const Eigen::Vector3d& approach) const {
  const double w = geometry_.width;
  const Eigen::Vector3d across = outward.cross(approach);
  // Box: s in [gap, gap + w] along outward, u in [-w/2, w/2] across, t in [-depth, w/2]
  // along the approach (the palm is at -depth). A 3 x 3 grid of lines along t and a 3 x 3
  // grid along u; any crossing of the surface blocks the finger.
  const double s_values[3] = {geometry_.gap, geometry_.gap + 0.5 * w, geometry_.gap + w};
  const double u_values[3] = {-0.5 * w, 0.0, 0.5 * w};
  const double t_from = -geometry_.depth, t_to = 0.5 * w;
  const double t_values[3] = {t_from, 0.5 * (t_from + t_to), t_to};
  for (double s : s_values) {
    for (double u : u_values) {
      const Eigen::Vector3d start = contact + s * outward + u * across + t_from * approach;
      if (surface_.castRay(start, approach, 0.0, t_to - t_from).hit) return false;
    }
    for (double t : t_values) {
      const Eigen::Vector3d start = contact + s * outward - 0.5 * w * across + t * approach;
      if (surface_.castRay(start, across, 0.0, w).hit) return false;
    }
  }
  return true;
}

bool GripperClearance::reachable(const Eigen::Vector3d& p, const Eigen::Vector3d& q) const {
  if (!(geometry_.width > 0.0)) return true;
  const Eigen::Vector3d d = (q - p).normalized();
  // Two unit vectors perpendicular to d span the approach circle.
  const Eigen::Vector3d helper =
      std::abs(d.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d e1 = d.cross(helper).normalized(), e2 = d.cross(e1);
  for (int k = 0; k < geometry_.approach_samples; ++k) {
    const double phi = 2.0 * std::numbers::pi * k / geometry_.approach_samples;
    const Eigen::Vector3d approach = std::cos(phi) * e1 + std::sin(phi) * e2;
    if (boxIsFree(p, -d, approach) && boxIsFree(q, d, approach)) return true;
  }
  return false;
}

}  // namespace dk
