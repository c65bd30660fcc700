#include "core/grasp/pair_features.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "tests/core/support/test_pipeline.h"

namespace dk {
namespace {

// Two nodes on the x axis facing each other, as on a box's opposite faces.
GraspField twoNodes(const Eigen::Vector3d& p, const Eigen::Vector3d& np, const Eigen::Vector3d& q,
                    const Eigen::Vector3d& nq) {
  GraspField f;
  f.positions.resize(2, 3);
  f.positions << p.transpose(), q.transpose();
  f.normals.resize(2, 3);
  f.normals << np.normalized().transpose(), nq.normalized().transpose();
  f.kernel = {0, 1};
  f.cc2 = {0.1, -0.2};
  f.cc3 = {0.15, 0.05};
  f.rho = {0.3, 0.2};
  f.eligible = {1, 1};
  return f;
}

TEST(PairFeatures, AntipodalPairByHand) {
  const GraspField f = twoNodes({-0.5, 0.1, 0}, {-1, 0, 0}, {0.5, 0.1, 0}, {1, 0, 0});
  const QualityOptions o;
  const PairQuality r = evaluatePair(f, 0, 1, o);
  EXPECT_EQ(r.features.tau, 1.0);
  EXPECT_EQ(r.features.sigma, 1.0);
  EXPECT_NEAR(r.features.alpha, 0.0, 1e-12);
  EXPECT_NEAR(r.features.lambda, 0.1, 1e-12);  // the line y = 0.1 misses O by 0.1
  EXPECT_DOUBLE_EQ(r.features.chi, -0.2);      // largest magnitude, sign kept
  EXPECT_DOUBLE_EQ(r.features.rho, 0.2);
  EXPECT_NEAR(r.factors.alpha, 1.0, 1e-12);
  EXPECT_NEAR(r.factors.lambda, 0.99, 1e-12);
  EXPECT_NEAR(r.factors.chi, std::exp(-5.8 * 0.04), 1e-12);
  EXPECT_NEAR(r.factors.rho, 1 - std::exp(-4.1 * 0.2), 1e-12);
  EXPECT_NEAR(r.quality, 0.99 * std::exp(-5.8 * 0.04) * (1 - std::exp(-4.1 * 0.2)), 1e-12);
}

TEST(PairFeatures, TiltedPairByHand) {
  // Q's normal tilted by 30° in the xy plane: β = 30° <= 2θ = 53.1°, so τ = 1; α = 30°.
  const double t = std::numbers::pi / 6;
  const GraspField f =
      twoNodes({-0.5, 0, 0}, {-1, 0, 0}, {0.5, 0, 0}, {std::cos(t), std::sin(t), 0});
  QualityOptions o;
  PairQuality r = evaluatePair(f, 0, 1, o);
  EXPECT_EQ(r.features.tau, 1.0);
  EXPECT_NEAR(r.features.alpha, t, 1e-12);
  EXPECT_NEAR(r.factors.alpha, std::exp(-3.9 * t), 1e-12);
  // The strict antipodal test needs α <= θ = atan 0.5 = 26.6°: fails.
  o.strict_antipodal = true;
  r = evaluatePair(f, 0, 1, o);
  EXPECT_EQ(r.features.tau, 0.0);
  EXPECT_EQ(r.quality, 0.0);
  // Literal maximum of CC_2/CC_3: 0.15.
  o = {};
  o.chi_literal_max = true;
  EXPECT_DOUBLE_EQ(evaluatePair(f, 0, 1, o).features.chi, 0.15);
  o = {};
  o.lambda_exponential = true;
  EXPECT_NEAR(evaluatePair(f, 0, 1, o).factors.lambda, 1.0, 1e-12);
}

TEST(PairFeatures, SameNormalIsNoForceClosureAndSameKernelIsNoGrasp) {
  GraspField f = twoNodes({-0.5, 0, 0}, {1, 0, 0}, {0.5, 0, 0}, {1, 0, 0});
  EXPECT_EQ(evaluatePair(f, 0, 1, {}).features.tau, 0.0);  // β = π
  f = twoNodes({-0.5, 0, 0}, {-1, 0, 0}, {0.5, 0, 0}, {1, 0, 0});
  f.kernel = {3, 3};
  EXPECT_EQ(evaluatePair(f, 0, 1, {}).features.sigma, 0.0);
  f.kernel = {-1, 2};
  EXPECT_EQ(evaluatePair(f, 0, 1, {}).quality, 0.0);
  f.kernel = {0, 1};
  f.eligible = {1, 0};  // a bridging node is never a contact
  EXPECT_EQ(evaluatePair(f, 0, 1, {}).quality, 0.0);
}

TEST(PairFeatures, FactorsInUnitIntervalSymmetricAndBoundedOnARealModel) {
  const auto object = test::analyzeMesh(test::loadTestMesh("duck.obj"), 3);
  const GraspField& f = object.grasps.field;
  const int n = static_cast<int>(f.positions.rows());
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> pick(0, n - 1);
  for (const bool variant : {false, true}) {
    QualityOptions o;
    o.chi_literal_max = variant;
    o.lambda_exponential = variant;
    for (int trial = 0; trial < 20000; ++trial) {
      const int p = pick(rng), q = pick(rng);
      if (p == q) continue;
      const PairQuality a = evaluatePair(f, p, q, o), b = evaluatePair(f, q, p, o);
      for (double factor : {a.factors.tau, a.factors.sigma, a.factors.alpha, a.factors.lambda,
                            a.factors.chi, a.factors.rho}) {
        ASSERT_GE(factor, 0.0);
        ASSERT_LE(factor, 1.0);
      }
      ASSERT_NEAR(a.quality, b.quality, 1e-12) << "F must be symmetric in P and Q";
      ASSERT_LE(a.quality, std::min(nodeQualityBound(f, p, o), nodeQualityBound(f, q, o)) + 1e-12);
    }
  }
}

}  // namespace
}  // namespace dk
