// A no-grasp object: 09, 10 and 12 say why from the search's rejection counts and show the
// closest pair with the factor that zeroed it.
#include <gtest/gtest.h>

#include <string>

#include "app/figures/figure_text.h"
#include "app/figures/object_display.h"
#include "app/figures/sheet_panels.h"
#include "app/figures/view_axes.h"
#include "app/pipeline/analysis.h"
#include "core/grasp/pair_rejections.h"

namespace dk {
namespace {

std::string joined(const std::vector<std::string>& lines) {
  std::string all;
  for (const std::string& line : lines) all += line + "\n";
  return all;
}

// The torus with the paper's wave-front ρ: its kernel regions are single nodes, so no
// wave-front is complete and every pair between two kernels has ρ = 0.
TEST(NoGraspPanels, NameTheCauseRejectedByGivesAndTheClosestPairsZeroFactor) {
  AnalysisOptions o;
  o.mesh_path = std::string(DKGRASP_TEST_DATA) + "/torus.stl";
  const Analysis a = analyze(o);
  ASSERT_TRUE(a.grasps.search.top.empty());
  const PairRejections& r = a.grasps.rejections;
  ASSERT_GT(r.rho, 0) << "rejected_by names rho";
  const ObjectDisplay d = prepareObjectDisplay(a, ViewAxes{});
  ASSERT_TRUE(d.closest_rejected.has_value());
  const Grasp& closest = d.closest_rejected->pair;
  EXPECT_EQ(closest.quality.quality, 0.0);
  EXPECT_EQ(closest.quality.factors.rho, 0.0);
  EXPECT_GT(closest.quality.factors.sigma, 0.0) << "a pair between two kernels";
  const std::string cause = emptyListCause(r, true, false);
  ASSERT_NE(cause.find("rho = 0"), std::string::npos) << cause;
  for (const Panel& panel :
       {safetyWavefrontsPanel(a, d), bestGraspPanel(a, d), rankingPanel(a, d)}) {
    const std::string notes = joined(panel.notes);
    EXPECT_NE(notes.find(cause), std::string::npos) << panel.name << ":\n" << notes;
    EXPECT_NE(notes.find("F = 0 by F\u03c1 (\u03c1 = 0)"), std::string::npos) << panel.name << ":\n"
                                                                              << notes;
    EXPECT_NE(notes.find("node " + std::to_string(closest.p)), std::string::npos) << panel.name;
  }
  // The pair is drawn: its contacts in 10, its wave-fronts in 09, its row in 12.
  EXPECT_EQ(bestGraspPanel(a, d).views.front().markers.size(), 2u);
  EXPECT_EQ(safetyWavefrontsPanel(a, d).views.size(), 2u);
  const Panel ranking = rankingPanel(a, d);
  ASSERT_TRUE(ranking.table.has_value());
  EXPECT_EQ(ranking.table->rows.size(), 1u);
}

TEST(QualityText, TinyFKeepsItsSignificantDigits) {
  EXPECT_EQ(qualityText(0.0861), "0.086");
  EXPECT_EQ(qualityText(0.000423), "0.000423");
  EXPECT_EQ(qualityText(4.2e-7), "4.2e-07");
  EXPECT_EQ(qualityText(0.0), "0");
  EXPECT_EQ(zeroFactorsText(PairFactors{1, 1, 0.5, 1, 1, 0}), "F\u03c1");
  EXPECT_EQ(zeroFactorsText(PairFactors{0, 1, 0.5, 1, 1, 0}), "F\u03c4 and F\u03c1");
}

}  // namespace
}  // namespace dk
