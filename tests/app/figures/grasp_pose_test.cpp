// The hand drawn is the hand checked: with --gripper, a grasp's picture carries the gripper's
// three boxes at the pose and opening the approach search chose, seen from the side.
#include "app/figures/grasp_pose.h"

#include <gtest/gtest.h>

#include "app/figures/object_display.h"
#include "app/figures/view_axes.h"
#include "app/pipeline/analysis.h"
#include "core/grasp/parallel_gripper.h"

namespace dk {
namespace {

TEST(GraspPose, TheCheckedGripperIsDrawnAtItsPose) {
  AnalysisOptions o;
  o.mesh_path = std::string(DKGRASP_TEST_DATA) + "/box_25mm.stl";
  o.gripper = "panda";
  o.units = LengthUnits::kMillimetres;
  const Analysis a = analyze(o);
  ASSERT_FALSE(a.grasps.search.top.empty());
  const Grasp& g = a.grasps.search.top.front();
  const GraspApproach& chosen = a.approaches.at({std::min(g.p, g.q), std::max(g.p, g.q)});
  ASSERT_TRUE(chosen.found());
  const GraspPose pose = graspPose(a, prepareObjectDisplay(a, ViewAxes{}), g);
  ASSERT_EQ(pose.checked_hand.size(), 3u);  // the finger at P, the finger at Q, the palm
  const Eigen::Matrix3d frame = chosen.pose.topLeftCorner<3, 3>();
  const ParallelGripper hand = a.gripper->scaled(a.normalization.scale / a.metres_per_unit);
  const auto parts = gripperBoxes(hand, chosen.opening);
  for (int k = 0; k < 3; ++k) {
    EXPECT_LT((pose.checked_hand[k].axes - frame).norm(), 1e-12) << k;
    const Eigen::Vector3d centre =
        chosen.pose.topRightCorner<3, 1>() + frame * parts[static_cast<size_t>(k)].centre();
    EXPECT_LT((pose.checked_hand[k].center - centre).norm(), 1e-12) << k;
  }
  // The fingers stand on either side of the contacts along x, at the pads' opening.
  const double apart =
      (pose.checked_hand[1].center - pose.checked_hand[0].center).dot(frame.col(0));
  EXPECT_NEAR(apart, chosen.opening + hand.finger_thickness, 1e-9);
  // Seen along y of G, with the hand coming in along z.
  EXPECT_NEAR(std::abs(pose.view_direction.dot(frame.col(1))), 1.0, 1e-12);
  EXPECT_NEAR(pose.approach.dot(frame.col(2)), 1.0, 1e-12);
}

TEST(GraspPose, WithoutAGripperTheSchematicHandIsDrawn) {
  AnalysisOptions o;
  o.mesh_path = std::string(DKGRASP_TEST_DATA) + "/box_25mm.stl";
  const Analysis a = analyze(o);
  ASSERT_FALSE(a.grasps.search.top.empty());
  const GraspPose pose = graspPose(a, prepareObjectDisplay(a, ViewAxes{}), a.grasps.search.top[0]);
  EXPECT_TRUE(pose.checked_hand.empty());
}

}  // namespace
}  // namespace dk
