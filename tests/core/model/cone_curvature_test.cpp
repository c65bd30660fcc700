#include "core/model/cone_curvature.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/model/node_normals.h"

namespace dk {
namespace {

// The spec's reference values on the unit sphere at L = 3 (spec §7), on TI itself. TI's cells
// are uneven (the fitted TR of implosion_test is checked node by node), so here the means.
TEST(ConeCurvature, UnitSphereAtLevelThreeMatchesTheSpecOnAverage) {
  const TessellatedSphere s = buildTessellatedSphere(3);
  const WaveFronts wf(s.neighbors, 10);
  const Eigen::MatrixXd cc =
      coneCurvature(wf, s.directions, nodeNormals(s.neighbors, s.directions), 10);
  EXPECT_NEAR(cc.col(1).mean(), 0.081, 0.01);
  EXPECT_NEAR(cc.col(2).mean(), 0.111, 0.01);
  for (int i = 0; i < s.nodeCount(); ++i)
    for (int j = 0; j < 10; ++j) ASSERT_GT(cc(i, j), 0.0) << "a sphere is convex everywhere";
}

// Why the spec's "± 0.01 at every node" cannot hold on this lattice: on TI itself the 12
// pentagons move CC_2 up to 0.166 (CC_3 up to 0.136), more than the fitted TR's 0.134
// (implosion_test), while the nodes whose 3-ball is hexagonal stay near the spec's values.
TEST(ConeCurvature, PentagonsOfTiSpreadItFarBeyondTheSpecsTolerance) {
  const TessellatedSphere s = buildTessellatedSphere(3);
  const WaveFronts wf(s.neighbors, 3);
  const Eigen::MatrixXd cc =
      coneCurvature(wf, s.directions, nodeNormals(s.neighbors, s.directions), 3);
  std::vector<char> pentagon(s.nodeCount(), 0);
  for (const auto& p : s.patches)
    if (p.size() == 5)
      for (int i : p) pentagon[i] = 1;
  double regular_max = 0.0, max2 = 0.0, max3 = 0.0;
  for (int i = 0; i < s.nodeCount(); ++i) {
    bool clear = true;
    for (int j = 0; j <= 3; ++j)
      for (int m : wf.layer(i, j)) clear = clear && !pentagon[m];
    if (clear) regular_max = std::max(regular_max, std::abs(cc(i, 1) - 0.081));
    max2 = std::max(max2, cc(i, 1));
    max3 = std::max(max3, cc(i, 2));
  }
  EXPECT_LT(regular_max, 0.012);
  EXPECT_GT(max2, 0.15);
  EXPECT_GT(max3, 0.13);
}

TEST(ConeCurvature, GrowsWithOrderOnASphereAndFlipsSignInside) {
  const TessellatedSphere s = buildTessellatedSphere(3);
  const WaveFronts wf(s.neighbors, 10);
  const Points normals = nodeNormals(s.neighbors, s.directions);
  const Eigen::MatrixXd cc = coneCurvature(wf, s.directions, normals, 10);
  // Seen from inside (normals flipped) the same sphere is concave by the same amount.
  const Eigen::MatrixXd inside = coneCurvature(wf, s.directions, -normals, 10);
  // The cone opens wider with the order: CC_j grows (about as j·e/2 for spacing e).
  for (int j = 1; j < 10; ++j) EXPECT_GT(cc.col(j).mean(), cc.col(j - 1).mean() + 0.02);
  for (int i = 0; i < s.nodeCount(); ++i)
    for (int j = 0; j < 10; ++j) ASSERT_DOUBLE_EQ(inside(i, j), -cc(i, j));
}

TEST(ConeCurvature, PlaneIsFlat) {
  // A flattened TI (all z = 0 on one hemisphere side) is not a valid fit; use a planar grid
  // instead: TI positions projected onto the tangent plane of node 0 near node 0.
  const TessellatedSphere s = buildTessellatedSphere(4);
  const Eigen::Vector3d axis = s.directions.row(0);
  Points flat = s.directions;
  for (int i = 0; i < flat.rows(); ++i) {
    Eigen::Vector3d p = s.directions.row(i);
    p -= (p.dot(axis) - 1.0) * axis;  // onto the plane touching the sphere at node 0
    flat.row(i) = p;
  }
  const WaveFronts wf(s.neighbors, 3);
  Points normals = nodeNormals(s.neighbors, flat);
  const Eigen::MatrixXd cc = coneCurvature(wf, flat, normals, 3);
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(cc(0, j), 0.0, 1e-9);
}

}  // namespace
}  // namespace dk
