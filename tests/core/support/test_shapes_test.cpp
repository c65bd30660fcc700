#include "tests/core/support/test_shapes.h"

#include <gtest/gtest.h>

namespace dk::test {
namespace {

double signedVolume(const TriangleMesh& m) {
  double v = 0;
  for (int t = 0; t < m.triangleCount(); ++t) {
    const Eigen::Vector3d a = m.vertices.row(m.triangles(t, 0)),
                          b = m.vertices.row(m.triangles(t, 1)),
                          c = m.vertices.row(m.triangles(t, 2));
    v += a.dot(b.cross(c)) / 6.0;
  }
  return v;
}

TEST(TestShapes, AreOutwardWithTheirAnalyticVolume) {
  EXPECT_NEAR(signedVolume(makeCube(1.0)), 8.0, 1e-12);
  EXPECT_NEAR(signedVolume(makeLPrism()), 3.0, 1e-12);
  EXPECT_NEAR(signedVolume(makeWedge()), 1.0, 1e-12);
  EXPECT_NEAR(signedVolume(makeSquarePyramid()), 4.0 * 1.5 / 3.0, 1e-12);
  EXPECT_GT(signedVolume(makeTetrahedron()), 0.0);
  EXPECT_NEAR(signedVolume(makeUvSphere(64, 128)), 4.18879, 0.01);
}

}  // namespace
}  // namespace dk::test
