// The rejection counts equal a brute-force walk over every pair (each pair under the first
// check that rules it out), whatever the counting settles in bulk, and the empty-list cause
// names the check that removed the last pairs.
#include "core/grasp/pair_rejections.h"

#include <gtest/gtest.h>

#include "core/grasp/grasp_synthesis.h"
#include "tests/core/support/test_pipeline.h"
#include "tests/core/support/test_shapes.h"

namespace dk {
namespace {

PairRejections bruteForce(const GraspField& f, const QualityOptions& quality,
                          const SearchOptions& search) {
  PairRejections r;
  const int n = static_cast<int>(f.positions.rows());
  for (int p = 0; p < n; ++p)
    for (int q = p + 1; q < n; ++q) {
      const PairQuality pq = evaluatePair(f, p, q, quality);
      if (!f.eligible[p] || !f.eligible[q] || f.kernel[p] < 0 || f.kernel[q] < 0) {
        ++r.bridging;
      } else if (pq.features.sigma == 0.0) {
        ++r.sigma;
      } else if (pq.features.rho == 0.0) {
        ++r.rho;
      } else if (pq.features.tau == 0.0) {
        ++r.tau;
      } else if (pq.factors.lambda == 0.0) {
        ++r.lambda;
      } else if ((f.positions.row(p) - f.positions.row(q)).norm() > search.max_width) {
        ++r.width;
      } else if (pq.quality == 0.0) {
        ++r.underflow;
      } else {
        ++r.passed;
      }
    }
  return r;
}

void expectEqual(const PairRejections& a, const PairRejections& b, const std::string& what) {
  EXPECT_EQ(a.bridging, b.bridging) << what;
  EXPECT_EQ(a.sigma, b.sigma) << what;
  EXPECT_EQ(a.rho, b.rho) << what;
  EXPECT_EQ(a.tau, b.tau) << what;
  EXPECT_EQ(a.lambda, b.lambda) << what;
  EXPECT_EQ(a.width, b.width) << what;
  EXPECT_EQ(a.underflow, b.underflow) << what;
  EXPECT_EQ(a.passed, b.passed) << what;
}

TEST(PairRejections, EqualTheBruteForceWalkOnEveryOption) {
  for (const char* mesh : {"box_25mm.stl", "duck.obj", "ycb_006_mustard_bottle.obj"}) {
    const auto object = test::analyzeMesh(test::loadTestMesh(mesh), 3);
    const GraspField& f = object.grasps.field;
    const long long n = f.positions.rows();
    QualityOptions quality;
    SearchOptions search;
    for (int variant = 0; variant < 4; ++variant) {
      if (variant == 1) quality.strict_antipodal = true;
      if (variant == 2) search.max_width = 0.9;  // unit frame: some opposite pairs are wider
      if (variant == 3) quality.b = 100.0;       // exp(-b χ²) underflows on sharp features
      const std::string what = std::string(mesh) + " variant " + std::to_string(variant);
      const PairRejections counted = countPairRejections(f, quality, search);
      expectEqual(counted, bruteForce(f, quality, search), what);
      EXPECT_EQ(pairsCounted(counted), n * (n - 1) / 2) << what;
      // The node-level counts alone are the same and cost O(n).
      const PairRejections nodes_only = countPairRejections(f, quality, search, false);
      EXPECT_FALSE(nodes_only.pair_level);
      EXPECT_EQ(nodes_only.bridging, counted.bridging) << what;
      EXPECT_EQ(nodes_only.sigma, counted.sigma) << what;
      EXPECT_EQ(nodes_only.rho, counted.rho) << what;
      EXPECT_EQ(nodes_only.passed, 0) << what;
    }
  }
}

TEST(PairRejections, TheCauseIsTheCheckThatRemovedTheLastPairs) {
  PairRejections r;
  r.bridging = 10;
  EXPECT_NE(emptyListCause(r, true, false).find("no node can be a contact"), std::string::npos);
  r.sigma = 5;
  EXPECT_NE(emptyListCause(r, true, false).find("one kernel region"), std::string::npos);
  r.rho = 7;
  EXPECT_NE(emptyListCause(r, true, false)
                .find("rho = 0 (7 of 7 pairs): the kernel regions hold "
                      "no complete wave-front; try --rho surface"),
            std::string::npos);
  EXPECT_EQ(emptyListCause(r, false, false).find("try --rho surface"), std::string::npos);
  r.tau = 3;
  EXPECT_NE(emptyListCause(r, true, false).find("tau = 0 for 3 of 3"), std::string::npos);
  r.width = 2;
  EXPECT_NE(emptyListCause(r, true, false).find("wider than --max-opening (2 of 2)"),
            std::string::npos);
  r.passed = 4;
  EXPECT_NE(emptyListCause(r, true, true).find("finger boxes collide at every one of the 4"),
            std::string::npos);
}

}  // namespace
}  // namespace dk
