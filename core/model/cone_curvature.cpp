#include "core/model/cone_curvature.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace dk {

Eigen::MatrixXd coneCurvature(const WaveFronts& wave_fronts, const Points& node_positions,
                              const Points& node_normals, int max_order) {
  if (max_order > wave_fronts.maxOrder())
    throw std::invalid_argument("cone curvature order exceeds the computed wave-fronts");
  const int n = static_cast<int>(node_positions.rows());
  Eigen::MatrixXd cc = Eigen::MatrixXd::Zero(n, max_order);
  constexpr double kHalfPi = std::numbers::pi / 2.0;
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p = node_positions.row(i);
    const Eigen::Vector3d normal = node_normals.row(i);
    for (int j = 1; j <= max_order; ++j) {
      const auto layer = wave_fronts.layer(i, j);
      if (layer.empty()) break;
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      for (int m : layer) centroid += node_positions.row(m).transpose();
      centroid /= static_cast<double>(layer.size());
      const Eigen::Vector3d axis = centroid - p;  // the cone's axis, a = C_j - N
      // |a| ≈ 0: the wave-front is centred on the node, a flat cone.
      double scale = 0.0;
      for (int m : layer) scale = std::max(scale, (node_positions.row(m).transpose() - p).norm());
      if (axis.norm() <= 1e-12 * std::max(scale, 1e-300)) continue;
      double gamma = 0.0;
      for (int m : layer) {
        const Eigen::Vector3d v = node_positions.row(m).transpose() - p;
        gamma += std::atan2(axis.cross(v).norm(), axis.dot(v));
      }
      gamma = std::clamp(gamma / static_cast<double>(layer.size()), 0.0, kHalfPi);
      // Inside a flat face a lies in the tangent plane and a·n is rounding noise: flat, CC = 0.
      const double side = axis.dot(normal);
      const double flat = 1e-9 * scale;
      const double sign = side < -flat ? 1.0 : (side > flat ? -1.0 : 0.0);
      cc(i, j - 1) = sign * (kHalfPi - gamma);
    }
  }
  return cc;
}

}  // namespace dk
