#include "core/eval/quality_sweep.h"

#include <gtest/gtest.h>

#include "tests/core/support/test_pipeline.h"
#include "tests/core/support/test_shapes.h"

namespace dk {
namespace {

const std::vector<QualitySetting> kSettings = {
    {3.9, 5.8, 4.1}, {0.0, 0.0, 1.0}, {10.0, 0.5, 0.5}, {1.5, 10.0, 7.0}, {0.0, 3.0, 10.0}};

// Re-ranking the collected candidates gives what the planner's own search gives, bit for bit.
void expectSameAsSearch(const GraspField& field, const QualityOptions& base,
                        const SearchOptions& search, const std::string& what,
                        const PairFilter& filter = nullptr) {
  const SweepCandidates c = collectSweepCandidates(field, base, search, filter);
  ASSERT_GT(c.size(), 0) << what;
  for (const QualitySetting& s : kSettings) {
    QualityOptions q = base;
    q.a = s.a;
    q.b = s.b;
    q.c = s.c;
    const SearchResult r = searchGrasps(field, q, search, filter);
    const std::vector<int> ranked = rankCandidates(c, s, search.top_k);
    ASSERT_EQ(ranked.size(), r.top.size()) << what << " a=" << s.a << " b=" << s.b;
    for (size_t k = 0; k < ranked.size(); ++k) {
      EXPECT_EQ(c.pairs[ranked[k]].p, r.top[k].p) << what << " rank " << k;
      EXPECT_EQ(c.pairs[ranked[k]].q, r.top[k].q) << what << " rank " << k;
      EXPECT_EQ(candidateQuality(c, ranked[k], s), r.top[k].quality.quality) << what;
    }
  }
}

TEST(QualitySweep, ReRankingEqualsTheSearchOnACube) {
  const auto object = test::analyzeMesh(test::makeCube(), 3);
  SearchOptions search;
  expectSameAsSearch(object.grasps.field, {}, search, "cube");
  search.top_k = 200;  // deep into the ties of the cube's symmetric pairs
  expectSameAsSearch(object.grasps.field, {}, search, "cube top 200");
}

TEST(QualitySweep, ReRankingEqualsTheSearchOnTheDuckWithOptionsAndFilter) {
  const auto object = test::analyzeMesh(test::loadTestMesh("duck.obj"), 3);
  SearchOptions search;
  search.top_k = 37;
  expectSameAsSearch(object.grasps.field, {}, search, "duck");
  QualityOptions variant;
  variant.strict_antipodal = true;
  variant.chi_literal_max = true;
  variant.lambda_exponential = true;
  variant.mu = 0.8;
  search.max_width = 1.1;
  const PairFilter odd_sum = [](int p, int q) { return (p + q) % 2 == 1; };
  expectSameAsSearch(object.grasps.field, variant, search, "duck variant", odd_sum);
}

TEST(QualitySweep, CandidateQualityIsEvaluatePairBitForBit) {
  const auto object = test::analyzeMesh(test::loadTestMesh("duck.obj"), 3);
  const GraspField& field = object.grasps.field;
  const SweepCandidates c = collectSweepCandidates(field, {}, {});
  ASSERT_GT(c.size(), 1000);
  for (int i = 0; i < c.size(); i += 11)
    for (const QualitySetting& s : kSettings) {
      QualityOptions q;
      q.a = s.a;
      q.b = s.b;
      q.c = s.c;
      const PairQuality e = evaluatePair(field, c.pairs[i].p, c.pairs[i].q, q);
      ASSERT_EQ(candidateQuality(c, i, s), e.quality);
      ASSERT_GT(e.quality, 0.0);
    }
}

TEST(QualitySweep, GridCountsEqualOneSettingAtATime) {
  std::vector<SweepObject> objects;
  for (const char* name : {"duck.obj", "bunny_npm.obj"}) {
    const auto object = test::analyzeMesh(test::loadTestMesh(name), 2);
    SweepObject o;
    o.candidates = collectSweepCandidates(object.grasps.field, {}, {});
    // Arbitrary but fixed labels: what is tested is the counting, not the matching.
    for (int i = 0; i < o.candidates.size(); ++i)
      o.labels.push_back(static_cast<MatchLabel>((o.candidates.pairs[i].p * 7 + i) % 3));
    objects.push_back(std::move(o));
  }
  const QualityGrid grid{{0.0, 2.5, 9.0}, {0.0, 4.0}, {0.0, 1.0, 6.5, 10.0}};
  const int k = 13;
  const std::vector<PrecisionRecall> counts = sweepPrecisionRecall(objects, grid, k);
  ASSERT_EQ(static_cast<int>(counts.size()), grid.size());
  for (int s = 0; s < grid.size(); ++s) {
    PrecisionRecall expected;
    for (const SweepObject& o : objects)
      for (int i : rankCandidates(o.candidates, grid.setting(s), k)) expected.add(o.labels[i]);
    EXPECT_EQ(counts[s].tp, expected.tp) << "setting " << s;
    EXPECT_EQ(counts[s].fp, expected.fp) << "setting " << s;
    EXPECT_EQ(counts[s].fn, expected.fn) << "setting " << s;
    // c = 0 makes every F zero: the planner returns nothing.
    if (grid.setting(s).c == 0.0)
      EXPECT_EQ(counts[s].tp + counts[s].fp + counts[s].fn, 0);
    else
      EXPECT_EQ(counts[s].tp + counts[s].fp + counts[s].fn, 2 * k);
  }
}

}  // namespace
}  // namespace dk
