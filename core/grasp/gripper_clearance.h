// A parallel two-finger gripper's reach (beyond the paper): can both fingers get to P and Q
// without entering the object?
#pragma once

#include "core/mesh/surface_query.h"

namespace dk {

/// The fingers, in the unit frame. Each finger is a box outside its contact: thickness
/// `width` along the line PQ (starting `gap` outside the contact), `width` across, and from
/// `width`/2 past the contact back to `depth` towards the palm along the approach direction.
struct GripperGeometry {
  double width = 0.0;         ///< finger width (and thickness), unit frame; 0 disables the check
  double depth = 0.0;         ///< how far the finger reaches along the approach, unit frame
  double gap = 0.01;          ///< clearance from the contact before a touch counts
  int approach_samples = 36;  ///< approach directions tried around PQ
};

/// Checks finger clearance by casting rays along a grid of lines inside each finger box:
/// a box any of those lines crosses the surface through is blocked. Thread-safe.
class GripperClearance {
 public:
  GripperClearance(const SurfaceQuery& surface_unit, const GripperGeometry& geometry);

  /// True if some approach direction perpendicular to PQ leaves both finger boxes free.
  bool reachable(const Eigen::Vector3d& p, const Eigen::Vector3d& q) const;

 private:
  bool boxIsFree(const Eigen::Vector3d& contact, const Eigen::Vector3d& outward,
                 const Eigen::Vector3d& approach) const;

  const SurfaceQuery& surface_;
  GripperGeometry geometry_;
};

}  // namespace dk
