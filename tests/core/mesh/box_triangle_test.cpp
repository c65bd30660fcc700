// Box–triangle overlap and distance against cases worked out by hand.
#include "core/mesh/box_triangle.h"

#include <gtest/gtest.h>

namespace dk {
namespace {

const AxisBox kUnit{{-1, -1, -1}, {1, 1, 1}};

TEST(BoxTriangle, ATriangleThroughTheBoxWithNoVertexInsideOverlaps) {
  // A big triangle in the plane z = 0.5: its vertices far outside, its interior through the box.
  EXPECT_TRUE(boxOverlapsTriangle(kUnit, {-10, -10, 0.5}, {10, -10, 0.5}, {0, 10, 0.5}));
  EXPECT_DOUBLE_EQ(boxTriangleDistance(kUnit, {-10, -10, 0.5}, {10, -10, 0.5}, {0, 10, 0.5}), 0);
}

TEST(BoxTriangle, AFaceParallelTriangleIsAtItsGap) {
  EXPECT_FALSE(boxOverlapsTriangle(kUnit, {-10, -10, 1.25}, {10, -10, 1.25}, {0, 10, 1.25}));
  EXPECT_NEAR(boxTriangleDistance(kUnit, {-10, -10, 1.25}, {10, -10, 1.25}, {0, 10, 1.25}), 0.25,
              1e-12);
}

TEST(BoxTriangle, ATriangleAcrossACornerButOutsideIsSeparatedByItsNormal) {
  // The plane x + y + z = 3.3 passes beyond the corner (1, 1, 1) (at 3): no overlap although
  // the triangle's bounding box covers the box's corner. Distance (3.3 - 3) / sqrt 3.
  const Eigen::Vector3d a(3.3, 0, 0), b(0, 3.3, 0), c(0, 0, 3.3);
  EXPECT_FALSE(boxOverlapsTriangle(kUnit, a, b, c));
  EXPECT_NEAR(boxTriangleDistance(kUnit, a, b, c), 0.3 / std::sqrt(3.0), 1e-12);
  EXPECT_TRUE(boxOverlapsTriangle(kUnit, a * 0.9, b * 0.9, c * 0.9));  // 2.97 < 3
}

TEST(BoxTriangle, EdgeToEdgeDistance) {
  // A thin triangle whose nearest feature is its edge along y at x = 2, z = 2 against the box
  // edge x = 1, z = 1: distance sqrt 2.
  EXPECT_NEAR(boxTriangleDistance(kUnit, {2, -5, 2}, {2, 5, 2}, {3, 0, 3}), std::sqrt(2.0), 1e-12);
}

}  // namespace
}  // namespace dk
