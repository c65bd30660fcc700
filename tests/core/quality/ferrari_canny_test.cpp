#include "core/quality/ferrari_canny.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "core/mesh/surface_samples.h"
#include "core/quality/pair_epsilon.h"
#include "core/util/errors.h"
#include "tests/core/support/test_pipeline.h"
#include "tests/core/support/test_shapes.h"

namespace dk {
namespace {

// ε of the antipodal face-centre grasp of a cube, in closed form.
//
// The issue asked for "λπr²μ". That is not the normalised L1 ε of any soft-finger model:
// with a pad pressed at pressure λ over a disc of radius r it is μ times the normal force,
// the pad's sliding friction, and it carries units of force, while ε (forces per unit total
// normal force, torques over R_max) is dimensionless. A uniform-pressure disc does give the
// soft finger's torsional limit, |τ_n| <= (2/3) μ r f_n, i.e. γ = 2μr / (3 R_max) in our
// model, and ε is indeed bounded by that torsion: ε <= γ. The exact value is derived here.
//
// Model (core/quality/ferrari_canny.h): per contact, for a unit normal force, the m cone edges
// (n + μ e_j, c × (n + μ e_j) / R) and the torsional wrenches (n, c × n / R ± γ n); ε is the
// smallest h(u) over unit directions u, h the support function of the hull of all of them.
// Cube of half-side s centred at O, fingers at (±s, 0, 0), R = R_max = s√3; write
// κ = s / R (so 1/κ² = 3) and u = (u1, x, v1, v_t) with x = (u_y, u_z) the tangential force
// part, v1 the torque about the x axis and v_t the other two torque components. With
// y = κ (v_z, -v_y), p = x + y, q = x - y and σ the support function of the polygon of the m
// unit edge directions, the two fingers' supports are
//   h_1(u) = -u1 + max(μ σ(p), γ |v1|),   h_2(u) = u1 + max(μ σ(q), γ |v1|),
// and h = max(h_1, h_2). ε = 1 / max{|u| : h(u) <= 1} (the polar's farthest vertex). Under
// h <= 1: γ|v1| <= 1 - |u1|, p ∈ (1 + u1)/μ · P, q ∈ (1 - u1)/μ · P, P the polygon
// {z : σ(z) <= 1} (inradius 1, circumradius 1/cos(π/m)). |u|² = u1² + v1² + |x|² + |y|²/κ² and
// |x|² + 3|y|² = |p|² + |q|² - p·q, maximised (a convex function) with p and q at opposite
// vertices of their polygons (m even): (3 + u1²) / (μ² cos²(π/m)). So
//   max |u|² = max over u1 in [-1, 1] of  u1² + (1 - |u1|)²/γ² + (3 + u1²)/(μ² cos²(π/m)),
// convex in |u1|, so attained at u1 = 0 or |u1| = 1:
//   ε = min( 1 / sqrt(1/γ² + 3/C²),  1 / sqrt(1 + 4/C²) ),   C = μ cos(π/m).
// The first (the torsion-limited value, ε -> γ as γ -> 0) holds for γ <= C / sqrt(1 + C²).
double cubeEpsilon(double mu, double gamma, int m) {
  const double c2 = std::pow(mu * std::cos(std::numbers::pi / m), 2);
  const double torsion = gamma > 0 ? 1.0 / std::sqrt(1.0 / (gamma * gamma) + 3.0 / c2) : 0.0;
  return std::min(torsion, 1.0 / std::sqrt(1.0 + 4.0 / c2));
}

double cubeGraspEpsilon(const TriangleMesh& cube, const Eigen::Vector3d& p,
                        const Eigen::Vector3d& q, const Eigen::Vector3d& centre,
                        const EpsilonOptions& o) {
  const SurfaceQuery surface(cube);
  return pairEpsilon(surface, wrenchFrame(cube, centre), p, q, o);
}

TEST(FerrariCanny, CubeFaceCentresMatchTheClosedForm) {
  struct Case {
    double mu, gamma;
    int m;
  };
  // The torsion-limited branch, a friction-limited one (γ = 1 > C/sqrt(1+C²)) and other m.
  for (const Case c : {Case{0.5, 0.05, 8}, Case{0.3, 0.02, 8}, Case{0.5, 0.05, 4},
                       Case{1.0, 0.2, 6}, Case{0.5, 1.0, 8}, Case{0.8, 0.1, 16}}) {
    EpsilonOptions o;
    o.mu = c.mu;
    o.torsion = c.gamma;
    o.cone_edges = c.m;
    const double expected = cubeEpsilon(c.mu, c.gamma, c.m);
    const double eps = cubeGraspEpsilon(test::makeCube(1.0), {1, 0, 0}, {-1, 0, 0}, {0, 0, 0}, o);
    EXPECT_NEAR(eps, expected, 1e-6 * expected) << c.mu << " " << c.gamma << " " << c.m;
    EXPECT_LE(eps, c.gamma * (1 + 1e-12));  // torsion bounds ε
  }
}

TEST(FerrariCanny, CubeIsFreeOfSizeAndPose) {
  // Rotated, moved and scaled by 37: the fingers at the rotated face centres, found from
  // points 0.2 s off the surface (the nearest surface point is the face centre).
  EpsilonOptions o;
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(5, -2, 11);
  const double s = 37.0;
  const TriangleMesh cube = test::transformed(test::makeCube(1.0), r, t, s);
  const Eigen::Vector3d p = s * r * Eigen::Vector3d(1.2, 0, 0) + t;
  const Eigen::Vector3d q = s * r * Eigen::Vector3d(-1.2, 0, 0) + t;
  const double expected = cubeEpsilon(o.mu, o.torsion, o.cone_edges);
  EXPECT_NEAR(cubeGraspEpsilon(cube, p, q, t, o), expected, 1e-6 * expected);
}

TEST(FerrariCanny, HardFingersGiveZero) {
  // Without torsion no pair of contacts resists a moment about the line joining them: the
  // wrenches span a hyperplane and ε = 0, however antipodal the pair.
  EpsilonOptions o;
  o.torsion = 0.0;
  EXPECT_EQ(cubeGraspEpsilon(test::makeCube(1.0), {1, 0, 0}, {-1, 0, 0}, {0, 0, 0}, o), 0.0);
  EXPECT_EQ(cubeGraspEpsilon(test::makeCube(1.0), {1, 0.3, 0.2}, {-1, 0.1, -0.4}, {0, 0, 0}, o),
            0.0);
  // A third hard finger breaks the degeneracy: three contacts can be in force closure.
  const std::vector<Contact> three = {
      {{1, 0, 0}, {1, 0, 0}}, {{-1, 0.5, 0}, {-1, 0, 0}}, {{-1, -0.5, 0}, {-1, 0, 0}}};
  EXPECT_GT(ferrariCannyEpsilon(three, Eigen::Vector3d::Zero(), std::sqrt(3.0), o), 0.0);
}

TEST(FerrariCanny, ThinHullsScaleWithTorsion) {
  // As γ -> 0 the hull flattens onto the hard-finger hyperplane and ε -> c γ: the ratio must
  // settle (to second order in γ) however thin the hull, with no precision failure.
  const std::vector<Contact> contacts = {{{1, 0, 0}, {1, 0, 0}}, {{-1, 0.3, 0}, {-1, 0, 0}}};
  EpsilonOptions o;
  o.torsion = 1e-6;
  const double ratio = ferrariCannyEpsilon(contacts, Eigen::Vector3d::Zero(), 2.0, o) / 1e-6;
  EXPECT_GT(ratio, 0.1);
  for (const double gamma : {1e-5, 1e-7, 1e-9, 1e-11}) {
    o.torsion = gamma;
    const double eps = ferrariCannyEpsilon(contacts, Eigen::Vector3d::Zero(), 2.0, o);
    EXPECT_NEAR(eps / gamma, ratio, 1e-4 * ratio) << gamma;
  }
}

TEST(FerrariCanny, DegenerateInputsGiveZeroSilently) {
  const EpsilonOptions o;
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  // One contact: every wrench has unit normal force, an affine hyperplane off the origin that
  // Qhull rejects as flat (its error must not reach the terminal).
  EXPECT_EQ(ferrariCannyEpsilon({{{1, 0, 0}, {1, 0, 0}}}, Eigen::Vector3d::Zero(), 1.0, o), 0.0);
  // Two fingers at the same point, two fingers pushing the same way, NaN, too few wrenches.
  EXPECT_EQ(ferrariCannyEpsilon({{{1, 0, 0}, {1, 0, 0}}, {{1, 0, 0}, {1, 0, 0}}},
                                Eigen::Vector3d::Zero(), 1.0, o),
            0.0);
  EXPECT_EQ(ferrariCannyEpsilon({{{1, 0, 0}, {1, 0, 0}}, {{-1, 0, 0}, {1, 0, 0}}},
                                Eigen::Vector3d::Zero(), 1.0, o),
            0.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(ferrariCannyEpsilon({{{1, nan, 0}, {1, 0, 0}}, {{-1, 0, 0}, {-1, 0, 0}}},
                                Eigen::Vector3d::Zero(), 1.0, o),
            0.0);
  EXPECT_EQ(hullEpsilon(Wrenches::Identity(6, 6)), 0.0);
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

// Signed slack of direction d inside the polyhedral cone of `edges` (counter-clockwise about
// the cone's axis): the smallest sine of the angle from d to a face plane, > 0 inside.
double coneSlack(const Eigen::Matrix<double, 3, Eigen::Dynamic>& edges, const Eigen::Vector3d& d) {
  double slack = 1.0;
  for (int j = 0; j < edges.cols(); ++j) {
    const Eigen::Vector3d face = edges.col(j).cross(edges.col((j + 1) % edges.cols()));
    slack = std::min(slack, face.normalized().dot(d));
  }
  return slack;
}

TEST(FerrariCanny, PositiveExactlyForAntipodalPairs) {
  // Two soft fingers are in force closure iff the segment PQ lies strictly inside both
  // (linearised) friction cones (Nguyen 1988; the torsion then resists moments about PQ).
  // 10k pairs on an irregular closed surface: half uniform, half near-antipodal so that both
  // answers are common. Pairs within 1e-6 (sine of the angle) of a cone face are ambiguous
  // in floating point and are skipped; they are counted and must be rare.
  const TriangleMesh mesh = test::loadTestMesh("blobby_shuffled_orientation.off");
  const SurfaceQuery surface(mesh);
  const SurfaceSamples samples = sampleSurface(mesh, 10000, 7u);
  const Eigen::Vector3d centroid = mesh.vertices.colwise().mean();
  const WrenchFrame frame = wrenchFrame(mesh, centroid);
  const EpsilonOptions o;
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> pick(0, samples.points.rows() - 1);
  std::normal_distribution<double> gauss(0.0, 1.0);
  int closure = 0, skipped = 0, disagree = 0, evaluated = 0;
  double seconds = 0;
  for (int i = 0; i < 10000; ++i) {
    const Eigen::Vector3d p = samples.points.row(i);
    Eigen::Vector3d q = samples.points.row(pick(rng));
    if (i % 2 == 1) {
      // Shoot from p into the object within ~0.35 rad of the inward normal.
      const Eigen::Vector3d in = -samples.normals.row(i).transpose();
      const Eigen::Vector3d jitter(gauss(rng), gauss(rng), gauss(rng));
      const RayHit hit = surface.castRay(p, in + 0.2 * jitter, 1e-6);
      if (hit.hit) q = hit.point;
    }
    const Contact cp = surfaceContact(surface, p, q), cq = surfaceContact(surface, q, p);
    const Eigen::Vector3d d = (cq.point - cp.point).normalized();
    if (!((cq.point - cp.point).norm() > 1e-9)) {
      ++skipped;
      continue;
    }
    const double slack = std::min(coneSlack(frictionConeEdges(-cp.normal, o), d),
                                  coneSlack(frictionConeEdges(-cq.normal, o), -d));
    if (std::abs(slack) < 1e-6) {
      ++skipped;
      continue;
    }
    const auto start = std::chrono::steady_clock::now();
    const double eps = ferrariCannyEpsilon({cp, cq}, frame.reference, frame.r_max, o);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ++evaluated;
    closure += slack > 0;
    if (eps > 0 && i % 10 == 0) {
      // No direction has a smaller support than ε (the ball fits): max_k u·w_k >= ε.
      const Wrenches w = contactWrenches({cp, cq}, frame.reference, frame.r_max, o);
      for (int k = 0; k < 100; ++k) {
        Eigen::Matrix<double, 6, 1> u;
        for (int c = 0; c < 6; ++c) u(c) = gauss(rng);
        ASSERT_GE((u.normalized().transpose() * w).maxCoeff(), eps * (1 - 1e-9)) << i;
      }
    }
    if ((eps > 0) != (slack > 0)) {
      ++disagree;
      ADD_FAILURE() << "pair " << i << ": slack " << slack << ", eps " << eps;
      if (disagree > 5) break;
    }
  }
  std::printf("%d pairs, %d in force closure, %d skipped, %.3f ms per epsilon\n", evaluated,
              closure, skipped, 1e3 * seconds / evaluated);
  EXPECT_EQ(disagree, 0);
  EXPECT_LT(skipped, 20);
  EXPECT_GT(closure, 1000);  // both answers are well represented
  EXPECT_LT(closure, 9000);
}

TEST(FerrariCanny, RejectsBadOptions) {
  EpsilonOptions o;
  o.mu = -0.1;
  EXPECT_THROW(validate(o), OptionError);
  o = {};
  o.torsion = std::numeric_limits<double>::infinity();
  EXPECT_THROW(validate(o), OptionError);
  o = {};
  o.cone_edges = 2;
  EXPECT_THROW(validate(o), OptionError);
  EXPECT_NO_THROW(validate(EpsilonOptions{}));
}

}  // namespace
}  // namespace dk
