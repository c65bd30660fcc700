#include "render/image/figure_layout.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "tests/render/support/render_test_helpers.h"

namespace dk::render {
namespace {

cv::Mat solid(int width, int height, const cv::Scalar& bgr) {
  return cv::Mat(height, width, CV_8UC3, bgr);
}

TEST(FigureLayout, TitleBarSitsAboveThePanel) {
  TextRenderer text;
  const cv::Mat panel = solid(300, 200, {200, 120, 40});
  const cv::Mat titled = addTitleBar(panel, "Panel title — λ = 0.5", text);
  testing::saveForInspection("title_bar", titled);
  ASSERT_EQ(titled.cols, 300);
  const int bar = titled.rows - 200;
  EXPECT_GT(bar, 12);
  EXPECT_EQ(cv::norm(titled(cv::Rect(0, bar, 300, 200)), panel, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::countNonZero(
                testing::foregroundMask(titled(cv::Rect(0, 0, 300, bar)), {235, 235, 235}, 60)),
            100);
}

// A title too long for its panel is set smaller, so no ink reaches the bar's outer edges (the
// overview's 620 px panels cut "No grasp: wave-fronts of the closest pair" at both ends).
TEST(FigureLayout, ALongTitleIsShrunkToFitItsBar) {
  TextRenderer text;
  const cv::Mat panel = solid(200, 100, {200, 120, 40});
  const cv::Mat titled = addTitleBar(
      panel, "A title far too long for a panel of two hundred pixels, centred on it", text);
  ASSERT_EQ(titled.cols, 200);
  const int bar = titled.rows - 100;
  const cv::Mat ink =
      testing::foregroundMask(titled(cv::Rect(0, 0, 200, bar)), {235, 235, 235}, 60);
  EXPECT_GT(cv::countNonZero(ink), 50);
  EXPECT_EQ(cv::countNonZero(ink(cv::Rect(0, 0, 3, bar))), 0);
  EXPECT_EQ(cv::countNonZero(ink(cv::Rect(197, 0, 3, bar))), 0);
}

TEST(FigureLayout, SheetPlacesPanelsInAGridUnderTheHeader) {
  TextRenderer text;
  std::vector<cv::Mat> panels;
  const std::vector<cv::Scalar> colors = {
      {0, 0, 255}, {0, 255, 0}, {255, 0, 0}, {0, 255, 255}, {255, 0, 255}};
  for (const cv::Scalar& c : colors) panels.push_back(solid(160, 120, c));
  panels[4] = solid(100, 80, colors[4]);  // smaller: centred in its cell
  SheetOptions options;
  options.columns = 3;
  options.title = "Sheet title";
  options.header_lines = {"first header line: σ = 1.5 mm", "second header line"};
  const cv::Mat sheet = composeSheet(panels, text, options);
  testing::saveForInspection("sheet_grid", sheet);

  const int grid_width = 3 * 160 + 2 * options.gap_px;
  EXPECT_EQ(sheet.cols, 2 * options.margin_px + grid_width);
  const int grid_height = 2 * 120 + options.gap_px;
  const int header = sheet.rows - 2 * options.margin_px - grid_height;
  EXPECT_GT(header, 40);
  const int top = options.margin_px + header;
  // Panel 1 (second in the first row) and panel 3 (first in the second row), at cell centres.
  const cv::Vec3b second =
      sheet.at<cv::Vec3b>(top + 60, options.margin_px + 160 + options.gap_px + 80);
  EXPECT_EQ(second, cv::Vec3b(0, 255, 0));
  const cv::Vec3b fourth =
      sheet.at<cv::Vec3b>(top + 120 + options.gap_px + 60, options.margin_px + 80);
  EXPECT_EQ(fourth, cv::Vec3b(0, 255, 255));
  // The small panel is centred: its cell's corner stays background.
  const int cell_x = options.margin_px + 160 + options.gap_px;
  const int cell_y = top + 120 + options.gap_px;
  EXPECT_EQ(sheet.at<cv::Vec3b>(cell_y + 2, cell_x + 2), cv::Vec3b(255, 255, 255));
  EXPECT_EQ(sheet.at<cv::Vec3b>(cell_y + 60, cell_x + 80), cv::Vec3b(255, 0, 255));
  // The header has ink.
  EXPECT_GT(cv::countNonZero(testing::foregroundMask(sheet(cv::Rect(0, 0, sheet.cols, top)))), 500);
  EXPECT_THROW(composeSheet({}, text), std::invalid_argument);
}

TEST(FigureLayout, TableFitsItsTextAndStripesRows) {
  TextRenderer text;
  Table table;
  table.header = {"rank", "name", "score"};
  table.rows = {{"1", "first item", "0.982"},
                {"2", "second, with a longer name", "0.871"},
                {"3", "third", "0.5"},
                {"4", "short row"}};
  table.align = {HAlign::kRight, HAlign::kLeft, HAlign::kRight};
  TableOptions options;
  options.body_face = FontFace::kMono;
  const cv::Mat image = renderTable(table, text, options);
  testing::saveForInspection("table", image);
  TextStyle mono;
  mono.size_px = options.text_size_px;
  mono.face = FontFace::kMono;
  EXPECT_GT(image.cols, text.measure("second, with a longer name", mono).width);
  EXPECT_LT(image.cols, 3 * text.measure("second, with a longer name", mono).width);
  EXPECT_GT(image.rows, 5 * options.text_size_px);
  // Every row has ink.
  const int row_height = image.rows / 5;
  for (int r = 0; r < 5; ++r) {
    const cv::Mat row = image(cv::Rect(0, r * row_height + 2, image.cols, row_height - 4));
    EXPECT_GT(cv::countNonZero(testing::foregroundMask(row, {240, 240, 240}, 60)), 20) << r;
  }
  EXPECT_THROW(renderTable(Table{}, text), std::invalid_argument);
}

}  // namespace
}  // namespace dk::render
