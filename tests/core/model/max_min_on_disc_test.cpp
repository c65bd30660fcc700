#include "core/model/max_min_on_disc.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace dk {
namespace {

// The best least value over a fine polar grid of the disc and its rim: a lower bound of the
// true maximum that maxMinOnDisc must reach.
double gridMaximum(const std::array<double, 3>& value, const std::array<Eigen::Vector2d, 3>& slope,
                   double radius) {
  double best = leastOf(value, slope, Eigen::Vector2d::Zero());
  constexpr int kRings = 200, kAngles = 720;
  for (int r = 1; r <= kRings; ++r)
    for (int a = 0; a < kAngles; ++a) {
      const double rho = radius * r / kRings, phi = 2.0 * M_PI * a / kAngles;
      best = std::max(best,
                      leastOf(value, slope, rho * Eigen::Vector2d(std::cos(phi), std::sin(phi))));
    }
  return best;
}

TEST(MaxMinOnDisc, ReachesTheBestOfAFineGridOnRandomProblems) {
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> radius(0.05, 2.0);
  int moved = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::array<double, 3> value;
    std::array<Eigen::Vector2d, 3> slope;
    for (int k = 0; k < 3; ++k) {
      value[k] = normal(rng);
      slope[k] = Eigen::Vector2d(normal(rng), normal(rng));
    }
    const double r = radius(rng);
    const Eigen::Vector2d p = maxMinOnDisc(value, slope, r);
    ASSERT_LE(p.norm(), r * (1.0 + 1e-9)) << "trial " << trial;
    const double grid = gridMaximum(value, slope, r);
    EXPECT_GE(leastOf(value, slope, p), grid - 1e-9) << "trial " << trial;
    moved += !p.isZero();
  }
  EXPECT_GT(moved, 250);  // the problems are not trivial: the origin is rarely the answer
}

TEST(MaxMinOnDisc, FindsTheInteriorPointWhereAllThreeAreEqual) {
  // Three planes sloping towards (1, 0), rotated by 120 degrees: the least of them peaks at
  // the centre of their equal point, here (0.1, 0.2), inside the disc.
  const Eigen::Vector2d centre(0.1, 0.2);
  std::array<double, 3> value;
  std::array<Eigen::Vector2d, 3> slope;
  for (int k = 0; k < 3; ++k) {
    const double phi = 2.0 * M_PI * k / 3.0;
    slope[k] = -Eigen::Vector2d(std::cos(phi), std::sin(phi));
    value[k] = -slope[k].dot(centre);
  }
  const Eigen::Vector2d p = maxMinOnDisc(value, slope, 1.0);
  EXPECT_NEAR((p - centre).norm(), 0.0, 1e-12);
}

TEST(MaxMinOnDisc, StaysAtTheOriginWhenNoMoveHelps) {
  // Two opposite slopes with equal values: any move lowers one of them.
  const std::array<double, 3> value = {0.5, 0.5, 3.0};
  const std::array<Eigen::Vector2d, 3> slope = {Eigen::Vector2d(1, 0), Eigen::Vector2d(-1, 0),
                                                Eigen::Vector2d(0, 0)};
  EXPECT_TRUE(maxMinOnDisc(value, slope, 1.0).isZero());
  EXPECT_TRUE(maxMinOnDisc({-1.0, 0.0, 0.0}, slope, 0.0).isZero());
}

TEST(MaxMinOnDisc, TakesTheWholeRadiusTowardsASingleBindingFunction) {
  const std::array<double, 3> value = {-1.0, 5.0, 5.0};
  const std::array<Eigen::Vector2d, 3> slope = {Eigen::Vector2d(0, 2), Eigen::Vector2d(1, 0),
                                                Eigen::Vector2d(-1, 0)};
  const Eigen::Vector2d p = maxMinOnDisc(value, slope, 0.5);
  EXPECT_NEAR(p.x(), 0.0, 1e-12);
  EXPECT_NEAR(p.y(), 0.5, 1e-12);
}

}  // namespace
}  // namespace dk
