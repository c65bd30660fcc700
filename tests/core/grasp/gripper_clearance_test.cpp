// Finger clearance, pair by pair, on the spool: its core sits between two flanges.
#include "core/grasp/gripper_clearance.h"

#include <gtest/gtest.h>

#include "core/mesh/normalization.h"
#include "tests/core/support/test_pipeline.h"

namespace dk {
namespace {

// The spool of tests/data (input units): its axis is x; one flange spans x in [-0.26, -0.164]
// out to radius 0.5, the other [0.125, 0.22] out to radius 0.41 to 0.455, and the core between
// them (a gap of 0.289) has radius 0.23.
struct Spool {
  Normalization normalization;
  SurfaceQuery surface;
  explicit Spool(const TriangleMesh& input)
      : normalization(computeNormalization(input, true)),
        surface(normalized(input, normalization)) {}

  // The surface point hit from the axis point at input x along direction `dir` (unit frame).
  Eigen::Vector3d fromAxis(double x_input, const Eigen::Vector3d& dir) const {
    const RayHit hit = surface.castRay(normalization.toUnit(Eigen::Vector3d(x_input, 0, 0)), dir);
    EXPECT_TRUE(hit.hit);
    return hit.point;
  }
  double unit(double input_length) const { return input_length * normalization.scale; }
};

TEST(GripperClearance, TheSpoolCoreTakesThinFingersButNotFingersWiderThanTheGap) {
  const Spool spool(test::loadTestMesh("spool.off"));
  const double mid = (-0.164 + 0.125) / 2;  // the core's middle, input x
  const Eigen::Vector3d p = spool.fromAxis(mid, Eigen::Vector3d::UnitY());
  const Eigen::Vector3d q = spool.fromAxis(mid, -Eigen::Vector3d::UnitY());
  ASSERT_NEAR((p - q).norm(), spool.unit(0.46), spool.unit(0.01));  // the core, not a flange's rim

  GripperGeometry thin;
  thin.width = spool.unit(0.02);
  thin.depth = spool.unit(0.1);
  EXPECT_TRUE(GripperClearance(spool.surface, thin).reachable(p, q));

  // Wider than the 0.289 gap between the flanges, and longer than it (from the palm to the
  // finger's tip past the contact), so that neither a radial approach nor one along the axis
  // fits. (A stubby finger, depth + width/2 < 0.289, could enter the gap along the axis.)
  GripperGeometry wide = thin;
  wide.width = spool.unit(0.35);
  wide.depth = spool.unit(0.3);
  EXPECT_FALSE(GripperClearance(spool.surface, wide).reachable(p, q));

  // Approaching radially between the flanges, length does not matter: thin fingers that
  // reach out past the rims still fit.
  GripperGeometry thin_deep = thin;
  thin_deep.depth = spool.unit(0.6);
  EXPECT_TRUE(GripperClearance(spool.surface, thin_deep).reachable(p, q));
}

TEST(GripperClearance, AFlangeRimTakesWideFingers) {
  const Spool spool(test::loadTestMesh("spool.off"));
  const double flange = -0.22;
  const Eigen::Vector3d p = spool.fromAxis(flange, Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d q = spool.fromAxis(flange, -Eigen::Vector3d::UnitZ());
  ASSERT_NEAR((p - q).norm(), spool.unit(1.0), spool.unit(0.01));  // the rim

  GripperGeometry wide;
  wide.width = spool.unit(0.1);  // as wide as the flange is thick
  wide.depth = spool.unit(0.3);
  EXPECT_TRUE(GripperClearance(spool.surface, wide).reachable(p, q));
}

}  // namespace
}  // namespace dk
