#include "core/kernels/direction_kernels.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>
#include <random>

#include "tests/core/support/test_pipeline.h"
#include "tests/core/support/test_shapes.h"

namespace dk {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

std::vector<double> significantAmplitudes(const SimplifiedNormalRepresentation& snr) {
  std::vector<double> a;
  for (const auto& k : snr.kernels)
    if (k.amplitude_percent >= 2.0) a.push_back(k.amplitude_percent);
  std::sort(a.rbegin(), a.rend());
  return a;
}

TEST(DirectionKernels, VotesSumToNAndRegionsPartitionTheVoters) {
  const auto cube = test::analyzeMesh(test::makeCube(), 3);
  const auto& snr = cube.grasps.snr;
  int total = 0;
  for (int g : snr.votes) total += g;
  EXPECT_EQ(total, 1280);
  int in_regions = 0;
  for (const auto& k : snr.kernels) {
    in_regions += static_cast<int>(k.region.size());
    EXPECT_EQ(static_cast<int>(k.region.size()), k.votes) << "region = the nodes that voted";
    for (int s : k.ti_nodes) EXPECT_GT(snr.votes[s], 0);
  }
  int labelled = 0;
  for (int k : snr.node_kernel) labelled += k >= 0;
  EXPECT_EQ(in_regions, labelled);
}

TEST(DirectionKernels, CubeHasSixEqualKernelsAtRightAngles) {
  const auto cube = test::analyzeMesh(test::makeCube(), 3);
  const auto& snr = cube.grasps.snr;
  EXPECT_EQ(test::kernelsAbove(snr, 2.0), 6);
  const auto amplitudes = significantAmplitudes(snr);
  ASSERT_EQ(amplitudes.size(), 6u);
  EXPECT_LT(amplitudes.front() - amplitudes.back(), 1.5);
  for (size_t a = 0; a < 6; ++a)
    for (size_t b = a + 1; b < 6; ++b) {
      for (bool refined : {false, true}) {
        const auto& ka = snr.kernels[a];
        const auto& kb = snr.kernels[b];
        const double angle = angleBetween(refined ? ka.normal_refined : ka.normal,
                                          refined ? kb.normal_refined : kb.normal);
        const double off =
            std::min(std::abs(angle - 90 * kDegree), std::abs(angle - 180 * kDegree));
        // Eq. 4 averages TI directions, so it is quantised to TI's cells (5.7° at L = 3) and
        // pulled by the edge nodes' votes; the refined normal is not.
        const double cell = std::sqrt(4.0 * std::numbers::pi / 1280);
        EXPECT_LT(off, refined ? 5 * kDegree : 2 * cell)
            << "kernels " << a << ", " << b << (refined ? " refined" : " eq. 4");
      }
    }
  // The refined normal is not limited by TI's resolution.
  for (size_t a = 0; a < 6; ++a) {
    const Eigen::Vector3d n = snr.kernels[a].normal_refined;
    EXPECT_GT(n.cwiseAbs().maxCoeff(), std::cos(0.5 * kDegree));
  }
}

struct PolyhedronCase {
  const char* name;
  TriangleMesh (*make)();
  int kernels;
};

TriangleMesh dodecahedron() { return test::loadTestMesh("dodecahedron.off"); }
TriangleMesh toyWedge() { return test::loadTestMesh("toy_wedge_block_dupface.obj"); }
TriangleMesh cube() { return test::makeCube(); }

class Polyhedron : public ::testing::TestWithParam<PolyhedronCase> {};

TEST_P(Polyhedron, HasOneSignificantKernelPerFace) {
  const auto& c = GetParam();
  const auto object = test::analyzeMesh(c.make(), 3);
  EXPECT_EQ(test::kernelsAbove(object.grasps.snr, 2.0), c.kernels) << c.name;
}

INSTANTIATE_TEST_SUITE_P(Faces, Polyhedron,
                         ::testing::Values(PolyhedronCase{"cube", cube, 6},
                                           PolyhedronCase{"tetrahedron", test::makeTetrahedron, 4},
                                           PolyhedronCase{"pyramid", test::makeSquarePyramid, 5},
                                           PolyhedronCase{"dodecahedron", dodecahedron, 12},
                                           PolyhedronCase{"wedge", test::makeWedge, 5},
                                           PolyhedronCase{"toy_wedge", toyWedge, 5}),
                         [](const auto& info) { return std::string(info.param.name); });

Eigen::Matrix3d randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> gauss;
  const Eigen::Quaterniond q(gauss(rng), gauss(rng), gauss(rng), gauss(rng));
  return q.normalized().toRotationMatrix();
}

// The key property (paper §2.2): kernels do not change under rotation, translation and uniform
// scale. Polyhedra: identical count and amplitudes within 1.5 points.
TEST_P(Polyhedron, KernelsAreInvariantUnderSimilarities) {
  const auto& c = GetParam();
  const TriangleMesh base = c.make();
  const auto reference = significantAmplitudes(test::analyzeMesh(base, 3).grasps.snr);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> offset(-100, 100), scale(0.01, 50);
  for (int trial = 0; trial < 3; ++trial) {
    const TriangleMesh moved = test::transformed(
        base, randomRotation(rng), {offset(rng), offset(rng), offset(rng)}, scale(rng));
    const auto amplitudes = significantAmplitudes(test::analyzeMesh(moved, 3).grasps.snr);
    ASSERT_EQ(amplitudes.size(), reference.size()) << c.name << " trial " << trial;
    for (size_t k = 0; k < amplitudes.size(); ++k)
      EXPECT_NEAR(amplitudes[k], reference[k], 1.5) << c.name << " trial " << trial;
  }
}

// A box with three different sides has one best grasp (across its largest faces, through the
// centre): under any similarity it lands in the same place, within one wave-front.
TEST(DirectionKernels, BoxBestGraspIsInvariantWithinOneWaveFront) {
  TriangleMesh box = test::makeCube();
  const Eigen::Vector3d sides(1.0, 0.8, 0.6);
  for (int i = 0; i < box.vertexCount(); ++i)
    box.vertices.row(i) = sides.cwiseProduct(box.vertices.row(i).transpose());
  const auto base = test::analyzeMesh(box, 3);
  ASSERT_FALSE(base.grasps.search.top.empty());
  auto contact = [](const test::TestObject& o, int node) {
    return o.normalization.toInput(o.grasps.field.positions.row(node).transpose());
  };
  // The place is the pair of face centres. Measured from it rather than from the unmoved
  // box's own best pair, which a symmetric fit can leave among mirror-image near-ties a whole
  // spacing from the centre (the hexagon around a patch centred on the face).
  const Eigen::Vector3d p0(0, 0, sides.z()), q0(0, 0, -sides.z());
  const double wave_front = 1.5 * base.model.fit.quality.spacing_mean / base.normalization.scale;
  auto miss = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
    return std::min(std::max((p - p0).norm(), (q - q0).norm()),
                    std::max((p - q0).norm(), (q - p0).norm()));
  };
  const Grasp& g0 = base.grasps.search.top.front();
  EXPECT_LT(miss(contact(base, g0.p), contact(base, g0.q)), wave_front) << "unmoved";
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> offset(-10, 10), scale(0.1, 10);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::Matrix3d r = randomRotation(rng);
    const Eigen::Vector3d t(offset(rng), offset(rng), offset(rng));
    const double s = scale(rng);
    const auto moved = test::analyzeMesh(test::transformed(box, r, t, s), 3);
    ASSERT_FALSE(moved.grasps.search.top.empty());
    const Grasp& g = moved.grasps.search.top.front();
    const Eigen::Vector3d p = r.transpose() * (contact(moved, g.p) - t) / s;
    const Eigen::Vector3d q = r.transpose() * (contact(moved, g.q) - t) / s;
    EXPECT_LT(miss(p, q), wave_front) << "trial " << trial;
  }
}

}  // namespace
}  // namespace dk
