#include "core/grasp/grasp_search.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/grasp/grasp_approach.h"
#include "core/grasp/grasp_synthesis.h"
#include "core/grasp/strongest_kernel_pairs.h"
#include "core/util/errors.h"
#include "tests/core/support/test_pipeline.h"
#include "tests/core/support/test_shapes.h"

namespace dk {
namespace {

void expectSameGrasps(const std::vector<Grasp>& fast, const std::vector<Grasp>& brute,
                      const std::string& what) {
  ASSERT_EQ(fast.size(), brute.size()) << what;
  for (size_t r = 0; r < fast.size(); ++r) {
    EXPECT_EQ(fast[r].p, brute[r].p) << what << " rank " << r;
    EXPECT_EQ(fast[r].q, brute[r].q) << what << " rank " << r;
    EXPECT_EQ(fast[r].quality.quality, brute[r].quality.quality) << what << " rank " << r;
  }
}

void expectSameSearch(const GraspField& field, const QualityOptions& quality, SearchOptions search,
                      const std::string& what, const PairFilter& filter = nullptr) {
  search.exhaustive = false;
  const SearchResult fast = searchGrasps(field, quality, search, filter);
  search.exhaustive = true;
  const SearchResult brute = searchGrasps(field, quality, search, filter);
  EXPECT_FALSE(fast.exhaustive);
  EXPECT_TRUE(brute.exhaustive);
  EXPECT_EQ(brute.pairs_evaluated, brute.pairs_total);
  EXPECT_LT(fast.pairs_evaluated, brute.pairs_evaluated) << what;
  expectSameGrasps(fast.top, brute.top, what + " strategy 1");
  ASSERT_EQ(fast.kernel_pairs.size(), brute.kernel_pairs.size()) << what;
  for (size_t k = 0; k < fast.kernel_pairs.size(); ++k) {
    EXPECT_EQ(fast.kernel_pairs[k].a, brute.kernel_pairs[k].a);
    EXPECT_EQ(fast.kernel_pairs[k].b, brute.kernel_pairs[k].b);
    expectSameGrasps(fast.kernel_pairs[k].grasps, brute.kernel_pairs[k].grasps,
                     what + " strategy 2, kernel pair " + std::to_string(k));
  }
}

struct MeshCase {
  const char* name;
  TriangleMesh (*make)();
};

TriangleMesh cube() { return test::makeCube(); }
TriangleMesh duck() { return test::loadTestMesh("duck.obj"); }
TriangleMesh bunny() { return test::loadTestMesh("bunny_npm.obj"); }
TriangleMesh mustard() { return test::loadTestMesh("ycb_006_mustard_bottle.obj"); }
TriangleMesh dodecahedron() { return test::loadTestMesh("dodecahedron.off"); }

class BruteForceEquality : public ::testing::TestWithParam<std::tuple<MeshCase, int>> {};

TEST_P(BruteForceEquality, BothStrategiesEqualTheBruteForce) {
  const auto [mesh, level] = GetParam();
  const auto object = test::analyzeMesh(mesh.make(), level);
  const GraspField& field = object.grasps.field;
  const std::string what = std::string(mesh.name) + " L" + std::to_string(level);
  SearchOptions search;
  expectSameSearch(field, {}, search, what);

  QualityOptions variant;
  variant.strict_antipodal = true;
  variant.chi_literal_max = true;
  variant.lambda_exponential = true;
  expectSameSearch(field, variant, search, what + " strict/literal/exp");

  search.top_k = 57;
  search.per_kernel_pair = 5;
  search.max_width = 1.2;
  // An arbitrary exact rule standing in for the gripper check.
  const PairFilter odd_sum = [](int p, int q) { return (p + q) % 2 == 1; };
  expectSameSearch(field, {}, search, what + " width+filter", odd_sum);

  SearchOptions capped;
  capped.kernel_pairs = 2;  // strategy 2 stops after the two strongest that hold a grasp
  expectSameSearch(field, {}, capped, what + " two kernel pairs");

  // The gripper check as the pipeline runs it: the panda on the object taken to be 0.1 m in
  // radius (10 unit lengths per metre), its opening as the width limit.
  ApproachOptions approach;
  approach.contact_tolerance = 0.25 * object.model.fit.quality.spacing_mean;
  approach.clearance_cap = 0.2;
  const ApproachSearch hand(*object.surface, builtinGripper("panda")->scaled(10.0), approach);
  long long rejected = 0;
  const PairFilter gripper = [&](int p, int q) {
    const bool found =
        hand.find(field.positions.row(p).transpose(), field.positions.row(q).transpose()).found();
    rejected += !found;
    return found;
  };
  SearchOptions with_gripper;
  with_gripper.max_width = 0.08 * 10.0;
  expectSameSearch(field, {}, with_gripper, what + " gripper", gripper);
  RecordProperty("gripper_rejections", std::to_string(rejected));
}

// The cap on strategy 2's list keeps exactly the strongest kernel pairs that hold a grasp (the
// order panel 11 and the ε stage read), each with the same grasps as without the cap.
TEST(GraspSearch, KernelPairCapKeepsTheStrongestThatHoldAGrasp) {
  const auto object = test::analyzeMesh(duck(), 3);
  const GraspField& field = object.grasps.field;
  SearchOptions all;
  all.kernel_pairs = 0;
  const SearchResult every = searchGrasps(field, {}, all);
  ASSERT_GT(every.kernel_pairs.size(), 6u);
  EXPECT_EQ(every.kernel_pairs_searched,
            static_cast<long long>(object.grasps.snr.kernels.size() *
                                   (object.grasps.snr.kernels.size() - 1) / 2));
  SearchOptions capped;
  capped.kernel_pairs = 5;
  const SearchResult five = searchGrasps(field, {}, capped);
  ASSERT_EQ(five.kernel_pairs.size(), 5u);
  EXPECT_LT(five.kernel_pairs_searched, every.kernel_pairs_searched);
  expectSameGrasps(five.top, every.top, "strategy 1 does not change");
  std::vector<std::pair<int, int>> expected;
  for (const KernelPairGrasps* kp :
       strongestKernelPairs(every.kernel_pairs, object.grasps.snr.kernels, 5))
    expected.emplace_back(kp->a, kp->b);
  std::sort(expected.begin(), expected.end());
  for (size_t k = 0; k < 5; ++k) {
    EXPECT_EQ(std::pair(five.kernel_pairs[k].a, five.kernel_pairs[k].b), expected[k]) << k;
    const auto same = std::find_if(every.kernel_pairs.begin(), every.kernel_pairs.end(),
                                   [&](const KernelPairGrasps& kp) {
                                     return kp.a == expected[k].first && kp.b == expected[k].second;
                                   });
    ASSERT_NE(same, every.kernel_pairs.end());
    expectSameGrasps(five.kernel_pairs[k].grasps, same->grasps, "kernel pair " + std::to_string(k));
  }
}

INSTANTIATE_TEST_SUITE_P(
    Meshes, BruteForceEquality,
    ::testing::Combine(::testing::Values(MeshCase{"cube", cube},
                                         MeshCase{"pyramid", test::makeSquarePyramid},
                                         MeshCase{"dodecahedron", dodecahedron},
                                         MeshCase{"duck", duck}, MeshCase{"bunny", bunny},
                                         MeshCase{"mustard", mustard}),
                       ::testing::Values(2, 3)),
    [](const auto& info) {
      return std::string(std::get<0>(info.param).name) + "_L" +
             std::to_string(std::get<1>(info.param));
    });

TEST(GraspSearch, BoxBestGraspJoinsOppositeFaceCentres) {
  // A box with three different side lengths: the best grasp crosses its two largest faces.
  Eigen::Matrix3d stretch = Eigen::Vector3d(1.0, 0.8, 0.6).asDiagonal();
  TriangleMesh box = test::makeCube();
  for (int i = 0; i < box.vertexCount(); ++i)
    box.vertices.row(i) = stretch * box.vertices.row(i).transpose();
  const auto object = test::analyzeMesh(box, 3);
  const auto& top = object.grasps.search.top;
  ASSERT_FALSE(top.empty());
  const Grasp& best = top.front();
  const PairFeatures& x = best.quality.features;
  EXPECT_LT(x.alpha, 0.05);
  EXPECT_LT(x.lambda, 0.1);
  EXPECT_GT(x.rho, 0.25);
  const Eigen::Vector3d p = object.grasps.field.positions.row(best.p);
  const Eigen::Vector3d q = object.grasps.field.positions.row(best.q);
  // Across z (the 0.6 sides: the two largest faces, 2 x 1.6), near the face centres.
  const double hz = 0.6 * object.normalization.scale;
  EXPECT_NEAR(std::abs(p.z()), hz, 1e-9);
  EXPECT_NEAR(std::abs(q.z()), hz, 1e-9);
  EXPECT_LT(p.head<2>().norm(), 0.1);
  EXPECT_LT(q.head<2>().norm(), 0.1);
  // The ranking is sorted and every listed grasp has F > 0.
  for (size_t r = 1; r < top.size(); ++r) EXPECT_TRUE(ranksBefore(top[r - 1], top[r]));
}

TEST(GraspSearch, PrunesAtLeastAHundredfoldAtLevelFour) {
  const auto object = test::analyzeMesh(duck(), 4);
  const SearchResult& s = object.grasps.search;
  EXPECT_EQ(s.pairs_total, 5120LL * 5119 / 2);
  EXPECT_GT(s.pairs_total, 100 * s.pairs_evaluated) << "evaluated " << s.pairs_evaluated;
}

}  // namespace
}  // namespace dk

namespace dk {
namespace {

// The engine names the field, never a flag (the command line maps fields to flags:
// tests/app/commands/cli_errors_test.cpp), and prints numbers as given.
TEST(GraspOptionsValidation, NamesTheFieldAndPrintsNumbersAsGiven) {
  GraspOptions o;
  o.search.top_k = -1;
  try {
    validate(o);
    FAIL() << "top_k -1 was accepted";
  } catch (const OptionError& e) {
    EXPECT_EQ(e.field(), "grasp.search.top_k");
    EXPECT_STREQ(e.what(), "grasp.search.top_k must be in [0, 100000], got -1");
  }
  o = {};
  o.quality.mu = 12.5;
  try {
    validate(o);
    FAIL() << "mu 12.5 was accepted";
  } catch (const OptionError& e) {
    EXPECT_EQ(e.field(), "grasp.quality.mu");
    EXPECT_EQ(e.problem(), "must be in [0, 10], got 12.5");
  }
}

}  // namespace
}  // namespace dk
