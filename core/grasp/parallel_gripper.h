// A parallel-jaw gripper as boxes: two fingers with their pads, and the palm (docs/gripper.md).
// Frame G of a grasp: origin at the tool centre point (TCP, midway between the pad centres),
// x the closing axis (from the finger at P towards the finger at Q), z the approach (from the
// palm towards the object), y = z × x, so that x × y = z (right-handed).
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/mesh/box_triangle.h"

namespace dk {

/// A parallel-jaw gripper's dimensions. Lengths in metres as described (docs/gripper.md), or in
/// whatever frame `scaled` moved them to.
struct ParallelGripper {
  std::string name;                ///< "panda", "robotiq-2f85", "generic", or the file's "name"
  double min_opening = 0.0;        ///< the smallest gap between the pads
  double max_opening = 0.08;       ///< the largest gap between the pads
  double pad_width = 0.02;         ///< the pad across the closing axis (along y of G)
  double pad_depth = 0.02;         ///< the pad along the approach (z of G), centred on the TCP
  double finger_width = 0.02;      ///< the finger box along y (at least the pad's width)
  double finger_thickness = 0.01;  ///< the finger box along x, outward from the pad face
  double finger_length = 0.05;     ///< from the fingertip (z = pad_depth / 2) back to the palm
  /// The palm box: along the closing axis, across it, along the approach (below the fingers).
  Eigen::Vector3d palm = Eigen::Vector3d(0.14, 0.05, 0.05);
  double margin = 0.005;  ///< each finger opens this far beyond its contact
  /// The TCP and axes in the gripper's own base (flange) frame B, for the flange pose.
  Eigen::Vector3d tcp_B = Eigen::Vector3d(0, 0, 0.1);
  Eigen::Vector3d closing_B = Eigen::Vector3d::UnitX();   ///< unit
  Eigen::Vector3d approach_B = Eigen::Vector3d::UnitZ();  ///< unit, perpendicular to closing_B

  /// The same gripper with every length multiplied by `s` (metres to another frame).
  ParallelGripper scaled(double s) const;
};

/// The built-in grippers' names, in the order the help lists them.
std::vector<std::string> builtinGripperNames();

/// A built-in gripper by name (exact), or nothing.
std::optional<ParallelGripper> builtinGripper(const std::string& name);

/// Throws OptionError("gripper", ...) naming the first dimension out of range.
void validate(const ParallelGripper& gripper);

/// The parts of the gripper, in the order gripperBoxes returns them.
enum GripperPart : int { kFingerAtP = 0, kFingerAtQ = 1, kPalm = 2 };

/// The finger at P (x < 0), the finger at Q (x > 0) and the palm, in G, with the pads
/// `opening` apart.
std::array<AxisBox, 3> gripperBoxes(const ParallelGripper& gripper, double opening);

/// The pose of the base frame B given the pose of G (both 4 × 4, same world frame).
Eigen::Matrix4d basePose(const ParallelGripper& gripper, const Eigen::Matrix4d& pose_G);

}  // namespace dk
