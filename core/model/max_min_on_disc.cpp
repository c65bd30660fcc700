#include "core/model/max_min_on_disc.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

namespace dk {

double leastOf(const std::array<double, 3>& value, const std::array<Eigen::Vector2d, 3>& slope,
               const Eigen::Vector2d& p) {
  double least = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) least = std::min(least, value[k] + slope[k].dot(p));
  return least;
}

Eigen::Vector2d maxMinOnDisc(const std::array<double, 3>& value,
                             const std::array<Eigen::Vector2d, 3>& slope, double radius) {
  Eigen::Vector2d best = Eigen::Vector2d::Zero();
  double best_value = leastOf(value, slope, best);
  if (!(radius > 0.0)) return best;
  auto consider = [&](const Eigen::Vector2d& p) {
    if (!p.allFinite() || p.norm() > radius * (1.0 + 1e-12)) return;
    const double v = leastOf(value, slope, p);
    if (v > best_value) {
      best_value = v;
      best = p;
    }
  };
  for (int k = 0; k < 3; ++k)
    if (slope[k].squaredNorm() > 0.0) consider(radius * slope[k].normalized());
  for (int j = 0; j < 3; ++j)
    for (int k = j + 1; k < 3; ++k) {
      // The line where functions j and k are equal: a . p = value[k] - value[j].
      const Eigen::Vector2d a = slope[j] - slope[k];
      const double a2 = a.squaredNorm();
      if (!(a2 > 0.0)) continue;
      const Eigen::Vector2d nearest = ((value[k] - value[j]) / a2) * a;
      const double reach = radius * radius - nearest.squaredNorm();
      if (reach < 0.0) continue;
      const Eigen::Vector2d along = Eigen::Vector2d(-a.y(), a.x()) * std::sqrt(reach / a2);
      consider(nearest);
      consider(nearest + along);
      consider(nearest - along);
    }
  Eigen::Matrix2d equal;
  equal.row(0) = (slope[0] - slope[1]).transpose();
  equal.row(1) = (slope[0] - slope[2]).transpose();
  if (std::abs(equal.determinant()) > 0.0)
    consider(equal.inverse() * Eigen::Vector2d(value[1] - value[0], value[2] - value[0]));
  return best;
}

}  // namespace dk
