// A colour bar: the map as a strip, with ticks at round values, tick labels and a title.
#pragma once

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>
#include <string>
#include <vector>

#include "render/image/text.h"
#include "render/scene/colormaps.h"

namespace dk::render {

/// Which way the strip runs.
enum class Orientation {
  kVertical,    ///< low values at the bottom, tick labels to the right
  kHorizontal,  ///< low values on the left, tick labels below
};

/// What a colour bar shows and how.
struct ColorBarOptions {
  Colormap colormap = Colormap::kViridis;  ///< the map
  ScalarRange range;                       ///< values at the two ends
  std::string label;                       ///< the quantity's name (and unit), above the strip
  Orientation orientation = Orientation::kVertical;  ///< strip direction
  int target_ticks = 5;                              ///< about this many ticks, at round values
  /// When > 0, each tick label also reads the value in a second unit: "0.1 (1.6 sp)" for
  /// value * second_scale and second_unit " sp".
  double second_scale = 0.0;
  std::string second_unit;    ///< appended to the second reading, e.g. " sp"
  double text_size_px = 0.0;  ///< 0 scales with the image: 2.5% of its shorter side, >= 10 px
  Eigen::Vector3f text_color{0.1f, 0.1f, 0.1f};  ///< labels, ticks and frame, RGB in [0, 1]
};

/// Draws a colour bar filling `region` of a CV_8UC3 image (clipped to the image). Throws
/// std::invalid_argument for another image type, an empty region or a range with min >= max.
void drawColorBar(cv::Mat& image, const cv::Rect& region, const ColorBarOptions& options,
                  TextRenderer& text);

/// Round tick values inside [min, max], about `target` of them, with a step of 1, 2, 2.5 or 5
/// times a power of ten; empty if the range is empty or not finite.
std::vector<double> niceTicks(double min, double max, int target);

/// A tick label with as many decimals as the tick step needs; a true minus sign (U+2212).
std::string formatTick(double value, double step);

/// The text size drawColorBar and the layout helpers use for an image: `fraction` of its
/// shorter side, but at least `minimum` pixels.
double scaledTextSize(const cv::Size& image, double fraction, double minimum);

}  // namespace dk::render
