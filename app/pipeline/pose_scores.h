// Scores for gripper poses from outside (docs/gripper.md, `score --poses`): close the gripper
// along its closing axis from each pad centre to the first surface hit, then the contacts' F
// and ε (as `score --pairs`), and whether the open gripper collides.
#pragma once

#include <string>
#include <vector>

#include "app/pipeline/gripper_pose.h"
#include "app/pipeline/pair_scores.h"

namespace dk {

/// What `score --poses` says of one pose.
struct PoseScore {
  GripperPose given;        ///< as read, input frame
  Eigen::Matrix4d pose_G;   ///< G (dkgrasp convention), input frame
  std::string rejection;    ///< "" or "no contact", "opening", "fingers", "palm"
  bool contacts = false;    ///< both pads met the surface
  double opening = 0.0;     ///< the pads' gap when open, input units
  PoseCollision collision;  ///< clearance in input units
  PairScore pair;           ///< the contacts' scores (when `contacts`)
};

/// Scores every pose on the analysed object, which must have a gripper. Throws
/// std::logic_error without one (the command refuses before the analysis).
std::vector<PoseScore> scoreGripperPoses(const Analysis& analysis,
                                         const std::vector<GripperPose>& poses,
                                         PoseConvention convention);

}  // namespace dk
