// The point of a disc that maximises the least of three affine functions: the step of a node
// that lifts the worst of the three normals it makes (fold_repair.cpp's untangling), after
// the optimisation-based untangling of Freitag and Plassmann, in two dimensions.
#pragma once

#include <Eigen/Core>
#include <array>

namespace dk {

/// The point p with |p| <= radius that maximises min_k (value[k] + slope[k] . p); the origin
/// where no point does better (ties keep the earlier candidate, so the answer is
/// deterministic). The optimum of a max-min of affine functions over a disc lies at one of
/// a few candidates, and all are tried: each function's own maximiser on the circle, the
/// points of the disc on each line where two functions are equal (the line's ends on the
/// circle and its point nearest the origin), and the point where all three are equal.
Eigen::Vector2d maxMinOnDisc(const std::array<double, 3>& value,
                             const std::array<Eigen::Vector2d, 3>& slope, double radius);

/// min_k (value[k] + slope[k] . p).
double leastOf(const std::array<double, 3>& value, const std::array<Eigen::Vector2d, 3>& slope,
               const Eigen::Vector2d& p);

}  // namespace dk
