// The approach search on meshes in metres with the built-in grippers unscaled: a box's
// face-centre grasp, a slot too narrow for a finger, a surface in a pad's sweep, an object
// wider than the opening.
#include "core/grasp/grasp_approach.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "tests/core/support/gripper_shapes.h"
#include "tests/core/support/test_shapes.h"

namespace dk {
namespace {

ParallelGripper panda() { return *builtinGripper("panda"); }

ApproachOptions options() {
  ApproachOptions o;
  o.contact_tolerance = 0.001;
  return o;
}

double degrees(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180 / std::numbers::pi;
}

TEST(GraspApproach, BoxFaceCentreGraspIsFreeWithAnApproachAlongAFaceNormal) {
  const SurfaceQuery surface(test::makeCube(0.025));  // a 50 mm box
  const Eigen::Vector3d p(-0.025, 0, 0), q(0.025, 0, 0);
  const GraspApproach a = ApproachSearch(surface, panda(), options()).find(p, q);
  ASSERT_TRUE(a.found()) << graspRejectionName(a.rejection);
  const Eigen::Matrix3d R = a.pose.block<3, 3>(0, 0);
  EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
  EXPECT_LT(degrees(R.col(0), q - p), 1.0);  // x along PQ
  EXPECT_LT((a.pose.block<3, 1>(0, 3) - 0.5 * (p + q)).norm(), 1e-12);
  EXPECT_TRUE(R.col(1).isApprox(R.col(2).cross(R.col(0)), 1e-12));  // y = z × x
  EXPECT_EQ(a.pose.row(3), Eigen::RowVector4d(0, 0, 0, 1));
  // The approach is perpendicular to PQ and, with the most clearance, along a face normal
  // (the palm then stays 20 mm, the cap, from the box; at 45° only 10 mm).
  const Eigen::Vector3d z = R.col(2);
  EXPECT_NEAR(z.dot(q - p), 0.0, 1e-12);
  EXPECT_GT(std::max(std::abs(z.y()), std::abs(z.z())), std::cos(1.0 * std::numbers::pi / 180));
  EXPECT_NEAR(a.opening, 0.05 + 2 * panda().margin, 1e-12);
  EXPECT_NEAR(a.clearance, options().clearance_cap, 1e-12);
  EXPECT_EQ(a.approaches_free, a.approaches_tried);  // a lone box is free from every side
}

TEST(GraspApproach, TheApproachFromConeIsHonoured) {
  const SurfaceQuery surface(test::makeCube(0.025));
  ApproachOptions o = options();
  o.from = Eigen::Vector3d(0, 1, 1);  // the gripper comes from +y+z
  o.cone_degrees = 20;
  const GraspApproach a = ApproachSearch(surface, panda(), o).find({-0.025, 0, 0}, {0.025, 0, 0});
  ASSERT_TRUE(a.found());
  EXPECT_LE(degrees(-a.pose.block<3, 1>(0, 2), o.from), 20.0 + 1e-9);
  // PQ along the cone's axis leaves no approach in it.
  o.from = Eigen::Vector3d::UnitX();
  const GraspApproach none =
      ApproachSearch(surface, panda(), o).find({-0.025, 0, 0}, {0.025, 0, 0});
  EXPECT_EQ(none.rejection, GraspRejection::kApproach);
}

TEST(GraspApproach, APairDeepInASlotNarrowerThanTheFingerIsRejectedForTheFingers) {
  // Two walls 20 mm thick, 60 mm tall, with a 10 mm slot between them (a panda finger is
  // 15.2 mm thick): the pads fit the slot but the fingers would be inside the walls.
  const TriangleMesh walls = test::merged({test::makeBox({-0.025, -0.03, 0}, {-0.005, 0.03, 0.06}),
                                           test::makeBox({0.005, -0.03, 0}, {0.025, 0.03, 0.06})});
  const SurfaceQuery surface(walls);
  const GraspApproach a =
      ApproachSearch(surface, panda(), options()).find({-0.005, 0, 0.03}, {0.005, 0, 0.03});
  EXPECT_EQ(a.rejection, GraspRejection::kFingers);
  EXPECT_STREQ(graspRejectionName(a.rejection), "fingers");
  // The outer faces of the same walls, 50 mm apart, take the gripper.
  EXPECT_TRUE(ApproachSearch(surface, panda(), options())
                  .find({-0.025, 0, 0.03}, {0.025, 0, 0.03})
                  .found());
}

TEST(GraspApproach, AFingerWhollyInsideTheObjectCollides) {
  // The gripper at the centre of a 200 mm block: the fingers cross no surface, they lie inside
  // it (the inside test); the 204 mm palm crosses the block's sides.
  const TriangleMesh block = test::makeBox({-0.1, -0.1, -0.1}, {0.1, 0.1, 0.1});
  const SurfaceQuery surface(block);
  const ApproachSearch search(surface, panda(), options());
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  const PoseCollision c = search.check(pose, 0.04);  // the whole gripper inside the block
  EXPECT_TRUE(c.finger_p && c.finger_q && c.palm) << c.finger_p << c.finger_q << c.palm;
  EXPECT_FALSE(c.free());
}

TEST(GraspApproach, ASurfaceInAPadsSweepIsRejectedForTheSweep) {
  // A 1 mm plate 2.5 mm in front of the +x face, smaller than the pad: the fingers clear it
  // but the pad at Q would meet it before the face.
  const TriangleMesh mesh = test::merged(
      {test::makeCube(0.02), test::makeBox({0.0225, -0.004, -0.004}, {0.0235, 0.004, 0.004})});
  const SurfaceQuery surface(mesh);
  const GraspApproach a =
      ApproachSearch(surface, panda(), options()).find({-0.02, 0, 0}, {0.02, 0, 0});
  EXPECT_EQ(a.rejection, GraspRejection::kSweep);
}

TEST(GraspApproach, AnObjectWiderThanTheOpeningIsRejectedForTheOpening) {
  const SurfaceQuery surface(test::makeCube(0.05));  // 100 mm > the panda's 80 mm
  const GraspApproach a =
      ApproachSearch(surface, panda(), options()).find({-0.05, 0, 0}, {0.05, 0, 0});
  EXPECT_EQ(a.rejection, GraspRejection::kOpening);
  // The robotiq-2f85 opens 85 mm: an 84 mm box fits, the opening capped at 85 mm.
  const SurfaceQuery narrower(test::makeCube(0.042));
  const GraspApproach b = ApproachSearch(narrower, *builtinGripper("robotiq-2f85"), options())
                              .find({-0.042, 0, 0}, {0.042, 0, 0});
  ASSERT_TRUE(b.found()) << graspRejectionName(b.rejection);
  EXPECT_NEAR(b.opening, 0.085, 1e-12);
}

TEST(ParallelGripper, BuiltInsAreValidAndTheBasePoseUndoesTheTcp) {
  for (const std::string& name : builtinGripperNames()) {
    const ParallelGripper g = *builtinGripper(name);
    EXPECT_NO_THROW(validate(g)) << name;
    // G at the identity: B's origin is the TCP moved back along the approach.
    const Eigen::Matrix4d B = basePose(g, Eigen::Matrix4d::Identity());
    EXPECT_NEAR(B(2, 3), -g.tcp_B.z(), 1e-12) << name;
    EXPECT_NEAR((B.block<3, 3>(0, 0)).determinant(), 1.0, 1e-12) << name;
  }
  EXPECT_FALSE(builtinGripper("franka"));
  EXPECT_NEAR(builtinGripper("panda")->max_opening, 0.08, 0);
  EXPECT_NEAR(builtinGripper("robotiq-2f85")->max_opening, 0.085, 0);
}

}  // namespace
}  // namespace dk
