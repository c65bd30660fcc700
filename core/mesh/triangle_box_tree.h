// A bounding-box tree over a mesh's triangles for oriented-box queries: which triangles may
// meet a box posed anywhere (the gripper's fingers and palm). Embree answers rays and spheres;
// a long thin box needs its own culling.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/mesh/box_triangle.h"
#include "core/mesh/triangle_mesh.h"

namespace dk {

/// An immutable AABB tree over the triangles of one mesh (built by median splits). Queries are
/// thread-safe.
class TriangleBoxTree {
 public:
  /// Builds the tree over `mesh` (kept by reference: it must outlive the tree).
  explicit TriangleBoxTree(const TriangleMesh& mesh, int leaf_size = 8);

  /// Appends to `out` the triangles of every leaf whose bounds may overlap `box` (given in a
  /// frame G placed by `rotation` and `translation`: p_mesh = rotation p_G + translation): a
  /// superset of the triangles that do, in no particular order.
  void query(const AxisBox& box, const Eigen::Matrix3d& rotation,
             const Eigen::Vector3d& translation, std::vector<int>& out) const;

 private:
  struct Node {
    Eigen::Vector3d lo, hi;
    int begin = 0, end = 0;     // range in order_
    int left = -1, right = -1;  // children; -1 for a leaf
  };
  int build(int begin, int end, int leaf_size);

  const TriangleMesh& mesh_;
  std::vector<Eigen::Vector3d> centroid_;
  std::vector<int> order_;
  std::vector<Node> nodes_;
};

}  // namespace dk
