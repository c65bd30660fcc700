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

// The sizes and text styles of a plot, all derived from its options.
struct PlotStyle {
  double size = 0.0;  // text size, pixels
  int line_width = 1;
  int gap = 3;  // between texts and the things they label
  int tick_length = 3;
  int marker_radius = 2;  // of the last series; earlier ones are wider (widening)
  cv::Scalar ink;
  Rgb grid_rgb;
  TextStyle label;  // axis labels and the legend
  TextStyle tick;
  TextStyle title;
  TextStyle point_label;
};

PlotStyle plotStyle(const LinePlotOptions& o) {
  PlotStyle style;
  const double size = o.text_size_px > 0.0 ? o.text_size_px : scaledTextSize(o.size, 0.022, 11.0);
  style.size = size;
  style.line_width = std::max(
      1, static_cast<int>(std::lround(o.line_width_px > 0.0 ? o.line_width_px : 0.14 * size)));
  style.ink = bgrScalar(o.ink);
  style.gap = std::max(3, static_cast<int>(std::lround(0.4 * size)));
  style.tick_length = std::max(3, static_cast<int>(std::lround(0.4 * size)));
  style.marker_radius = std::max(2, static_cast<int>(std::lround(0.28 * size)));
  style.grid_rgb = 0.88f * o.background + 0.12f * o.ink;

  style.label.size_px = size;
  style.label.color = o.ink;
  style.tick = style.label;
  style.tick.size_px = 0.85 * size;
  style.title = style.label;
  style.title.size_px = 1.2 * size;
  style.title.face = FontFace::kBold;
  style.point_label = style.label;
  style.point_label.size_px = 0.7 * size;
  return style;
}

// How much wider than the last of `count` series series k is drawn: earlier series are drawn
// wider, so that a series lying exactly on another still shows as a rim around it.
int widening(const PlotStyle& style, int count, int k) {
  return (count - 1 - k) * std::max(1, style.line_width / 2 + 1);
}

int lineWidthOf(const PlotStyle& style, int count, int k) {
  return style.line_width + widening(style, count, k);
}

int markerRadiusOf(const PlotStyle& style, int count, int k) {
  return style.marker_radius + widening(style, count, k);
}

// The radius of the ring around a highlight: clear of the widest marker.
int ringRadius(const PlotStyle& style, int count) {
  return 2 * markerRadiusOf(style, count, 0) + style.line_width;
}

// The data ranges of the axes: the options', or fitted to the finite points of the series and
// the highlights.
void fitRanges(const std::vector<PlotSeries>& series, const std::vector<PlotHighlight>& highlights,
               const LinePlotOptions& o, PlotAxes& axes) {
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
  axes.x_range = fittedRange(o.x_range, xs);
  axes.y_range = fittedRange(o.y_range, ys);
}

// The ticks of one axis, at round values, and their labels.
struct AxisTicks {
  std::vector<double> values;
  std::vector<std::string> labels;
};

AxisTicks axisTicks(const ScalarRange& range, int target_ticks) {
  AxisTicks ticks;
  ticks.values = niceTicks(range.min, range.max, target_ticks);
  const double step = tickStep(ticks.values, range);
  for (double t : ticks.values) ticks.labels.push_back(formatTick(t, step));
  return ticks;
}

// The plotting area: the image less the margins that the ticks, their labels, the axis labels
// and the title take.
cv::Rect plotArea(const LinePlotOptions& o, const PlotStyle& style, const AxisTicks& x_ticks,
                  const AxisTicks& y_ticks, TextRenderer& text) {
  const int gap = style.gap;
  const int tick_length = style.tick_length;
  int widest_y = 0;
  for (const std::string& label : y_ticks.labels) {
    widest_y = std::max(widest_y, text.measure(label, style.tick).width);
  }
  const int tick_text_height = text.measure("0", style.tick).height();
  const int label_height = text.measure("Ag", style.label).height();
  const int title_height = o.title.empty() ? 0 : text.measure(o.title, style.title).height() + gap;
  const int left =
      gap + (o.y_label.empty() ? 0 : label_height + gap) + widest_y + gap + tick_length;
  const int bottom =
      tick_length + gap + tick_text_height + (o.x_label.empty() ? 0 : gap + label_height) + gap;
  const int top = gap + title_height + tick_text_height / 2 + gap;
  const int right = std::max(
      gap,
      text.measure(x_ticks.labels.empty() ? "0" : x_ticks.labels.back(), style.tick).width / 2 +
          gap);
  return cv::Rect(left, top, std::max(1, o.size.width - left - right),
                  std::max(1, o.size.height - top - bottom));
}

// Grid, frame, ticks and tick labels.
void drawTicks(cv::Mat& image, const PlotAxes& axes, const AxisTicks& x_ticks,
               const AxisTicks& y_ticks, const PlotStyle& style, const LinePlotOptions& o,
               TextRenderer& text) {
  const cv::Rect& area = axes.area;
  const int gap = style.gap;
  const int tick_length = style.tick_length;
  const cv::Scalar& ink = style.ink;
  const cv::Scalar grid_color = bgrScalar(style.grid_rgb);
  for (size_t k = 0; k < x_ticks.values.size(); ++k) {
    const double x = axes.toPixel({x_ticks.values[k], axes.y_range.min}).x;
    const int xi = static_cast<int>(std::lround(x - 0.5));
    if (o.grid) cv::line(image, {xi, area.y}, {xi, area.y + area.height - 1}, grid_color, 1);
    cv::line(image, {xi, area.y + area.height}, {xi, area.y + area.height + tick_length}, ink, 1);
    TextStyle s = style.tick;
    s.h_align = HAlign::kCenter;
    s.v_align = VAlign::kTop;
    text.draw(image, x_ticks.labels[k], {x, double(area.y + area.height + tick_length + gap)}, s);
  }
  for (size_t k = 0; k < y_ticks.values.size(); ++k) {
    const double y = axes.toPixel({axes.x_range.min, y_ticks.values[k]}).y;
    const int yi = static_cast<int>(std::lround(y - 0.5));
    if (o.grid) cv::line(image, {area.x, yi}, {area.x + area.width - 1, yi}, grid_color, 1);
    cv::line(image, {area.x - tick_length - 1, yi}, {area.x - 1, yi}, ink, 1);
    TextStyle s = style.tick;
    s.h_align = HAlign::kRight;
    s.v_align = VAlign::kMiddle;
    text.draw(image, y_ticks.labels[k], {double(area.x - tick_length - gap), y}, s);
  }
  cv::rectangle(image, cv::Rect(area.x - 1, area.y - 1, area.width + 2, area.height + 2), ink, 1);
}

// The axis labels and the title.
void drawAxisLabels(cv::Mat& image, const cv::Rect& area, const PlotStyle& style,
                    const LinePlotOptions& o, TextRenderer& text) {
  const int gap = style.gap;
  if (!o.x_label.empty()) {
    TextStyle s = style.label;
    s.h_align = HAlign::kCenter;
    s.v_align = VAlign::kBottom;
    text.draw(image, o.x_label, {area.x + 0.5 * area.width, double(o.size.height - gap)}, s);
  }
  if (!o.y_label.empty()) {
    // FreeType text is horizontal: draw it on a strip and turn the strip a quarter left.
    const TextExtent e = text.measure(o.y_label, style.label);
    cv::Mat strip(e.height(), std::min(e.width, area.height), CV_8UC3, bgrScalar(o.background));
    TextStyle s = style.label;
    s.h_align = HAlign::kCenter;
    s.v_align = VAlign::kTop;
    text.draw(strip, o.y_label, {0.5 * strip.cols, 0.0}, s);
    cv::Mat turned;
    cv::rotate(strip, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
    const int y0 = area.y + (area.height - turned.rows) / 2;
    turned.copyTo(image(cv::Rect(gap, y0, turned.cols, turned.rows)));
  }
  if (!o.title.empty()) {
    TextStyle s = style.title;
    s.h_align = HAlign::kCenter;
    s.v_align = VAlign::kTop;
    text.draw(image, o.title, {area.x + 0.5 * area.width, double(gap)}, s);
  }
}

// The series' lines, then their markers on top, then the highlights' rings.
void drawSeries(cv::Mat& image, const PlotAxes& axes, const std::vector<PlotSeries>& series,
                const std::vector<PlotHighlight>& highlights, const PlotStyle& style) {
  const int count = static_cast<int>(series.size());
  for (int k = 0; k < count; ++k) {
    const PlotSeries& s = series[k];
    std::vector<cv::Point> run;
    auto flush = [&] {
      if (run.size() > 1)
        cv::polylines(image, run, false, bgrScalar(s.color), lineWidthOf(style, count, k),
                      cv::LINE_AA, kShift);
      run.clear();
    };
    for (const Eigen::Vector2d& p : s.points) {
      if (finite(p)) {
        run.push_back(fixedPoint(axes.toPixel(p)));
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
        cv::circle(image, fixedPoint(axes.toPixel(p)),
                   markerRadiusOf(style, count, k) * (1 << kShift), bgrScalar(s.color), cv::FILLED,
                   cv::LINE_AA, kShift);
  }
  const int ring_radius = ringRadius(style, count);
  for (const PlotHighlight& h : highlights)
    if (finite(h.point))
      cv::circle(image, fixedPoint(axes.toPixel(h.point)), ring_radius * (1 << kShift),
                 bgrScalar(h.color), std::max(2, style.line_width + 1), cv::LINE_AA, kShift);
}

// The squares the markers and the rings cover, which labels keep off.
std::vector<cv::Rect> markerSquares(const PlotAxes& axes, const std::vector<PlotSeries>& series,
                                    const std::vector<PlotHighlight>& highlights,
                                    const PlotStyle& style) {
  const int count = static_cast<int>(series.size());
  std::vector<cv::Rect> taken;
  auto takeDisc = [&](const Eigen::Vector2d& p, int radius) {
    const cv::Point2d c = axes.toPixel(p);
    taken.emplace_back(static_cast<int>(c.x) - radius, static_cast<int>(c.y) - radius,
                       2 * radius + 1, 2 * radius + 1);
  };
  for (int k = 0; k < count; ++k)
    if (series[k].markers)
      for (const Eigen::Vector2d& p : series[k].points)
        if (finite(p)) takeDisc(p, markerRadiusOf(style, count, k));
  for (const PlotHighlight& h : highlights)
    if (finite(h.point)) takeDisc(h.point, ringRadius(style, count));
  return taken;
}

// The legend box of size `box` in corner `c` of the plotting area, `inset` pixels in.
cv::Rect legendBoxAt(LegendCorner c, const cv::Rect& area, const cv::Size& box, int inset) {
  const bool at_right = c == LegendCorner::kTopRight || c == LegendCorner::kBottomRight;
  const bool at_top = c == LegendCorner::kTopLeft || c == LegendCorner::kTopRight;
  return cv::Rect(at_right ? area.x + area.width - inset - box.width : area.x + inset,
                  at_top ? area.y + inset : area.y + area.height - inset - box.height, box.width,
                  box.height);
}

// The corner where the legend box would hide the fewest markers, rings (`taken`) and points
// along the lines; ties go to the first of top right, top left, bottom right, bottom left.
LegendCorner leastCoveringCorner(const PlotAxes& axes, const std::vector<PlotSeries>& series,
                                 const std::vector<cv::Rect>& taken, const PlotStyle& style,
                                 const cv::Size& box, int inset) {
  const int line_width = style.line_width;
  std::vector<cv::Rect> covered = taken;
  for (const PlotSeries& s : series)
    for (size_t i = 1; i < s.points.size(); ++i)
      if (finite(s.points[i - 1]) && finite(s.points[i]))
        for (int t = 0; t <= 16; ++t) {
          const cv::Point2d p =
              axes.toPixel(s.points[i - 1] + (s.points[i] - s.points[i - 1]) * (t / 16.0));
          covered.emplace_back(static_cast<int>(p.x) - line_width,
                               static_cast<int>(p.y) - line_width, 2 * line_width + 1,
                               2 * line_width + 1);
        }
  LegendCorner where = LegendCorner::kAuto;
  int fewest = -1;
  for (LegendCorner c : {LegendCorner::kTopRight, LegendCorner::kTopLeft,
                         LegendCorner::kBottomRight, LegendCorner::kBottomLeft}) {
    const cv::Rect r = legendBoxAt(c, axes.area, box, inset);
    int hidden = 0;
    for (const cv::Rect& spot : covered) hidden += !(r & spot).empty();
    if (fewest < 0 || hidden < fewest) {
      fewest = hidden;
      where = c;
    }
  }
  return where;
}

// The legend box, one row per labelled series, in its corner; labels keep off it (`taken`).
void drawLegend(cv::Mat& image, const PlotAxes& axes, const std::vector<PlotSeries>& series,
                const PlotStyle& style, const LinePlotOptions& o, TextRenderer& text,
                std::vector<cv::Rect>& taken) {
  std::vector<const PlotSeries*> entries;
  for (const PlotSeries& s : series)
    if (!s.label.empty()) entries.push_back(&s);
  if (entries.empty()) return;
  const double size = style.size;
  const int gap = style.gap;
  const int sample = static_cast<int>(std::lround(2.2 * size));
  int widest = 0;
  for (const PlotSeries* s : entries)
    widest = std::max(widest, text.measure(s->label, style.label).width);
  const int row_height = static_cast<int>(std::lround(1.5 * size));
  const cv::Size box(gap + sample + gap + widest + gap,
                     gap + row_height * static_cast<int>(entries.size()) + gap / 2);
  const int inset = gap;
  const LegendCorner where = o.legend == LegendCorner::kAuto
                                 ? leastCoveringCorner(axes, series, taken, style, box, inset)
                                 : o.legend;
  const cv::Rect legend_rect = legendBoxAt(where, axes.area, box, inset);
  const cv::Point corner = legend_rect.tl();
  cv::rectangle(image, legend_rect, bgrScalar(o.background), cv::FILLED);
  cv::rectangle(image, legend_rect, bgrScalar(style.grid_rgb * 0.5f + o.ink * 0.5f), 1);
  taken.push_back(legend_rect);
  for (size_t k = 0; k < entries.size(); ++k) {
    const double y = corner.y + gap + (k + 0.5) * row_height;
    const cv::Point2d a(corner.x + gap, y), b(corner.x + gap + sample, y);
    const cv::Scalar colour = bgrScalar(entries[k]->color);
    cv::line(image, fixedPoint(a), fixedPoint(b), colour, style.line_width, cv::LINE_AA, kShift);
    if (entries[k]->markers)
      cv::circle(image, fixedPoint(0.5 * (a + b)), style.marker_radius * (1 << kShift), colour,
                 cv::FILLED, cv::LINE_AA, kShift);
    TextStyle s = style.label;
    s.v_align = VAlign::kMiddle;
    text.draw(image, entries[k]->label, {b.x + gap, y}, s);
  }
}

// The labels beside points: the highlights' first (they matter most), then the series' point
// labels, each where it overlaps nothing in `taken` (else left out) and then taken too.
void drawPointLabels(cv::Mat& image, const PlotAxes& axes, const std::vector<PlotSeries>& series,
                     const std::vector<PlotHighlight>& highlights, const PlotStyle& style,
                     TextRenderer& text, std::vector<cv::Rect>& taken) {
  const int count = static_cast<int>(series.size());
  for (const PlotHighlight& h : highlights) {
    if (h.label.empty() || !finite(h.point)) continue;
    TextStyle s = style.label;
    s.face = FontFace::kBold;
    s.color = h.color;
    s.v_align = VAlign::kTop;
    cv::Rect r;
    if (placeLabel(text.measure(h.label, s), axes.toPixel(h.point), ringRadius(style, count) + 2,
                   axes.area, taken, &r)) {
      text.draw(image, h.label, {double(r.x), double(r.y)}, s);
      taken.push_back(r);
    }
  }
  for (int k = 0; k < count; ++k) {
    const PlotSeries& s = series[k];
    if (s.point_labels.size() != s.points.size()) continue;
    TextStyle point_style = style.point_label;
    point_style.color = 0.75f * s.color;
    point_style.v_align = VAlign::kTop;
    for (size_t i = 0; i < s.points.size(); ++i) {
      if (s.point_labels[i].empty() || !finite(s.points[i])) continue;
      cv::Rect r;
      if (placeLabel(text.measure(s.point_labels[i], point_style), axes.toPixel(s.points[i]),
                     markerRadiusOf(style, count, k) + 2, axes.area, taken, &r)) {
        text.draw(image, s.point_labels[i], {double(r.x), double(r.y)}, point_style);
        taken.push_back(r);
      }
    }
  }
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
  const PlotStyle style = plotStyle(o);
  fitRanges(series, highlights, o, plot.axes);
  const AxisTicks x_ticks = axisTicks(plot.axes.x_range, o.target_ticks);
  const AxisTicks y_ticks = axisTicks(plot.axes.y_range, o.target_ticks);
  plot.axes.area = plotArea(o, style, x_ticks, y_ticks, text);
  drawTicks(plot.image, plot.axes, x_ticks, y_ticks, style, o, text);
  drawAxisLabels(plot.image, plot.axes.area, style, o, text);
  drawSeries(plot.image, plot.axes, series, highlights, style);
  // Labels keep off the markers, the rings and the legend.
  std::vector<cv::Rect> taken = markerSquares(plot.axes, series, highlights, style);
  drawLegend(plot.image, plot.axes, series, style, o, text, taken);
  drawPointLabels(plot.image, plot.axes, series, highlights, style, text, taken);
  return plot;
}

}  // namespace dk::render
