// The tessellated sphere TI of the MWS model (spec §2; paper §2.1).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/mesh/triangle_mesh.h"

namespace dk {

/// The three neighbours of each node, counter-clockwise seen from outside.
using NodeNeighbors = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;

/// TI at one subdivision level: the dual of an icosahedron split 1→4 `level` times.
/// Node j is triangle j of the primal mesh G; a patch is a vertex of G (5 or 6 nodes).
struct TessellatedSphere {
  int level = 0;                          ///< subdivision level L; n = 20·4^L nodes
  Points directions;                      ///< n x 3 unit vectors u_j (normalised centroids of G)
  NodeNeighbors neighbors;                ///< n x 3, CCW seen from outside
  TriangleMesh primal;                    ///< G on the unit sphere; primal.triangles row j = node j
  std::vector<std::vector<int>> patches;  ///< per G vertex: its 5 or 6 nodes, CCW

  int nodeCount() const { return static_cast<int>(directions.rows()); }
  int patchCount() const { return static_cast<int>(patches.size()); }
  /// The three patches containing node j (the vertices of G's triangle j).
  Eigen::Vector3i nodePatches(int j) const { return primal.triangles.row(j).transpose(); }
};

/// Number of TI nodes at level L (20·4^L).
int tessellatedSphereNodeCount(int level);

/// TI at levels 0..max_level, in order. Node c of level l+1 is child (c % 4) of node c / 4 of
/// level l: children 0..2 hold the parent's corners 0..2, child 3 is the centre. Throws
/// std::invalid_argument outside 0..8.
std::vector<TessellatedSphere> buildTessellatedSphereHierarchy(int max_level);

/// TI at one level (the last element of the hierarchy).
TessellatedSphere buildTessellatedSphere(int level);

/// TR's node positions as a triangle mesh: each patch fanned from its first node (2n - 4
/// triangles), vertex i = node i.
TriangleMesh triangulatePatches(const TessellatedSphere& sphere, const Points& node_positions);

}  // namespace dk
