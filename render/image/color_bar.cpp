#include "render/image/color_bar.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "render/image/bgr_color.h"

namespace dk::render {

namespace {

double tickStep(const std::vector<double>& ticks, double min, double max) {
  return ticks.size() > 1 ? ticks[1] - ticks[0] : std::max(std::abs(max - min), 1e-12);
}

}  // namespace

double scaledTextSize(const cv::Size& image, double fraction, double minimum) {
  return std::max(minimum, std::round(fraction * std::min(image.width, image.height)));
}

std::vector<double> niceTicks(double min, double max, int target) {
  std::vector<double> ticks;
  if (!(max > min) || !std::isfinite(min) || !std::isfinite(max)) return ticks;
  target = std::max(2, target);
  // Steps of m * 10^e for m in {1, 2, 2.5, 5}, around the step that would give `target` ticks;
  // the one whose tick count inside [min, max] is nearest the target wins (ties: more ticks).
  // m is kept as an integer of tenths and values as integer multiples divided by an exact power
  // of ten, so that 0.6 comes out as 0.6 and not 0.6000000000000001.
  const int base_exponent = static_cast<int>(std::floor(std::log10((max - min) / target)));
  long best_count = -1;
  for (int exponent = base_exponent - 1; exponent <= base_exponent + 1; ++exponent) {
    for (int tenths : {10, 20, 25, 50}) {
      const int e = exponent - 1;  // step = tenths * 10^e
      const double scale = std::pow(10.0, std::abs(e));
      auto value = [&](double i) { return e < 0 ? i * tenths / scale : i * tenths * scale; };
      const double step = value(1.0);
      const double tolerance = 1e-9 * step;
      const double first = std::ceil((min - tolerance) / step);
      const double last = std::floor((max + tolerance) / step);
      const long count = static_cast<long>(last - first) + 1;
      const bool better =
          best_count < 0 || std::abs(count - target) < std::abs(best_count - target) ||
          (std::abs(count - target) == std::abs(best_count - target) && count > best_count);
      if (count < 2 || !better) continue;
      best_count = count;
      ticks.clear();
      for (double i = first; i <= last; i += 1.0) {
        const double v = value(i);
        ticks.push_back(v == 0.0 ? 0.0 : v);  // no "-0"
      }
    }
  }
  return ticks;
}

std::string formatTick(double value, double step) {
  char buffer[64];
  const double magnitude = std::max(std::abs(value), std::abs(step));
  if (magnitude >= 1e5 || (step > 0.0 && step < 1e-3)) {
    std::snprintf(buffer, sizeof buffer, "%.3g", std::abs(value));
  } else {
    // As many decimals as the step has (0.25 needs two, 0.2 one), so labels line up.
    int decimals = 0;
    while (decimals < 6 && step > 0.0) {
      const double scaled = step * std::pow(10.0, decimals);
      if (std::abs(scaled - std::round(scaled)) < 1e-6 * scaled) break;
      ++decimals;
    }
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, std::abs(value));
  }
  std::string text = buffer;
  // U+2212 MINUS SIGN: a hyphen is too short next to digits.
  if (value < 0.0 && text.find_first_not_of("0.") != std::string::npos) text = "\u2212" + text;
  return text;
}

void drawColorBar(cv::Mat& image, const cv::Rect& region, const ColorBarOptions& options,
                  TextRenderer& text) {
  if (image.type() != CV_8UC3) throw std::invalid_argument("color bar: need a CV_8UC3 image");
  if (region.width <= 0 || region.height <= 0) {
    throw std::invalid_argument("color bar: empty region");
  }
  if (!(options.range.max > options.range.min)) {
    throw std::invalid_argument("color bar: range needs min < max");
  }
  const double size =
      options.text_size_px > 0.0 ? options.text_size_px : scaledTextSize(image.size(), 0.025, 10.0);
  // Everything is drawn onto a view of the region, so nothing spills outside it.
  const cv::Rect clipped = region & cv::Rect(0, 0, image.cols, image.rows);
  if (clipped.empty()) return;
  cv::Mat canvas = image(region & cv::Rect(0, 0, image.cols, image.rows));
  const cv::Point shift = region.tl() - clipped.tl();  // region origin in canvas coordinates

  TextStyle label_style;
  label_style.size_px = size;
  label_style.color = options.text_color;
  TextStyle tick_style = label_style;
  tick_style.size_px = 0.85 * size;

  const std::vector<double> ticks =
      niceTicks(options.range.min, options.range.max, options.target_ticks);
  const double step = tickStep(ticks, options.range.min, options.range.max);
  std::vector<std::string> labels;
  int widest_label = 0;
  for (double tick : ticks) {
    labels.push_back(formatTick(tick, step));
    if (options.second_scale > 0.0) {
      char second[48];
      std::snprintf(second, sizeof second, " (%.2g", tick * options.second_scale);
      labels.back() += std::string(second) + options.second_unit + ")";
    }
    widest_label = std::max(widest_label, text.measure(labels.back(), tick_style).width);
  }
  const TextExtent tick_extent = text.measure("0", tick_style);
  const int tick_length = std::max(3, static_cast<int>(std::lround(0.35 * size)));
  const int gap = std::max(2, static_cast<int>(std::lround(0.25 * size)));
  const cv::Scalar ink = bgrScalar(options.text_color);
  const int label_height =
      options.label.empty() ? 0 : text.measure(options.label, label_style).height() + gap;

  cv::Rect bar;
  const bool vertical = options.orientation == Orientation::kVertical;
  if (vertical) {
    const int width = std::max(6, static_cast<int>(std::lround(1.1 * size)));
    const int top = label_height + tick_extent.height() / 2 + 1;
    const int bottom = region.height - tick_extent.height() / 2 - 1;
    bar = cv::Rect(shift.x + 1, shift.y + top, width, std::max(1, bottom - top));
  } else {
    const int height = std::max(6, static_cast<int>(std::lround(1.1 * size)));
    const int inset = widest_label / 2 + 1;
    bar = cv::Rect(shift.x + inset, shift.y + label_height, std::max(1, region.width - 2 * inset),
                   height);
  }
  if (!options.label.empty()) {
    TextStyle style = label_style;
    style.v_align = VAlign::kTop;
    style.h_align = vertical ? HAlign::kLeft : HAlign::kCenter;
    const double x = vertical ? shift.x : shift.x + 0.5 * region.width;
    text.draw(canvas, options.label, cv::Point2d(x, shift.y), style);
  }

  // The strip, one line of pixels per colour, high values at the top (or right).
  const int length = vertical ? bar.height : bar.width;
  for (int i = 0; i < length; ++i) {
    const double t = length > 1 ? static_cast<double>(i) / (length - 1) : 0.5;
    const double value = options.range.min + t * (options.range.max - options.range.min);
    const cv::Vec3b bgr = bgrPixel(mapScalar(options.colormap, value, options.range));
    if (vertical) {
      const int y = bar.y + bar.height - 1 - i;
      if (y < 0 || y >= canvas.rows) continue;
      for (int x = std::max(0, bar.x); x < std::min(canvas.cols, bar.x + bar.width); ++x) {
        canvas.at<cv::Vec3b>(y, x) = bgr;
      }
    } else {
      const int x = bar.x + i;
      if (x < 0 || x >= canvas.cols) continue;
      for (int y = std::max(0, bar.y); y < std::min(canvas.rows, bar.y + bar.height); ++y) {
        canvas.at<cv::Vec3b>(y, x) = bgr;
      }
    }
  }
  cv::rectangle(canvas, bar, ink, 1, cv::LINE_8);

  for (size_t k = 0; k < ticks.size(); ++k) {
    const double t = (ticks[k] - options.range.min) / (options.range.max - options.range.min);
    TextStyle style = tick_style;
    if (vertical) {
      const int y = bar.y + bar.height - 1 - static_cast<int>(std::lround(t * (bar.height - 1)));
      const int x0 = bar.x + bar.width;
      cv::line(canvas, {x0, y}, {x0 + tick_length, y}, ink, 1, cv::LINE_8);
      style.v_align = VAlign::kMiddle;
      text.draw(canvas, labels[k], cv::Point2d(x0 + tick_length + gap, y), style);
    } else {
      const int x = bar.x + static_cast<int>(std::lround(t * (bar.width - 1)));
      const int y0 = bar.y + bar.height;
      cv::line(canvas, {x, y0}, {x, y0 + tick_length}, ink, 1, cv::LINE_8);
      style.v_align = VAlign::kTop;
      style.h_align = HAlign::kCenter;
      text.draw(canvas, labels[k], cv::Point2d(x, y0 + tick_length + gap), style);
    }
  }
}

}  // namespace dk::render
