#include "core/model/node_normals.h"

namespace dk {

Points nodeNormals(const NodeNeighbors& neighbors, const Points& node_positions) {
  const int n = static_cast<int>(node_positions.rows());
  Points normals(n, 3);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d a = node_positions.row(neighbors(i, 0));
    const Eigen::Vector3d b = node_positions.row(neighbors(i, 1));
    const Eigen::Vector3d c = node_positions.row(neighbors(i, 2));
    const Eigen::Vector3d cross = (b - a).cross(c - a);
    const double len = cross.norm();
    normals.row(i) = len > 0.0 ? Eigen::Vector3d(cross / len) : Eigen::Vector3d::Zero();
  }
  return normals;
}

}  // namespace dk
