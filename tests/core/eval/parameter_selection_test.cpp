#include "core/eval/parameter_selection.h"

#include <gtest/gtest.h>

#include <cmath>

namespace dk {
namespace {

// An object with two candidates and top K = 1: X (a true positive) and Y (a false positive).
// Each object trades one of Fα, Fχ, Fρ against Fλ (which a, b, c do not touch), so X ranks
// first exactly on one side of a threshold of one parameter.
SweepObject twoCandidates(double alpha_x, double alpha_y, double chi_x, double chi_y, double rho_x,
                          double rho_y, double flambda_x, double flambda_y) {
  SweepObject o;
  o.candidates.pairs = {{0, 1}, {2, 3}};
  o.candidates.alpha = {alpha_x, alpha_y};
  o.candidates.chi = {chi_x, chi_y};
  o.candidates.rho = {rho_x, rho_y};
  o.candidates.f_lambda = {flambda_x, flambda_y};
  o.labels = {MatchLabel::kTruePositive, MatchLabel::kFalsePositive};
  return o;
}

// (1 - e^{-0.1 c}) / (1 - e^{-0.5 c}): rises with c.
double rhoRatio(double c) { return (1 - std::exp(-0.1 * c)) / (1 - std::exp(-0.5 * c)); }

// Six objects whose true positives all rank first only at a = 4, b = 6, c = 8 on the 0.5 grid:
// a in (3.75, 4.25), b in (5.75, 6.25), c in (7.75, 8.25).
std::vector<SweepObject> constructedDataset() {
  return {
      // X wins iff 0.5 a > 1.875: a > 3.75.
      twoCandidates(0.1, 0.6, 0, 0, 1, 1, std::exp(-0.5 * 3.75), 1.0),
      // X wins iff a < 4.25.
      twoCandidates(0.6, 0.1, 0, 0, 1, 1, 1.0, std::exp(-0.5 * 4.25)),
      // X wins iff 0.35 b > 0.35 * 5.75: b > 5.75.
      twoCandidates(0.2, 0.2, 0.1, 0.6, 1, 1, std::exp(-0.35 * 5.75), 1.0),
      // X wins iff b < 6.25.
      twoCandidates(0.2, 0.2, 0.6, 0.1, 1, 1, 1.0, std::exp(-0.35 * 6.25)),
      // X wins iff rhoRatio(c) > rhoRatio(7.75): c > 7.75.
      twoCandidates(0.2, 0.2, 0, 0, 0.1, 0.5, 1.0, rhoRatio(7.75)),
      // X wins iff c < 8.25.
      twoCandidates(0.2, 0.2, 0, 0, 0.5, 0.1, rhoRatio(8.25), 1.0),
  };
}

void expectBestIsTheKnownOptimum(const ParameterSelection& s) {
  EXPECT_DOUBLE_EQ(s.best.setting.a, 4.0);
  EXPECT_DOUBLE_EQ(s.best.setting.b, 6.0);
  EXPECT_DOUBLE_EQ(s.best.setting.c, 8.0);
  EXPECT_EQ(s.best.counts.tp, 6);
  EXPECT_EQ(s.best.counts.fp, 0);
  EXPECT_DOUBLE_EQ(s.best.counts.fMeasure(), 1.0);
}

TEST(ParameterSelection, GridFindsTheConstructedOptimum) {
  ParameterSelectionOptions o;
  o.values = sweepValues(10.0, 0.5);
  o.top_k = 1;
  const ParameterSelection s = selectParameters(constructedDataset(), o);
  ASSERT_EQ(s.settings.size(), 21u * 21u * 21u);
  expectBestIsTheKnownOptimum(s);
  // The optimum is unique: every other setting has a false positive.
  for (const SettingFigures& f : s.settings) {
    const bool optimum = f.setting.a == 4.0 && f.setting.b == 6.0 && f.setting.c == 8.0;
    if (!optimum && f.setting.c > 0) {
      EXPECT_GT(f.counts.fp, 0);
    }
  }
  // The curves pass through the best, one parameter varying each.
  for (int k = 0; k < 3; ++k) {
    ASSERT_EQ(s.curves[k].size(), 21u);
    int at_best = 0;
    for (const SettingFigures& f : s.curves[k]) {
      const double held[3] = {f.setting.a, f.setting.b, f.setting.c};
      const double best[3] = {4.0, 6.0, 8.0};
      for (int j = 0; j < 3; ++j) {
        if (j != k) {
          EXPECT_EQ(held[j], best[j]);
        }
      }
      at_best += f.counts.tp == 6;
    }
    EXPECT_EQ(at_best, 1) << "curve " << k;
  }
}

TEST(ParameterSelection, AxesFindTheConstructedOptimumFromThePapersValues) {
  ParameterSelectionOptions o;
  o.values = sweepValues(10.0, 0.5);
  o.mode = SweepMode::kAxes;
  o.base = {3.9, 5.8, 4.1};
  o.top_k = 1;
  const ParameterSelection s = selectParameters(constructedDataset(), o);
  EXPECT_EQ(s.settings.size(), 3u * 21u);
  expectBestIsTheKnownOptimum(s);
  EXPECT_EQ(s.curves[0].front().setting.b, 5.8);  // a swept first, b and c at the base
  EXPECT_EQ(s.curves[1].front().setting.a, 4.0);  // then b with a chosen
  EXPECT_EQ(s.curves[2].front().setting.b, 6.0);
}

TEST(ParameterSelection, SweepValuesAreMultiplesOfTheStep) {
  const std::vector<double> v = sweepValues(10.0, 0.5);
  ASSERT_EQ(v.size(), 21u);
  EXPECT_EQ(v.front(), 0.0);
  EXPECT_EQ(v.back(), 10.0);
  EXPECT_EQ(sweepValues(1.0, 0.1).size(), 11u);  // 1.0 / 0.1 = 9.999...
  EXPECT_EQ(sweepValues(1.0, 0.3).back(), 0.3 * 3);
  EXPECT_THROW(sweepValues(10.0, 0.0), std::invalid_argument);
  EXPECT_THROW(sweepValues(10.0, 0.001), std::invalid_argument);
}

TEST(ParameterSelection, BetterMeansHigherFThenHigherPrecision) {
  PrecisionRecall x{2, 0, 2}, y{2, 2, 0};  // P = 1, R = 0.5 against P = 0.5, R = 1
  EXPECT_DOUBLE_EQ(x.fMeasure(), y.fMeasure());
  EXPECT_TRUE(scoresBetter(x, y));
  EXPECT_FALSE(scoresBetter(y, x));
}

}  // namespace
}  // namespace dk
