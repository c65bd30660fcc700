#include "core/model/implosion.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <vector>

#include "core/model/cone_curvature.h"
#include "core/model/node_normals.h"
#include "tests/core/support/test_pipeline.h"
#include "tests/core/support/test_shapes.h"

namespace dk {
namespace {

struct Fit {
  std::vector<TessellatedSphere> hierarchy;
  ImplosionResult result;
  Points normals;
  Eigen::MatrixXd cc;
};

Fit fit(const TriangleMesh& mesh_unit, int level) {
  Fit f;
  f.hierarchy = buildTessellatedSphereHierarchy(level);
  const SurfaceQuery surface(mesh_unit);
  f.result = implode(f.hierarchy, surface);
  const auto& ti = f.hierarchy.back();
  f.normals = nodeNormals(ti.neighbors, f.result.positions);
  const WaveFronts wf(ti.neighbors, 10);
  f.cc = coneCurvature(wf, f.result.positions, f.normals, 10);
  return f;
}

TEST(Implosion, FineSphereIsFittedWithinTwoThousandths) {
  const Fit f = fit(test::makeUvSphere(128, 256), 3);
  const FitQuality& q = f.result.quality;
  EXPECT_LT(q.max_distance, 2e-3);
  EXPECT_EQ(q.folded_nodes, 0);
  EXPECT_EQ(q.bridging_nodes, 0);
  EXPECT_LT(q.coverage_max, 2e-2);
  // Away from the 12 pentagons (nodes whose 3-ball is a hexagonal lattice: 920 of 1280) the
  // spec's values hold at every node within its ±0.01 (measured: CC_2 0.075..0.084, CC_3
  // 0.106..0.118; TI itself spreads CC_2 over 0.074..0.092). Within three hops of a pentagon
  // the lattice defect moves them by up to 0.053.
  const auto& ti = f.hierarchy.back();
  const WaveFronts wf(ti.neighbors, 3);
  std::set<int> pentagon_nodes;
  for (const auto& p : ti.patches)
    if (p.size() == 5) pentagon_nodes.insert(p.begin(), p.end());
  int regular = 0;
  double sum2 = 0, sum3 = 0;
  for (int i = 0; i < ti.nodeCount(); ++i) {
    bool clear = true;
    for (int j = 0; j <= 3; ++j)
      for (int m : wf.layer(i, j)) clear = clear && !pentagon_nodes.count(m);
    const double tolerance = clear ? 0.01 : 0.06;
    if (clear) {
      ++regular;
      sum2 += f.cc(i, 1);
      sum3 += f.cc(i, 2);
    }
    ASSERT_NEAR(f.cc(i, 1), 0.081, tolerance) << "CC_2 at node " << i;
    ASSERT_NEAR(f.cc(i, 2), 0.111, tolerance) << "CC_3 at node " << i;
  }
  EXPECT_NEAR(sum2 / regular, 0.081, 0.005);
  EXPECT_NEAR(sum3 / regular, 0.111, 0.005);
  EXPECT_EQ(regular, 920);
}

// A node is inside a face of an axis-aligned box when it and its two first wave-fronts lie on
// the same face plane.
int faceOf(const Eigen::Vector3d& p, double h) {
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side)
      if (std::abs(p(axis) - (side ? h : -h)) < 1e-6) return 2 * axis + side;
  return -1;
}

TEST(Implosion, CubeFacesStayFlatWithTheFaceNormal) {
  const double h = 1.0 / std::sqrt(3.0);  // unit frame: corners on the unit sphere
  const Fit f = fit(test::makeCube(h), 3);
  const auto& ti = f.hierarchy.back();
  const WaveFronts wf(ti.neighbors, 2);
  EXPECT_EQ(f.result.quality.folded_nodes, 0);
  EXPECT_EQ(f.result.quality.bridging_nodes, 0);
  int inside = 0, edge = 0;
  for (int i = 0; i < ti.nodeCount(); ++i) {
    const Eigen::Vector3d p = f.result.positions.row(i);
    const int face = faceOf(p, h);
    ASSERT_GE(face, 0) << "node " << i << " is off the cube";
    bool interior = true;
    for (int j = 1; j <= 2; ++j)
      for (int m : wf.layer(i, j))
        interior = interior && faceOf(f.result.positions.row(m), h) == face;
    if (interior) {
      ++inside;
      Eigen::Vector3d normal = Eigen::Vector3d::Zero();
      normal(face / 2) = face % 2 ? 1.0 : -1.0;
      ASSERT_GT(f.normals.row(i).dot(normal), 1.0 - 1e-9) << "node " << i;
      ASSERT_NEAR(f.cc(i, 0), 0.0, 1e-9);
      ASSERT_NEAR(f.cc(i, 1), 0.0, 1e-9);
    }
    // Next to a convex edge: the first wave-front reaches another face.
    bool straddles = false;
    for (int m : wf.layer(i, 1))
      straddles = straddles || faceOf(f.result.positions.row(m), h) != face;
    if (straddles) {
      ++edge;
      ASSERT_GT(f.cc(i, 1), 0.05) << "convex edge node " << i;
    }
  }
  EXPECT_GT(inside, ti.nodeCount() / 2);
  EXPECT_GT(edge, 12);
}

TEST(Implosion, LPrismConcaveEdgeIsNegative) {
  // Unit frame by hand: the L prism's centroid is not at the origin, so shift and scale it.
  TriangleMesh m = test::makeLPrism();
  Eigen::Vector3d c(5.0 / 6.0, 0.5, 5.0 / 6.0);  // area centroid of the L, mid depth
  double r = 0;
  for (int i = 0; i < m.vertexCount(); ++i)
    r = std::max(r, (m.vertices.row(i).transpose() - c).norm());
  for (int i = 0; i < m.vertexCount(); ++i)
    m.vertices.row(i) = (m.vertices.row(i).transpose() - c) / r;
  const Fit f = fit(m, 3);
  EXPECT_EQ(f.result.quality.folded_nodes, 0);
  EXPECT_EQ(f.result.quality.bridging_nodes, 0);
  const Eigen::Vector3d edge_point = (Eigen::Vector3d(1, 0.5, 1) - c) / r;
  int concave = 0;
  for (int i = 0; i < f.result.positions.rows(); ++i) {
    const Eigen::Vector3d p = f.result.positions.row(i);
    // Nodes next to the concave edge x = z = 1 (away from the end caps).
    if (std::abs(p.x() - edge_point.x()) < 0.03 && std::abs(p.z() - edge_point.z()) < 0.03 &&
        std::abs(p.y() - edge_point.y()) < 0.3) {
      ++concave;
      EXPECT_LT(f.cc(i, 1), -0.05) << "node " << i << " at " << p.transpose();
    }
  }
  EXPECT_GE(concave, 3);
}

TEST(Implosion, IsDeterministic) {
  const TriangleMesh m = test::makeUvSphere(32, 64);
  const Fit a = fit(m, 2), b = fit(m, 2);
  EXPECT_EQ(a.result.positions, b.result.positions);
}

// Bridging nodes are never contacts: not eligible, and in no grasp of either strategy.
void expectNoBridgeInAnyGrasp(const test::TestObject& o) {
  const std::vector<char>& bridging = o.model.fit.bridging;
  for (int i = 0; i < o.model.nodeCount(); ++i)
    if (bridging[i]) {
      ASSERT_FALSE(o.grasps.field.eligible[i]) << "bridging node " << i;
    }
  for (const Grasp& g : o.grasps.search.top)
    EXPECT_FALSE(bridging[g.p] || bridging[g.q]) << "grasp " << g.p << "-" << g.q;
  for (const KernelPairGrasps& k : o.grasps.search.kernel_pairs)
    for (const Grasp& g : k.grasps)
      EXPECT_FALSE(bridging[g.p] || bridging[g.q]) << "grasp " << g.p << "-" << g.q;
}

TEST(Implosion, TorusHoleIsBridgedAndNeverGrasped) {
  const test::TestObject o = test::analyzeMesh(test::loadTestMesh("torus.stl"), 3);
  const ImplosionResult& fit = o.model.fit;
  EXPECT_EQ(fit.quality.folded_nodes, 0);
  // The torus (axis z) has a hole of radius min |xy| of its vertices; TR, a sphere, must span
  // it, and the nodes spanning it are bridging.
  double hole = 1e9;
  for (int v = 0; v < o.mesh_unit.vertexCount(); ++v)
    hole = std::min(hole, o.mesh_unit.vertices.row(v).head<2>().norm());
  const double spacing = fit.quality.spacing_mean;
  int over_hole = 0;
  for (int i = 0; i < o.model.nodeCount(); ++i) {
    const double radial = fit.positions.row(i).head<2>().norm();
    if (radial < hole - spacing) {  // well inside the hole: nothing of S is near
      ++over_hole;
      EXPECT_TRUE(fit.bridging[i]) << "node " << i << " spans the hole but is not bridging";
    }
    if (fit.bridging[i]) {
      EXPECT_LT(radial, hole + spacing) << "bridging node " << i << " off the hole";
    }
  }
  EXPECT_GT(over_hole, 10);
  EXPECT_GE(fit.quality.bridging_nodes, over_hole);
  expectNoBridgeInAnyGrasp(o);
}

// The rims of an open mesh's holes: loops of edges used by one triangle, each as its vertices.
std::vector<std::vector<int>> holeRims(const TriangleMesh& m) {
  std::map<std::pair<int, int>, int> uses;
  for (int t = 0; t < m.triangleCount(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = m.triangles(t, k), b = m.triangles(t, (k + 1) % 3);
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  std::map<int, std::vector<int>> next;
  for (const auto& [edge, count] : uses)
    if (count == 1) {
      next[edge.first].push_back(edge.second);
      next[edge.second].push_back(edge.first);
    }
  std::vector<std::vector<int>> rims;
  std::set<int> seen;
  for (const auto& [start, unused] : next) {
    if (seen.count(start)) continue;
    std::vector<int> rim, stack{start};
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      if (!seen.insert(v).second) continue;
      rim.push_back(v);
      for (int w : next[v]) stack.push_back(w);
    }
    rims.push_back(rim);
  }
  return rims;
}

TEST(Implosion, OpenBunnyHolesAreBridgedWithoutFolds) {
  const test::TestObject o = test::analyzeMesh(test::loadTestMesh("stanford_bunny_open.obj"), 3);
  const ImplosionResult& fit = o.model.fit;
  EXPECT_EQ(fit.quality.folded_nodes, 0);
  // Every hole wider than 1.5 node spacings (4 of its 5 at this level) is spanned by bridging
  // nodes near it.
  const double spacing = fit.quality.spacing_mean;
  int wide = 0;
  for (const std::vector<int>& rim : holeRims(o.mesh_unit)) {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int v : rim) centre += o.mesh_unit.vertices.row(v).transpose();
    centre /= static_cast<double>(rim.size());
    double radius = 0;
    for (int v : rim)
      radius = std::max(radius, (o.mesh_unit.vertices.row(v).transpose() - centre).norm());
    if (radius < 1.5 * spacing) continue;
    ++wide;
    int bridging = 0;
    for (int i = 0; i < o.model.nodeCount(); ++i)
      bridging += fit.bridging[i] && (fit.positions.row(i).transpose() - centre).norm() < radius;
    EXPECT_GT(bridging, 0) << "hole at " << centre.transpose() << " of radius " << radius;
  }
  EXPECT_EQ(wide, 4);
  expectNoBridgeInAnyGrasp(o);
}

}  // namespace
}  // namespace dk
