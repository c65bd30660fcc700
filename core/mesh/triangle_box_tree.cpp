#include "core/mesh/triangle_box_tree.h"

#include <algorithm>

namespace dk {

TriangleBoxTree::TriangleBoxTree(const TriangleMesh& mesh, int leaf_size) : mesh_(mesh) {
  const int n = mesh.triangleCount();
  centroid_.resize(static_cast<size_t>(n));
  order_.resize(static_cast<size_t>(n));
  for (int t = 0; t < n; ++t) {
    centroid_[t] =
        (mesh.vertices.row(mesh.triangles(t, 0)) + mesh.vertices.row(mesh.triangles(t, 1)) +
         mesh.vertices.row(mesh.triangles(t, 2)))
            .transpose() /
        3.0;
    order_[t] = t;
  }
  if (n > 0) build(0, n, std::max(1, leaf_size));
}

int TriangleBoxTree::build(int begin, int end, int leaf_size) {
  Node node;
  node.begin = begin;
  node.end = end;
  node.lo = Eigen::Vector3d::Constant(1e300);
  node.hi = -node.lo;
  Eigen::Vector3d c_lo = node.lo, c_hi = node.hi;
  for (int i = begin; i < end; ++i) {
    const int t = order_[i];
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d v = mesh_.vertices.row(mesh_.triangles(t, k));
      node.lo = node.lo.cwiseMin(v);
      node.hi = node.hi.cwiseMax(v);
    }
    c_lo = c_lo.cwiseMin(centroid_[t]);
    c_hi = c_hi.cwiseMax(centroid_[t]);
  }
  const int index = static_cast<int>(nodes_.size());
  nodes_.push_back(node);
  if (end - begin <= leaf_size) return index;
  int axis = 0;
  (c_hi - c_lo).maxCoeff(&axis);
  const int mid = begin + (end - begin) / 2;
  std::nth_element(
      order_.begin() + begin, order_.begin() + mid, order_.begin() + end, [&](int a, int b) {
        return centroid_[a][axis] != centroid_[b][axis] ? centroid_[a][axis] < centroid_[b][axis]
                                                        : a < b;
      });
  const int left = build(begin, mid, leaf_size);
  const int right = build(mid, end, leaf_size);
  nodes_[index].left = left;
  nodes_[index].right = right;
  return index;
}

void TriangleBoxTree::query(const AxisBox& box, const Eigen::Matrix3d& R,
                            const Eigen::Vector3d& translation, std::vector<int>& out) const {
  if (nodes_.empty()) return;
  const Eigen::Vector3d half_b = 0.5 * (box.hi - box.lo);
  const Eigen::Vector3d centre_b = R * box.centre() + translation;
  const Eigen::Matrix3d absR = R.cwiseAbs();
  // The box's extent along the mesh axes (its world AABB's half sizes).
  const Eigen::Vector3d reach_b = absR * half_b;
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    const Eigen::Vector3d half_n = 0.5 * (node.hi - node.lo);
    const Eigen::Vector3d d = centre_b - 0.5 * (node.lo + node.hi);
    // Separating axes: the node's three faces, then the box's three (exact for the faces; the
    // nine edge axes are left out, so a few separated nodes are still visited).
    if ((d.cwiseAbs() - half_n - reach_b).maxCoeff() > 0.0) continue;
    if (((R.transpose() * d).cwiseAbs() - half_b - absR.transpose() * half_n).maxCoeff() > 0.0)
      continue;
    if (node.left < 0) {
      out.insert(out.end(), order_.begin() + node.begin, order_.begin() + node.end);
    } else if (top + 2 <= 128) {
      stack[top++] = node.left;
      stack[top++] = node.right;
    } else {  // deeper than any median-split tree of 2^64 triangles: report the whole node
      out.insert(out.end(), order_.begin() + node.begin, order_.begin() + node.end);
    }
  }
}

}  // namespace dk
