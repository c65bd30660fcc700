// A pair of finger contacts given from outside (another planner's grasp, a ground-truth pair).
#pragma once

#include <Eigen/Core>

namespace dk {

/// One pair of finger contacts, input frame and units.
struct ContactPair {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Vector3d q = Eigen::Vector3d::Zero();
  int line = 0;  ///< 1-based line of the file where the pair starts
};

}  // namespace dk
