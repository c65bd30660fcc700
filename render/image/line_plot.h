// A 2D line plot: axes with round ticks and labels, a title, several polylines with point
// markers and optional point labels, highlighted points, and a legend. Plain OpenCV drawing with
// FreeType text; knows nothing of what the data mean.
#pragma once

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>
#include <string>
#include <vector>

#include "render/image/text.h"
#include "render/scene/colormaps.h"
#include "render/scene/scene.h"

namespace dk::render {

/// One polyline of a plot, drawn in the order of its points.
struct PlotSeries {
  std::string label;                    ///< legend entry; empty: not in the legend
  std::vector<Eigen::Vector2d> points;  ///< data coordinates; non-finite points are skipped
  Rgb color{0.2f, 0.2f, 0.2f};          ///< line and marker colour, RGB in [0, 1]
  bool markers = true;                  ///< a dot at every point
  /// Optional text beside each point (same length as points, or empty). Labels that would
  /// overlap one already drawn are left out.
  std::vector<std::string> point_labels;
};

/// A point drawn on top of the series: a ring and a label (e.g. the best setting).
struct PlotHighlight {
  Eigen::Vector2d point = Eigen::Vector2d::Zero();  ///< data coordinates
  std::string label;                                ///< text beside the ring; may be empty
  Rgb color{0.0f, 0.0f, 0.0f};                      ///< ring and text colour
};

/// Where the legend box goes inside the plotting area.
enum class LegendCorner {
  kAuto,  ///< the corner covering the least data (ties: top right, top left, bottom right, ...)
  kTopLeft,
  kTopRight,
  kBottomLeft,
  kBottomRight,
};

/// What the plot looks like.
struct LinePlotOptions {
  cv::Size size{1200, 900};      ///< image size in pixels (each side >= 200)
  std::string title;             ///< bold, centred above the axes; empty: none
  std::string x_label;           ///< under the x axis
  std::string y_label;           ///< left of the y axis, rotated
  ScalarRange x_range{0.0, 0.0};  ///< data range of the x axis; min >= max: fitted to the data
  ScalarRange y_range{0.0, 0.0};  ///< data range of the y axis; min >= max: fitted to the data
  int target_ticks = 6;           ///< about this many ticks per axis, at round values
  bool grid = true;              ///< light grid lines at the ticks
  double text_size_px = 0.0;     ///< 0 scales with the image: 2.2% of its shorter side, >= 11 px
  double line_width_px = 0.0;    ///< 0 scales with the text size
  LegendCorner legend = LegendCorner::kAuto;  ///< legend placement
  Rgb background{1.0f, 1.0f, 1.0f};           ///< RGB in [0, 1]
  Rgb ink{0.1f, 0.1f, 0.1f};                  ///< axes, ticks and text
};

/// The mapping from data coordinates to pixels of a drawn plot.
struct PlotAxes {
  cv::Rect area;       ///< the plotting area inside the axes, pixels
  ScalarRange x_range;  ///< data range across the area's width
  ScalarRange y_range;  ///< data range across its height (max at the top)
  /// Pixel position (x right, y down, pixel centres at +0.5) of a data point.
  cv::Point2d toPixel(const Eigen::Vector2d& data) const;
};

/// A drawn plot.
struct LinePlot {
  cv::Mat image;  ///< CV_8UC3 (BGR), options.size
  PlotAxes axes;  ///< where the data went
};

/// Draws `series` and `highlights`. Throws std::invalid_argument for a size under 200 px.
LinePlot drawLinePlot(const std::vector<PlotSeries>& series,
                      const std::vector<PlotHighlight>& highlights, const LinePlotOptions& options,
                      TextRenderer& text);

}  // namespace dk::render
