#include "render/image/line_plot.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "render/image/bgr_color.h"
#include "tests/render/support/render_test_helpers.h"

namespace dk::render {
namespace {

// Pixels within `tolerance` of `colour` in every channel, inside `region`.
int pixelsOfColour(const cv::Mat& image, const cv::Rect& region, const Rgb& colour,
                   int tolerance = 6) {
  const cv::Vec3b target = bgrPixel(colour);
  int count = 0;
  const cv::Rect r = region & cv::Rect(0, 0, image.cols, image.rows);
  for (int y = r.y; y < r.y + r.height; ++y)
    for (int x = r.x; x < r.x + r.width; ++x) {
      const cv::Vec3b p = image.at<cv::Vec3b>(y, x);
      if (std::abs(p[0] - target[0]) <= tolerance && std::abs(p[1] - target[1]) <= tolerance &&
          std::abs(p[2] - target[2]) <= tolerance)
        ++count;
    }
  return count;
}

PlotSeries makeSeries(const std::string& label, std::vector<Eigen::Vector2d> points,
                      const Rgb& color, bool markers = true) {
  PlotSeries s;
  s.label = label;
  s.points = std::move(points);
  s.color = color;
  s.markers = markers;
  return s;
}

cv::Rect around(const cv::Point2d& p, int radius) {
  return {static_cast<int>(p.x) - radius, static_cast<int>(p.y) - radius, 2 * radius + 1,
          2 * radius + 1};
}

TEST(LinePlot, SeriesLandWhereTheAxesSay) {
  TextRenderer text;
  const Rgb red{0.85f, 0.1f, 0.1f}, blue{0.1f, 0.2f, 0.85f};
  const PlotSeries rising = makeSeries("rising", {{0.0, 0.0}, {0.5, 0.5}, {1.0, 1.0}}, red);
  const PlotSeries falling = makeSeries("falling", {{0.0, 0.6}, {1.0, 0.4}}, blue, false);
  LinePlotOptions o;
  o.size = {800, 600};
  o.title = "Precision\u2013recall";
  o.x_label = "recall";
  o.y_label = "precision";
  o.x_range = {-0.05, 1.05};
  o.y_range = {-0.05, 1.05};
  o.legend = LegendCorner::kTopLeft;  // no data up there
  const LinePlot plot = drawLinePlot({rising, falling}, {}, o, text);
  testing::saveForInspection("line_plot", plot.image);
  ASSERT_EQ(plot.image.size(), cv::Size(800, 600));
  ASSERT_EQ(plot.image.type(), CV_8UC3);

  // The area sits inside the image with room for labels on the left and below.
  const cv::Rect& area = plot.axes.area;
  EXPECT_GT(area.x, 40);
  EXPECT_LT(area.y + area.height, 600 - 40);
  EXPECT_GT(area.width, 600);
  // y grows upwards.
  EXPECT_LT(plot.axes.toPixel({0.5, 1.0}).y, plot.axes.toPixel({0.5, 0.0}).y);

  // Each series' colour is found at its points and along its line, and not far from it.
  for (const Eigen::Vector2d& p : rising.points)
    EXPECT_GT(pixelsOfColour(plot.image, around(plot.axes.toPixel(p), 4), red), 10);
  EXPECT_GT(pixelsOfColour(plot.image, around(plot.axes.toPixel({0.25, 0.25}), 3), red), 3);
  EXPECT_EQ(pixelsOfColour(plot.image, around(plot.axes.toPixel({0.25, 0.75}), 3), red), 0);
  EXPECT_GT(pixelsOfColour(plot.image, around(plot.axes.toPixel({0.25, 0.55}), 3), blue), 3);
  // The legend holds both colours in the top left corner of the area.
  const cv::Rect corner(area.x, area.y, area.width / 2, area.height / 5);
  EXPECT_GT(pixelsOfColour(plot.image, corner, red), 20);
  EXPECT_GT(pixelsOfColour(plot.image, corner, blue), 20);
  // Text left of the area (tick labels, the turned y label) and below it.
  const cv::Mat left = plot.image(cv::Rect(0, area.y, area.x - 2, area.height));
  const cv::Mat below = plot.image(
      cv::Rect(area.x, area.y + area.height + 2, area.width, 600 - area.y - area.height - 2));
  EXPECT_GT(cv::countNonZero(testing::foregroundMask(left)), 300);
  EXPECT_GT(cv::countNonZero(testing::foregroundMask(below)), 300);
}

TEST(LinePlot, HighlightsRingTheirPointAndNonFinitePointsBreakTheLine) {
  TextRenderer text;
  const Rgb green{0.1f, 0.6f, 0.2f}, black{0.0f, 0.0f, 0.0f};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const PlotSeries gapped =
      makeSeries("", {{0.0, 0.5}, {0.4, 0.5}, {nan, nan}, {0.6, 0.5}, {1.0, 0.5}}, green, false);
  LinePlotOptions o;
  o.size = {600, 400};
  o.grid = false;
  o.x_range = {0.0, 1.0};
  o.y_range = {0.0, 1.0};
  const LinePlot plot = drawLinePlot({gapped}, {{{0.2, 0.8}, "best", black}}, o, text);
  testing::saveForInspection("line_plot_gap", plot.image);
  EXPECT_GT(pixelsOfColour(plot.image, around(plot.axes.toPixel({0.2, 0.5}), 2), green), 3);
  EXPECT_EQ(pixelsOfColour(plot.image, around(plot.axes.toPixel({0.5, 0.5}), 2), green), 0)
      << "no line across the NaN";
  // A ring: dark pixels around the point, but its centre left empty.
  const cv::Point2d centre = plot.axes.toPixel({0.2, 0.8});
  EXPECT_GT(pixelsOfColour(plot.image, around(centre, 16), black, 60), 20);
  EXPECT_EQ(pixelsOfColour(plot.image, around(centre, 1), black, 60), 0);
}

TEST(LinePlot, FitsTheRangeToTheDataWhenNoneIsGiven) {
  TextRenderer text;
  const PlotSeries s = makeSeries("s", {{10.0, -3.0}, {20.0, 7.0}}, {0.5f, 0.5f, 0.5f});
  const LinePlot plot = drawLinePlot({s}, {}, {}, text);
  EXPECT_LT(plot.axes.x_range.min, 10.0);
  EXPECT_GT(plot.axes.x_range.max, 20.0);
  EXPECT_LT(plot.axes.y_range.min, -3.0);
  EXPECT_GT(plot.axes.y_range.max, 7.0);
  LinePlotOptions tiny;
  tiny.size = {100, 100};
  EXPECT_THROW(drawLinePlot({s}, {}, tiny, text), std::invalid_argument);
}

}  // namespace
}  // namespace dk::render
