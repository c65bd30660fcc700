#include "render/image/color_bar.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "render/image/bgr_color.h"
#include "tests/render/support/render_test_helpers.h"

namespace dk::render {
namespace {

int channelDistance(const cv::Vec3b& a, const cv::Vec3b& b) {
  return std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
}

// Finds the pixel nearest in colour to `target` within `region`; returns its distance.
int nearestColour(const cv::Mat& image, const cv::Rect& region, const cv::Vec3b& target,
                  cv::Point* where) {
  int best = 1000;
  for (int y = region.y; y < region.y + region.height; ++y) {
    for (int x = region.x; x < region.x + region.width; ++x) {
      const int d = channelDistance(image.at<cv::Vec3b>(y, x), target);
      if (d < best) {
        best = d;
        *where = {x, y};
      }
    }
  }
  return best;
}

TEST(ColorBar, VerticalBarRunsLowAtTheBottomAndCarriesText) {
  TextRenderer text;
  cv::Mat image(600, 800, CV_8UC3, cv::Scalar(255, 255, 255));
  ColorBarOptions options;
  options.range = {0.0, 2.5};
  options.label = "τ (mm)";
  const cv::Rect region(650, 40, 140, 520);
  drawColorBar(image, region, options, text);
  testing::saveForInspection("color_bar_vertical", image);

  cv::Point low;
  cv::Point high;
  EXPECT_LE(nearestColour(image, region, bgrPixel(viridis(0.0)), &low), 3);
  EXPECT_LE(nearestColour(image, region, bgrPixel(viridis(1.0)), &high), 3);
  EXPECT_GT(low.y, high.y + 300) << "low values at the bottom";
  // Nothing outside the region was touched.
  cv::Mat outside = image.clone();
  outside(region).setTo(cv::Scalar(255, 255, 255));
  EXPECT_EQ(cv::countNonZero(testing::foregroundMask(outside, {255, 255, 255}, 0)), 0);
  // Ink to the right of the strip: tick labels.
  const cv::Mat labels =
      image(cv::Rect(low.x + 20, region.y, region.x + region.width - low.x - 20, region.height));
  EXPECT_GT(cv::countNonZero(testing::foregroundMask(labels)), 200);
}

TEST(ColorBar, HorizontalDivergingBarIsWhiteInTheMiddle) {
  TextRenderer text;
  cv::Mat image(200, 1000, CV_8UC3, cv::Scalar(255, 255, 255));
  ColorBarOptions options;
  options.colormap = Colormap::kDiverging;
  options.range = {-0.8, 0.8};
  options.orientation = Orientation::kHorizontal;
  options.label = "signed curvature κ";
  const cv::Rect region(50, 20, 900, 160);
  drawColorBar(image, region, options, text);
  testing::saveForInspection("color_bar_horizontal", image);
  cv::Point blue;
  cv::Point red;
  EXPECT_LE(nearestColour(image, region, bgrPixel(diverging(-1.0)), &blue), 3);
  EXPECT_LE(nearestColour(image, region, bgrPixel(diverging(1.0)), &red), 3);
  EXPECT_LT(blue.x + 700, red.x);
  const cv::Vec3b middle = image.at<cv::Vec3b>(blue.y, (blue.x + red.x) / 2);
  EXPECT_GE(std::min({middle[0], middle[1], middle[2]}), 245);
  ColorBarOptions empty;
  empty.range = {1.0, 1.0};
  EXPECT_THROW(drawColorBar(image, region, empty, text), std::invalid_argument);
}

TEST(ColorBar, TextScalesWithTheImage) {
  EXPECT_EQ(scaledTextSize({1000, 2000}, 0.022, 10.0), 22.0);
  EXPECT_EQ(scaledTextSize({100, 100}, 0.022, 10.0), 10.0);
}

TEST(ColorBar, NiceTicksAndLabels) {
  EXPECT_EQ(niceTicks(0.0, 1.0, 5), (std::vector<double>{0.0, 0.25, 0.5, 0.75, 1.0}));
  EXPECT_EQ(niceTicks(0.0, 1.2, 6), (std::vector<double>{0.0, 0.2, 0.4, 0.6, 0.8, 1.0, 1.2}));
  EXPECT_EQ(niceTicks(0.0, 2.5, 5), (std::vector<double>{0.0, 0.5, 1.0, 1.5, 2.0, 2.5}));
  // A symmetric range gets zero and symmetric ticks.
  const std::vector<double> symmetric = niceTicks(-0.8372, 0.8372, 5);
  ASSERT_GE(symmetric.size(), 3u);
  EXPECT_EQ(symmetric[symmetric.size() / 2], 0.0);
  EXPECT_EQ(symmetric.front(), -symmetric.back());
  const std::vector<double> ticks = niceTicks(3.7, 1234.0, 6);
  ASSERT_FALSE(ticks.empty());
  EXPECT_GE(ticks.front(), 3.7);
  EXPECT_LE(ticks.back(), 1234.0);
  EXPECT_TRUE(niceTicks(1.0, 1.0, 5).empty());
  EXPECT_EQ(formatTick(0.4, 0.2), "0.4");
  EXPECT_EQ(formatTick(-0.4, 0.2), "\u22120.4");
  EXPECT_EQ(formatTick(0.0, 0.2), "0.0");
  EXPECT_EQ(formatTick(250.0, 50.0), "250");
  EXPECT_EQ(formatTick(0.0025, 0.0005), "0.0025");
  EXPECT_EQ(formatTick(0.5, 0.25), "0.50");
  EXPECT_EQ(formatTick(1e6, 2e5), "1e+06");
}

}  // namespace
}  // namespace dk::render
