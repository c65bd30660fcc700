// The kernels' colours on a free-form object with many kernels: one colour per named kernel,
// never reused; every other kernel in the one neutral colour; the best grasp's kernels named.
#include "app/figures/kernel_palette.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "app/figures/figure_style.h"
#include "app/figures/figure_text.h"
#include "app/figures/kernel_regions.h"
#include "app/figures/object_display.h"
#include "app/figures/sheet_panels.h"
#include "app/figures/view_axes.h"
#include "app/pipeline/analysis.h"
#include "render/scene/colormaps.h"

namespace dk {
namespace {

// The duck: a scan with about 120 kernels, most below 1 % of the votes.
const Analysis& duck() {
  static const Analysis a = [] {
    AnalysisOptions o;
    o.mesh_path = std::string(DKGRASP_TEST_DATA) + "/duck.obj";
    return analyze(o);
  }();
  return a;
}

const ObjectDisplay& duckDisplay() {
  static const ObjectDisplay d = prepareObjectDisplay(duck(), ViewAxes{});
  return d;
}

float distance(const render::Rgb& a, const render::Rgb& b) { return (a - b).norm(); }

TEST(KernelPalette, ManyKernelsNeverShareALegendColour) {
  const Analysis& a = duck();
  ASSERT_GE(a.grasps.snr.kernels.size(), 50u);
  const std::vector<LegendEntry> legend = kernelLegend(a);
  const KernelPalette palette(a);
  const size_t named = palette.namedKernels().size();
  ASSERT_GE(named, 12u);
  ASSERT_EQ(legend.size(), named + 1) << "the named kernels and one entry for all the others";
  for (size_t i = 0; i < legend.size(); ++i)
    for (size_t j = i + 1; j < legend.size(); ++j)
      EXPECT_GT(distance(legend[i].color, legend[j].color), 0.1f)
          << legend[i].text << " and " << legend[j].text;
  // The named colours are none of the figures' other colours.
  for (size_t i = 0; i < named; ++i)
    for (const render::Rgb& other :
         {render::noneColor(), uncoveredColor(), objectColor(), contactColor(), bridgingColor(),
          KernelPalette::neutralColor()})
      EXPECT_GT(distance(legend[i].color, other), 0.1f) << legend[i].text;
  // Every kernel of 2 % or more, and the 12 largest, are named.
  std::vector<int> votes;
  for (const DirectionKernel& k : a.grasps.snr.kernels) votes.push_back(k.votes);
  std::sort(votes.rbegin(), votes.rend());
  for (const DirectionKernel& k : a.grasps.snr.kernels)
    if (k.amplitude_percent >= 2.0 || k.votes > votes[12]) EXPECT_TRUE(palette.named(k.id)) << k.id;
}

TEST(KernelPalette, OtherRegionsAreNeutralAndTheBestGraspsKernelsNamed) {
  const Analysis& a = duck();
  const ObjectDisplay& d = duckDisplay();
  const KernelPalette palette(a);
  std::set<std::vector<float>> legend_colors;
  for (int k : palette.namedKernels()) {
    const render::Rgb c = palette.color(k);
    legend_colors.insert({c[0], c[1], c[2]});
  }
  const render::Colors colors = kernelRegionColors(a, d);
  const std::vector<int> labels = carryLabelsToFaces(d, a.grasps.snr.node_kernel);
  long neutral = 0;
  for (size_t f = 0; f < labels.size(); ++f) {
    const int k = labels[f];
    if (k < 0 || palette.named(k)) continue;
    const Eigen::RowVector3f c = colors.row(static_cast<Eigen::Index>(f));
    ASSERT_EQ(legend_colors.count({c[0], c[1], c[2]}), 0u)
        << "kernel " << k << " uses a legend colour";
    EXPECT_TRUE(c.transpose().isApprox(KernelPalette::neutralColor())) << "kernel " << k;
    ++neutral;
  }
  EXPECT_GT(neutral, 100) << "the duck's small kernels cover part of it";
  // The best grasp's kernels: named, in the legend, labelled first.
  ASSERT_FALSE(a.grasps.search.top.empty());
  const Grasp& best = a.grasps.search.top.front();
  const std::vector<SurfaceLabel> region_labels = kernelRegionLabels(a);
  ASSERT_GE(region_labels.size(), 2u);
  for (int node : {best.p, best.q}) {
    const int k = a.grasps.snr.node_kernel[static_cast<size_t>(node)];
    EXPECT_TRUE(palette.named(k)) << k;
    const bool first_two = region_labels[0].label.text == kernelName(k) ||
                           region_labels[1].label.text == kernelName(k);
    EXPECT_TRUE(first_two) << kernelName(k);
  }
  // The outlines run where the paint changes.
  EXPECT_GT(kernelRegionOutlines(a, d).size(), 100u);
}

}  // namespace
}  // namespace dk
