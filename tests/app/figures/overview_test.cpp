// The overview reads at screen size: at most 1920 px wide, six panels, type of 14 px or more.
#include <gtest/gtest.h>

#include <algorithm>
#include <opencv2/core.hpp>

#include "app/figures/figure_sheet.h"
#include "app/figures/object_display.h"
#include "app/figures/overview_sheet.h"
#include "app/figures/sheet_panels.h"
#include "app/figures/view_axes.h"
#include "app/pipeline/analysis.h"

namespace dk {
namespace {

FigureRenderer& figureRenderer() {
  static FigureRenderer renderer;
  return renderer;
}

const Analysis& cube() {
  static const Analysis a = [] {
    AnalysisOptions o;
    o.mesh_path = std::string(DKGRASP_TEST_DATA) + "/box_25mm.stl";
    return analyze(o);
  }();
  return a;
}

// The ink heights of the notes' lines of a panel: runs of rows holding dark pixels (the notes
// are near black on white), below the light grey rule that separates them from the views.
std::vector<int> inkLineHeights(const cv::Mat& image, int max_gap) {
  int rule = -1;
  for (int y = 0; y < image.rows; ++y) {
    int grey = 0;
    for (int x = 0; x < image.cols; ++x)
      grey += image.at<cv::Vec3b>(y, x) == cv::Vec3b(225, 225, 225);
    if (grey > image.cols / 2) rule = y;
  }
  std::vector<int> heights;
  if (rule < 0) return heights;
  const int y0 = rule + 1, y1 = image.rows;
  // A gap of up to `max_gap` blank rows stays inside a line: the dot of an i above "no warnings".
  int first = -1, last = -1;
  for (int y = y0; y < y1; ++y) {
    bool dark = false;
    for (int x = 0; x < image.cols && !dark; ++x) {
      const cv::Vec3b p = image.at<cv::Vec3b>(y, x);
      dark = p[0] < 90 && p[1] < 90 && p[2] < 90;
    }
    if (!dark) continue;
    if (first >= 0 && y - last > max_gap + 1) {
      heights.push_back(last - first + 1);
      first = -1;
    }
    if (first < 0) first = y;
    last = y;
  }
  if (first >= 0) heights.push_back(last - first + 1);
  return heights;
}

TEST(Overview, IsScreenSizedWithSixPanelsAndLegibleType) {
  FigureOptions options;
  options.panel_size = 128;  // the sheet's panels may be tiny: the overview draws its own
  options.candidates = 0;
  options.timings = false;
  const SheetImages images = renderSheet(cube(), options, figureRenderer());
  ASSERT_FALSE(images.overview.empty());
  EXPECT_LE(images.overview.cols, 1920);
  EXPECT_GE(images.overview.cols, 1800);
  EXPECT_EQ(overviewPanelNames().size(), 6u);
  for (const std::string& name : overviewPanelNames())
    EXPECT_NE(std::find(images.panel_names.begin(), images.panel_names.end(), name),
              images.panel_names.end())
        << name;
  // The smallest type drawn (colour-bar ticks) is 14 px or more ...
  const OverviewLayout layout;
  EXPECT_GE(overviewSmallestTextPx(layout), 14.0);
  // ... and the notes really are drawn that large: each line's ink (ascenders to descenders)
  // at least 14 px.
  const int cell = overviewCellSize(layout);
  const cv::Mat input = figureRenderer().renderPanel(
      inputPanel(cube(), prepareObjectDisplay(cube(), ViewAxes{})), cell, layout.text_px);
  const std::vector<int> lines = inkLineHeights(input, 3);
  ASSERT_GE(lines.size(), 2u);
  std::string all;
  for (int h : lines) all += std::to_string(h) + " ";
  RecordProperty("lines", all);
  for (int h : lines) EXPECT_GE(h, 14) << "a notes line of " << h << " px";
  // The same measure on a panel drawn the sheet's way at that size finds smaller type (without
  // bridging gaps: its lines are too close for that).
  const cv::Mat small = figureRenderer().renderPanel(
      inputPanel(cube(), prepareObjectDisplay(cube(), ViewAxes{})), cell);
  const std::vector<int> small_lines = inkLineHeights(small, 0);
  ASSERT_FALSE(small_lines.empty());
  EXPECT_LT(*std::max_element(small_lines.begin(), small_lines.end()), 14);
}

}  // namespace
}  // namespace dk
