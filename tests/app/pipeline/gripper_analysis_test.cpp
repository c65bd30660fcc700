// The gripper through the whole pipeline (docs/gripper.md): a cup with a handle checked
// independently, an object wider than the opening, the units, and the round trip through
// `score --poses`.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "app/files/analysis_json.h"
#include "app/pipeline/analysis.h"
#include "app/pipeline/pose_scores.h"
#include "tests/core/support/gripper_shapes.h"
#include "tests/core/support/test_pipeline.h"
#include "tests/core/support/test_shapes.h"

namespace dk {
namespace {

Analysis analyzeWithGripper(const std::string& path, int level, LengthUnits units,
                            const std::string& gripper = "panda") {
  AnalysisOptions o;
  o.mesh_path = path;
  o.model.level = level;
  o.gripper = gripper;
  o.units = units;
  return analyze(o);
}

const GraspApproach& approachOf(const Analysis& a, const Grasp& g) {
  return a.approaches.at({g.p, g.q});
}

bool hasWarning(const Analysis& a, const std::string& text) {
  for (const std::string& w : a.warnings)
    if (w.find(text) != std::string::npos) return true;
  return false;
}

TEST(GripperAnalysis, NoTopTenGraspOfTheCupPutsAFingerOrThePalmIntoIt) {
  const TriangleMesh cup = test::makeCupWithHandle();
  const Analysis a =
      analyzeWithGripper(test::writeTemporaryObj(cup, "cup"), 3, LengthUnits::kMetres);
  ASSERT_GE(a.grasps.search.top.size(), 10u);
  const double unit_per_metre = a.normalization.scale;  // metres in, so 1 input unit = 1 m
  const ParallelGripper hand = a.gripper->scaled(unit_per_metre);
  for (int r = 0; r < 10; ++r) {
    const GraspApproach& ap = approachOf(a, a.grasps.search.top[r]);
    ASSERT_TRUE(ap.found());
    // Independently of the search: every triangle against every box (no tree, no culling),
    // and points inside each box every 4 mm (fingers) or 12 mm (palm) by the winding number
    // (no Embree), on the mesh in the unit frame.
    const std::array<AxisBox, 3> boxes = gripperBoxes(hand, ap.opening);
    for (int k = 0; k < 3; ++k) {
      EXPECT_FALSE(test::boxTouchesMesh(a.mesh_unit, boxes[k], ap.pose))
          << "rank " << r + 1 << " part " << k;
      const double spacing = (k == kPalm ? 0.012 : 0.004) * unit_per_metre;
      for (const Eigen::Vector3d& p : test::boxSamples(boxes[k], ap.pose, spacing))
        ASSERT_FALSE(test::insideByWinding(a.mesh_unit, p)) << "rank " << r + 1 << " part " << k;
    }
  }
  // The handle and the rim make the gripper reject pairs the contacts alone would keep.
  long long rejected = 0;
  for (const auto& [reason, count] : a.gripper_rejections.by_reason) rejected += count;
  EXPECT_GT(rejected, 0);
}

TEST(GripperAnalysis, AnObjectWiderThanTheOpeningEverywhereHasNoGraspAndTheWarningSaysWhy) {
  // A 120 mm cube: every face pair is 120 mm apart, the panda opens 80 mm.
  const Analysis a = analyzeWithGripper(test::writeTemporaryObj(test::makeCube(0.06), "wide"), 2,
                                        LengthUnits::kMetres);
  EXPECT_TRUE(a.grasps.search.top.empty());
  EXPECT_TRUE(a.grasps.search.kernel_pairs.empty());
  EXPECT_TRUE(hasWarning(a, "wider than the panda gripper's opening (0.08 m)")) << [&] {
    std::string all;
    for (const std::string& w : a.warnings) all += w + "\n";
    return all;
  }();
}

TEST(GripperAnalysis, MetresAndMillimetresGiveTheSamePosesScaledAndAutoGuessesBoth) {
  // The duck (no symmetry, so no ties in F to fall either way in the last bit), 0.1 m across.
  const TriangleMesh duck = test::loadTestMesh("duck.obj");
  const TriangleMesh box_m =
      test::transformed(duck, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), 0.04);
  const TriangleMesh box_mm =
      test::transformed(duck, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), 40.0);
  const Analysis m =
      analyzeWithGripper(test::writeTemporaryObj(box_m, "duck_m"), 2, LengthUnits::kAuto);
  const Analysis mm =
      analyzeWithGripper(test::writeTemporaryObj(box_mm, "duck_mm"), 2, LengthUnits::kAuto);
  EXPECT_EQ(m.units, LengthUnits::kMetres);
  EXPECT_EQ(mm.units, LengthUnits::kMillimetres);
  EXPECT_TRUE(m.units_guessed && mm.units_guessed);
  EXPECT_TRUE(hasWarning(m, "--units auto took the mesh to be in m "));
  EXPECT_TRUE(hasWarning(mm, "--units auto took the mesh to be in mm "));
  EXPECT_EQ(parametersToJson(mm)["length_units"], "mm");
  ASSERT_FALSE(m.grasps.search.top.empty());
  ASSERT_EQ(m.grasps.search.top.size(), mm.grasps.search.top.size());
  for (size_t r = 0; r < m.grasps.search.top.size(); ++r) {
    const GraspApproach& a = approachOf(m, m.grasps.search.top[r]);
    const GraspApproach& b = approachOf(mm, mm.grasps.search.top[r]);
    const Eigen::Matrix4d pa = poseToInput(m, a.pose), pb = poseToInput(mm, b.pose);
    EXPECT_LT((pa.block<3, 3>(0, 0) - pb.block<3, 3>(0, 0)).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_LT((1000.0 * pa.block<3, 1>(0, 3) - pb.block<3, 1>(0, 3)).norm(), 1e-6);
    EXPECT_NEAR(1000.0 * m.normalization.lengthToInput(a.opening),
                mm.normalization.lengthToInput(b.opening), 1e-6);
  }
  // Told the mm duck is in metres, it is 100 m across: no grasp.
  const Analysis wrong =
      analyzeWithGripper(test::writeTemporaryObj(box_mm, "duck_mm_as_m"), 2, LengthUnits::kMetres);
  EXPECT_TRUE(wrong.grasps.search.top.empty());
  EXPECT_FALSE(wrong.units_guessed);
}

// A grasp's pose fed back to `score --poses` closes on the same contacts (within a node
// spacing), the same F and the same ε.
void expectRoundTrip(const Analysis& a, int grasps) {
  std::vector<GripperPose> poses;
  std::vector<Grasp> ranked;
  for (const Grasp& g : a.grasps.search.top) {
    if (static_cast<int>(poses.size()) == grasps) break;
    GripperPose pose;
    pose.pose = poseToInput(a, approachOf(a, g).pose);
    poses.push_back(pose);
    ranked.push_back(g);
  }
  ASSERT_FALSE(poses.empty());
  const std::vector<PoseScore> scores = scoreGripperPoses(a, poses, PoseConvention::kDkgrasp);
  const double spacing = a.normalization.lengthToInput(a.model.fit.quality.spacing_mean);
  for (size_t i = 0; i < scores.size(); ++i) {
    const PoseScore& s = scores[i];
    const Grasp& g = ranked[i];
    ASSERT_TRUE(s.contacts) << "rank " << i + 1 << ": " << s.rejection;
    EXPECT_TRUE(s.collision.free()) << "rank " << i + 1;
    const Eigen::Vector3d p =
        a.normalization.toInput(a.grasps.field.positions.row(g.p).transpose());
    const Eigen::Vector3d q =
        a.normalization.toInput(a.grasps.field.positions.row(g.q).transpose());
    EXPECT_LT((s.pair.pair.p - p).norm(), spacing) << "rank " << i + 1;
    EXPECT_LT((s.pair.pair.q - q).norm(), spacing) << "rank " << i + 1;
    EXPECT_EQ(std::minmax(s.pair.node_p, s.pair.node_q), std::minmax(g.p, g.q)) << "rank " << i + 1;
    EXPECT_EQ(s.pair.quality.quality, g.quality.quality) << "rank " << i + 1;
    EXPECT_NEAR(s.pair.epsilon, a.epsilon.at({g.p, g.q}), 1e-3 * a.epsilon.at({g.p, g.q}) + 1e-12)
        << "rank " << i + 1;
  }
}

TEST(GripperAnalysis, ABoxGraspsPoseFedBackToScoreGivesTheSameContactsFAndEpsilon) {
  const Analysis a = analyzeWithGripper(test::writeTemporaryObj(test::makeCube(0.025), "rt_box"), 3,
                                        LengthUnits::kMetres);
  expectRoundTrip(a, 5);
}

TEST(GripperAnalysis, AnAcronymPandaPoseOfABoxClosesOnTheFaceCentres) {
  const Analysis a = analyzeWithGripper(test::writeTemporaryObj(test::makeCube(0.025), "acronym"),
                                        2, LengthUnits::kMetres);
  // ACRONYM's Panda frame 0.1034 m below the box centre, approach +z, closing along x.
  GripperPose pose;
  pose.pose(2, 3) = -0.1034;
  const std::vector<PoseScore> s = scoreGripperPoses(a, {pose}, PoseConvention::kAcronymPanda);
  ASSERT_TRUE(s[0].contacts) << s[0].rejection;
  EXPECT_LT((s[0].pair.pair.p - Eigen::Vector3d(-0.025, 0, 0)).norm(), 1e-9);
  EXPECT_LT((s[0].pair.pair.q - Eigen::Vector3d(0.025, 0, 0)).norm(), 1e-9);
  EXPECT_TRUE(s[0].collision.free());
  EXPECT_TRUE(s[0].rejection.empty());
  EXPECT_LT(s[0].pose_G.col(3).head<3>().norm(), 1e-12);  // the TCP at the centre
  // The same pose read as dkgrasp's puts the TCP 0.1034 m below the box: nothing to close on.
  const std::vector<PoseScore> off = scoreGripperPoses(a, {pose}, PoseConvention::kDkgrasp);
  EXPECT_FALSE(off[0].contacts);
  EXPECT_EQ(off[0].rejection, "no contact");
  // A pose through the box's middle with the approach along x: the fingers would stand in it.
  GripperPose inside;
  inside.pose.block<3, 3>(0, 0) =
      Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const std::vector<PoseScore> c = scoreGripperPoses(a, {inside}, PoseConvention::kDkgrasp);
  ASSERT_TRUE(c[0].contacts);
  EXPECT_TRUE(c[0].collision.free());  // still a clean side grasp: the closing axis is -z
}

}  // namespace
}  // namespace dk
