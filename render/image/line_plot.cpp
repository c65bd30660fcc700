#include "render/image/line_plot.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "render/image/bgr_color.h"
#include "render/image/color_bar.h"

namespace dk::render {

namespace {

constexpr int kShift = 4;  // sub-pixel bits for cv::line and cv::circle
constexpr double kOne = 1 << kShift;

cv::Point fixedPoint(const cv::Point2d& p) {
  // OpenCV's shifted coordinates address pixel corners; p is in pixel-centre coordinates.
  return {static_cast<int>(std::lround((p.x - 0.5) * kOne)),
          static_cast<int>(std::lround((p.y - 0.5) * kOne))};
}

bool finite(const Eigen::Vector2d& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

// The data range of one axis: the caller's, or the data's padded by 5% (a constant gets +-0.5).
ScalarRange fittedRange(const ScalarRange& given, const std::vector<double>& values) {
  if (given.max > given.min) return given;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double v : values) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (!(hi >= lo)) return {0.0, 1.0};
  if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) return {lo - 0.5, hi + 0.5};
  const double pad = 0.05 * (hi - lo);
  return {lo - pad, hi + pad};
}

double tickStep(const std::vector<double>& ticks, const ScalarRange& r) {
  return ticks.size() > 1 ? ticks[1] - ticks[0] : r.max - r.min;
}

// Greedy label placement: the first of four spots around an anchor that stays inside `bounds`
// and overlaps nothing taken so far.
bool placeLabel(const TextExtent& extent, const cv::Point2d& anchor, double offset,
                const cv::Rect& bounds, const std::vector<cv::Rect>& taken, cv::Rect* placed) {
  const int w = extent.width, h = extent.height();
  const cv::Point2d spots[4] = {{anchor.x + offset, anchor.y - offset - h},
                                {anchor.x + offset, anchor.y + offset},
                                {anchor.x - offset - w, anchor.y - offset - h},
                                {anchor.x - offset - w, anchor.y + offset}};
  for (const cv::Point2d& s : spots) {
    const cv::Rect r(static_cast<int>(std::lround(s.x)), static_cast<int>(std::lround(s.y)), w, h);
    if ((r & bounds) != r) continue;
    bool free = true;
    for (const cv::Rect& t : taken) free = free && (r & t).empty();
    if (free) {
      *placed = r;
      return true;
    }
  }
  return false;
}

}  // namespace

cv::Point2d PlotAxes::toPixel(const Eigen::Vector2d& d) const {
  const double tx = (d.x() - x_range.min) / (x_range.max - x_range.min);
  const double ty = (d.y() - y_range.min) / (y_range.max - y_range.min);
  return {area.x + tx * area.width, area.y + (1.0 - ty) * area.height};
}

LinePlot drawLinePlot(const std::vector<PlotSeries>& series,
                      const std::vector<PlotHighlight>& highlights, const LinePlotOptions& o,
                      TextRenderer& text) {
  if (o.size.width < 200 || o.size.height < 200)
    throw std::invalid_argument("line plot: the image must be at least 200 x 200 pixels");
  LinePlot plot;
  plot.image = cv::Mat(o.size, CV_8UC3, bgrScalar(o.background));
  cv::Mat& image = plot.image;
  const double size = o.text_size_px > 0.0 ? o.text_size_px : scaledTextSize(o.size, 0.022, 11.0);
  const int line_width = std::max(
      1, static_cast<int>(std::lround(o.line_width_px > 0.0 ? o.line_width_px : 0.14 * size)));
  const cv::Scalar ink = bgrScalar(o.ink);
  const int gap = std::max(3, static_cast<int>(std::lround(0.4 * size)));
  const int tick_length = std::max(3, static_cast<int>(std::lround(0.4 * size)));

  TextStyle label_style;
  label_style.size_px = size;
  label_style.color = o.ink;
  TextStyle tick_style = label_style;
  tick_style.size_px = 0.85 * size;
  TextStyle title_style = label_style;
  title_style.size_px = 1.2 * size;
  title_style.face = FontFace::kBold;
  TextStyle small_style = label_style;
  small_style.size_px = 0.7 * size;

  // Ranges and ticks.
  std::vector<double> xs, ys;
  for (const PlotSeries& s : series)
    for (const Eigen::Vector2d& p : s.points)
      if (finite(p)) {
        xs.push_back(p.x());
        ys.push_back(p.y());
      }
  for (const PlotHighlight& h : highlights)
    if (finite(h.point)) {
      xs.push_back(h.point.x());
      ys.push_back(h.point.y());
    }
  plot.axes.x_range = fittedRange(o.x_range, xs);
  plot.axes.y_range = fittedRange(o.y_range, ys);
  const std::vector<double> x_ticks =
      niceTicks(plot.axes.x_range.min, plot.axes.x_range.max, o.target_ticks);
  const std::vector<double> y_ticks =
      niceTicks(plot.axes.y_range.min, plot.axes.y_range.max, o.target_ticks);
  const double x_step = tickStep(x_ticks, plot.axes.x_range);
  const double y_step = tickStep(y_ticks, plot.axes.y_range);
  std::vector<std::string> x_tick_labels, y_tick_labels;
  int widest_y = 0;
  for (double t : x_ticks) x_tick_labels.push_back(formatTick(t, x_step));
  for (double t : y_ticks) {
    y_tick_labels.push_back(formatTick(t, y_step));
    widest_y = std::max(widest_y, text.measure(y_tick_labels.back(), tick_style).width);
  }

  // Margins around the plotting area.
  const int tick_text_height = text.measure("0", tick_style).height();
  const int label_height = text.measure("Ag", label_style).height();
  const int title_height = o.title.empty() ? 0 : text.measure(o.title, title_style).height() + gap;
  const int left =
      gap + (o.y_label.empty() ? 0 : label_height + gap) + widest_y + gap + tick_length;
  const int bottom =
      tick_length + gap + tick_text_height + (o.x_label.empty() ? 0 : gap + label_height) + gap;
  const int top = gap + title_height + tick_text_height / 2 + gap;
  const int right = std::max(
      gap,
      text.measure(x_tick_labels.empty() ? "0" : x_tick_labels.back(), tick_style).width / 2 + gap);
  cv::Rect& area = plot.axes.area;
  area = cv::Rect(left, top, std::max(1, o.size.width - left - right),
                  std::max(1, o.size.height - top - bottom));

  // Grid, frame, ticks and tick labels.
  const Rgb grid_rgb = 0.88f * o.background + 0.12f * o.ink;
  const cv::Scalar grid_color = bgrScalar(grid_rgb);
  for (size_t k = 0; k < x_ticks.size(); ++k) {
    const double x = plot.axes.toPixel({x_ticks[k], plot.axes.y_range.min}).x;
    const int xi = static_cast<int>(std::lround(x - 0.5));
    if (o.grid) cv::line(image, {xi, area.y}, {xi, area.y + area.height - 1}, grid_color, 1);
    cv::line(image, {xi, area.y + area.height}, {xi, area.y + area.height + tick_length}, ink, 1);
    TextStyle s = tick_style;
    s.h_align = HAlign::kCenter;
    s.v_align = VAlign::kTop;
    text.draw(image, x_tick_labels[k], {x, double(area.y + area.height + tick_length + gap)}, s);
  }
  for (size_t k = 0; k < y_ticks.size(); ++k) {
    const double y = plot.axes.toPixel({plot.axes.x_range.min, y_ticks[k]}).y;
    const int yi = static_cast<int>(std::lround(y - 0.5));
    if (o.grid) cv::line(image, {area.x, yi}, {area.x + area.width - 1, yi}, grid_color, 1);
    cv::line(image, {area.x - tick_length - 1, yi}, {area.x - 1, yi}, ink, 1);
    TextStyle s = tick_style;
    s.h_align = HAlign::kRight;
    s.v_align = VAlign::kMiddle;
    text.draw(image, y_tick_labels[k], {double(area.x - tick_length - gap), y}, s);
  }
  cv::rectangle(image, cv::Rect(area.x - 1, area.y - 1, area.width + 2, area.height + 2), ink, 1);

  // Axis labels and title.
  if (!o.x_label.empty()) {
    TextStyle s = label_style;
    s.h_align = HAlign::kCenter;
    s.v_align = VAlign::kBottom;
    text.draw(image, o.x_label, {area.x + 0.5 * area.width, double(o.size.height - gap)}, s);
  }
  if (!o.y_label.empty()) {
    // FreeType text is horizontal: draw it on a strip and turn the strip a quarter left.
    const TextExtent e = text.measure(o.y_label, label_style);
    cv::Mat strip(e.height(), std::min(e.width, area.height), CV_8UC3, bgrScalar(o.background));
    TextStyle s = label_style;
    s.h_align = HAlign::kCenter;
    s.v_align = VAlign::kTop;
    text.draw(strip, o.y_label, {0.5 * strip.cols, 0.0}, s);
    cv::Mat turned;
    cv::rotate(strip, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
    const int y0 = area.y + (area.height - turned.rows) / 2;
    turned.copyTo(image(cv::Rect(gap, y0, turned.cols, turned.rows)));
  }
  if (!o.title.empty()) {
    TextStyle s = title_style;
    s.h_align = HAlign::kCenter;
    s.v_align = VAlign::kTop;
    text.draw(image, o.title, {area.x + 0.5 * area.width, double(gap)}, s);
  }

  // Series: lines, then markers on top. Earlier series are drawn wider, so that a series lying
  // exactly on another still shows as a rim around it.
  const int marker_radius = std::max(2, static_cast<int>(std::lround(0.28 * size)));
  const int count = static_cast<int>(series.size());
  auto widthOf = [&](int k) {
    return line_width + (count - 1 - k) * std::max(1, line_width / 2 + 1);
  };
  auto radiusOf = [&](int k) {
    return marker_radius + (count - 1 - k) * std::max(1, line_width / 2 + 1);
  };
  for (int k = 0; k < count; ++k) {
    const PlotSeries& s = series[k];
    std::vector<cv::Point> run;
    auto flush = [&] {
      if (run.size() > 1)
        cv::polylines(image, run, false, bgrScalar(s.color), widthOf(k), cv::LINE_AA, kShift);
      run.clear();
    };
    for (const Eigen::Vector2d& p : s.points) {
      if (finite(p)) {
        run.push_back(fixedPoint(plot.axes.toPixel(p)));
      } else {
        flush();  // a gap in the data is a gap in the line
      }
    }
    flush();
  }
  for (int k = 0; k < count; ++k) {
    const PlotSeries& s = series[k];
    if (!s.markers) continue;
    for (const Eigen::Vector2d& p : s.points)
      if (finite(p))
        cv::circle(image, fixedPoint(plot.axes.toPixel(p)), radiusOf(k) * (1 << kShift),
                   bgrScalar(s.color), cv::FILLED, cv::LINE_AA, kShift);
  }
  const int ring_radius = 2 * radiusOf(0) + line_width;
  for (const PlotHighlight& h : highlights)
    if (finite(h.point))
      cv::circle(image, fixedPoint(plot.axes.toPixel(h.point)), ring_radius * (1 << kShift),
                 bgrScalar(h.color), std::max(2, line_width + 1), cv::LINE_AA, kShift);

  // Labels keep off the markers, the rings and the legend.
  std::vector<cv::Rect> taken;
  auto takeDisc = [&](const Eigen::Vector2d& p, int radius) {
    const cv::Point2d c = plot.axes.toPixel(p);
    taken.emplace_back(static_cast<int>(c.x) - radius, static_cast<int>(c.y) - radius,
                       2 * radius + 1, 2 * radius + 1);
  };
  for (int k = 0; k < count; ++k)
    if (series[k].markers)
      for (const Eigen::Vector2d& p : series[k].points)
        if (finite(p)) takeDisc(p, radiusOf(k));
  for (const PlotHighlight& h : highlights)
    if (finite(h.point)) takeDisc(h.point, ring_radius);

  // Legend box in its corner.
  std::vector<const PlotSeries*> entries;
  for (const PlotSeries& s : series)
    if (!s.label.empty()) entries.push_back(&s);
  if (!entries.empty()) {
    const int sample = static_cast<int>(std::lround(2.2 * size));
    int widest = 0;
    for (const PlotSeries* s : entries)
      widest = std::max(widest, text.measure(s->label, label_style).width);
    const int row_height = static_cast<int>(std::lround(1.5 * size));
    const cv::Size box(gap + sample + gap + widest + gap,
                       gap + row_height * static_cast<int>(entries.size()) + gap / 2);
    const int inset = gap;
    auto boxAt = [&](LegendCorner c) {
      const bool at_right = c == LegendCorner::kTopRight || c == LegendCorner::kBottomRight;
      const bool at_top = c == LegendCorner::kTopLeft || c == LegendCorner::kTopRight;
      return cv::Rect(at_right ? area.x + area.width - inset - box.width : area.x + inset,
                      at_top ? area.y + inset : area.y + area.height - inset - box.height,
                      box.width, box.height);
    };
    LegendCorner where = o.legend;
    if (where == LegendCorner::kAuto) {
      // What the box would hide: markers and rings (whole discs), and points along every line.
      std::vector<cv::Rect> covered = taken;
      for (const PlotSeries& s : series)
        for (size_t i = 1; i < s.points.size(); ++i)
          if (finite(s.points[i - 1]) && finite(s.points[i]))
            for (int t = 0; t <= 16; ++t) {
              const cv::Point2d p =
                  plot.axes.toPixel(s.points[i - 1] + (s.points[i] - s.points[i - 1]) * (t / 16.0));
              covered.emplace_back(static_cast<int>(p.x) - line_width,
                                   static_cast<int>(p.y) - line_width, 2 * line_width + 1,
                                   2 * line_width + 1);
            }
      int fewest = -1;
      for (LegendCorner c : {LegendCorner::kTopRight, LegendCorner::kTopLeft,
                             LegendCorner::kBottomRight, LegendCorner::kBottomLeft}) {
        const cv::Rect r = boxAt(c);
        int hidden = 0;
        for (const cv::Rect& spot : covered) hidden += !(r & spot).empty();
        if (fewest < 0 || hidden < fewest) {
          fewest = hidden;
          where = c;
        }
      }
    }
    const cv::Rect legend_rect = boxAt(where);
    const cv::Point corner = legend_rect.tl();
    cv::rectangle(image, legend_rect, bgrScalar(o.background), cv::FILLED);
    cv::rectangle(image, legend_rect, bgrScalar(grid_rgb * 0.5f + o.ink * 0.5f), 1);
    taken.push_back(legend_rect);
    for (size_t k = 0; k < entries.size(); ++k) {
      const double y = corner.y + gap + (k + 0.5) * row_height;
      const cv::Point2d a(corner.x + gap, y), b(corner.x + gap + sample, y);
      const cv::Scalar colour = bgrScalar(entries[k]->color);
      cv::line(image, fixedPoint(a), fixedPoint(b), colour, line_width, cv::LINE_AA, kShift);
      if (entries[k]->markers)
        cv::circle(image, fixedPoint(0.5 * (a + b)), marker_radius * (1 << kShift), colour,
                   cv::FILLED, cv::LINE_AA, kShift);
      TextStyle s = label_style;
      s.v_align = VAlign::kMiddle;
      text.draw(image, entries[k]->label, {b.x + gap, y}, s);
    }
  }

  // Labels: highlights first (they matter most), then the series' point labels.
  for (const PlotHighlight& h : highlights) {
    if (h.label.empty() || !finite(h.point)) continue;
    TextStyle s = label_style;
    s.face = FontFace::kBold;
    s.color = h.color;
    s.v_align = VAlign::kTop;
    cv::Rect r;
    if (placeLabel(text.measure(h.label, s), plot.axes.toPixel(h.point), ring_radius + 2, area,
                   taken, &r)) {
      text.draw(image, h.label, {double(r.x), double(r.y)}, s);
      taken.push_back(r);
    }
  }
  for (int k = 0; k < count; ++k) {
    const PlotSeries& s = series[k];
    if (s.point_labels.size() != s.points.size()) continue;
    TextStyle style = small_style;
    style.color = 0.75f * s.color;
    style.v_align = VAlign::kTop;
    for (size_t i = 0; i < s.points.size(); ++i) {
      if (s.point_labels[i].empty() || !finite(s.points[i])) continue;
      cv::Rect r;
      if (placeLabel(text.measure(s.point_labels[i], style), plot.axes.toPixel(s.points[i]),
                     radiusOf(k) + 2, area, taken, &r)) {
        text.draw(image, s.point_labels[i], {double(r.x), double(r.y)}, style);
        taken.push_back(r);
      }
    }
  }
  return plot;
}

}  // namespace dk::render
