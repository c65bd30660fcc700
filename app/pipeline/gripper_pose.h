// A gripper pose from outside (another planner's grasp, or dkgrasp's own export), as read.
#pragma once

#include <Eigen/Core>

namespace dk {

/// One pose, input frame and units, in the convention of the file (`score --pose-convention`).
struct GripperPose {
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  int line = 0;  ///< 1-based line of the file where the pose starts
};

/// How a pose's frame sits on the gripper. dkgrasp: G (origin at the TCP between the pad
/// centres, x closing, z approach). acronym-panda: ACRONYM's Panda frame (origin at the hand's
/// base, x closing, z approach, the pad centres at z = 0.1034 m).
enum class PoseConvention : int { kDkgrasp = 0, kAcronymPanda };

/// The TCP's height above the ACRONYM Panda frame's origin, metres (franka_description's
/// panda_hand_tcp; docs/gripper.md).
constexpr double kAcronymPandaTcp = 0.1034;

}  // namespace dk
