#include "core/grasp/parallel_gripper.h"

#include <Eigen/Geometry>
#include <cmath>

#include "core/util/errors.h"
#include "core/util/number_text.h"

namespace dk {

ParallelGripper ParallelGripper::scaled(double s) const {
  ParallelGripper g = *this;
  for (double* length : {&g.min_opening, &g.max_opening, &g.pad_width, &g.pad_depth,
                         &g.finger_width, &g.finger_thickness, &g.finger_length, &g.margin})
    *length *= s;
  g.palm *= s;
  g.tcp_B *= s;
  return g;
}

std::vector<std::string> builtinGripperNames() { return {"panda", "robotiq-2f85", "generic"}; }

std::optional<ParallelGripper> builtinGripper(const std::string& name) {
  ParallelGripper g;
  g.name = name;
  if (name == "panda") {
    // franka_description hand.xacro: fingers travel 0..0.04 each along y of panda_hand from
    // z = 0.0584; the rubber tip box is 17.5 (x) × 15.2 (y) × 18.5 (z) mm centred at
    // z = 0.1037, the TCP at z = 0.1034; the screw mount 22 mm wide. The palm box is the hand
    // housing, ≈ 0.204 × 0.063 (commonly quoted; no datasheet found) and 0.0584 from the
    // flange to the finger joints.
    g.min_opening = 0.0;
    g.max_opening = 0.08;
    g.pad_width = 0.0175;
    g.pad_depth = 0.0185;
    g.finger_width = 0.022;
    g.finger_thickness = 0.0152;
    g.finger_length = 0.1034 + 0.0185 / 2 - 0.0584;
    g.palm = {0.204, 0.063, 0.0584};
    g.tcp_B = {0, 0, 0.1034};
    g.closing_B = Eigen::Vector3d::UnitY();
  } else if (name == "robotiq-2f85") {
    // robotiq_arg2f_85_model_macro.xacro: pads 22 × 6.35 × 37.5 mm, centred at z = 0.1303 of
    // the base link, 85 mm apart when open; closing along y. The body (≈ 0.085 × 0.075, knuckles
    // at z = 0.055) and the linkage beside the pads are approximated by the palm and a 20 mm
    // finger thickness (UNCONFIRMED: the manual's drawings were not available).
    g.min_opening = 0.0;
    g.max_opening = 0.085;
    g.pad_width = 0.022;
    g.pad_depth = 0.0375;
    g.finger_width = 0.022;
    g.finger_thickness = 0.02;
    g.finger_length = 0.1303 + 0.0375 / 2 - 0.055;
    g.palm = {0.085, 0.075, 0.055};
    g.tcp_B = {0, 0, 0.1303};
    g.closing_B = Eigen::Vector3d::UnitY();
  } else if (name == "generic") {
    g.min_opening = 0.0;
    g.max_opening = 0.1;
    g.pad_width = 0.02;
    g.pad_depth = 0.02;
    g.finger_width = 0.02;
    g.finger_thickness = 0.01;
    g.finger_length = 0.06;
    g.palm = {0.14, 0.05, 0.05};
    g.tcp_B = {0, 0, 0.1};
  } else {
    return std::nullopt;
  }
  return g;
}

void validate(const ParallelGripper& g) {
  auto positive = [](double v, const char* what) {
    if (!(v > 0.0 && v < 10.0))
      throw OptionError("gripper",
                        std::string(": ") + what + " must be in (0, 10) m, got " + exactDigits(v));
  };
  if (!(g.min_opening >= 0.0 && g.min_opening < g.max_opening))
    throw OptionError(
        "gripper", ": opening.min must be in [0, opening.max), got " + exactDigits(g.min_opening));
  positive(g.max_opening, "opening.max");
  positive(g.pad_width, "pad.width");
  positive(g.pad_depth, "pad.depth");
  positive(g.finger_width, "finger.width");
  positive(g.finger_thickness, "finger.thickness");
  positive(g.finger_length, "finger.length");
  for (int k = 0; k < 3; ++k) positive(g.palm[k], "palm.size");
  if (!(g.margin >= 0.0 && g.margin < 1.0))
    throw OptionError("gripper", ": margin must be in [0, 1) m, got " + exactDigits(g.margin));
  if (g.finger_length < g.pad_depth)
    throw OptionError("gripper", ": finger.length must be at least pad.depth");
  if (g.finger_width < g.pad_width)
    throw OptionError("gripper", ": finger.width must be at least pad.width");
  if (!g.tcp_B.allFinite()) throw OptionError("gripper", ": frame.tcp must be finite");
  if (!(std::abs(g.closing_B.norm() - 1) < 1e-6 && std::abs(g.approach_B.norm() - 1) < 1e-6 &&
        std::abs(g.closing_B.dot(g.approach_B)) < 1e-6))
    throw OptionError("gripper", ": frame.closing and frame.approach must be perpendicular");
}

std::array<AxisBox, 3> gripperBoxes(const ParallelGripper& g, double opening) {
  const double tip = 0.5 * g.pad_depth, base = tip - g.finger_length;
  const double half = 0.5 * opening, fw = 0.5 * g.finger_width;
  std::array<AxisBox, 3> boxes;
  boxes[kFingerAtP] = {{-half - g.finger_thickness, -fw, base}, {-half, fw, tip}};
  boxes[kFingerAtQ] = {{half, -fw, base}, {half + g.finger_thickness, fw, tip}};
  boxes[kPalm] = {{-0.5 * g.palm.x(), -0.5 * g.palm.y(), base - g.palm.z()},
                  {0.5 * g.palm.x(), 0.5 * g.palm.y(), base}};
  return boxes;
}

Eigen::Matrix4d basePose(const ParallelGripper& g, const Eigen::Matrix4d& pose_G) {
  // G in B: columns x = closing, y = approach × closing, z = approach; origin the TCP.
  Eigen::Matrix4d G_in_B = Eigen::Matrix4d::Identity();
  G_in_B.block<3, 1>(0, 0) = g.closing_B;
  G_in_B.block<3, 1>(0, 1) = g.approach_B.cross(g.closing_B);
  G_in_B.block<3, 1>(0, 2) = g.approach_B;
  G_in_B.block<3, 1>(0, 3) = g.tcp_B;
  Eigen::Matrix4d B_in_G = Eigen::Matrix4d::Identity();
  B_in_G.block<3, 3>(0, 0) = G_in_B.block<3, 3>(0, 0).transpose();
  B_in_G.block<3, 1>(0, 3) = -B_in_G.block<3, 3>(0, 0) * g.tcp_B;
  return pose_G * B_in_G;
}

}  // namespace dk
