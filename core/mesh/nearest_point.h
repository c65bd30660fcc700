// The nearest of a few thousand points, by brute force (TR's nodes to a given contact).
#pragma once

#include <Eigen/Core>

#include "core/mesh/triangle_mesh.h"

namespace dk {

/// The row of `points` nearest to `x` (ties: the lowest row); `points` must not be empty.
inline int nearestPoint(const Points& points, const Eigen::Vector3d& x) {
  Eigen::Index best = 0;
  (points.rowwise() - x.transpose()).rowwise().squaredNorm().minCoeff(&best);
  return static_cast<int>(best);
}

}  // namespace dk
