#include "app/figures/pr_curve_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/util/number_text.h"
#include "render/scene/colormaps.h"

namespace dk {

namespace {

// a, b, c and the grid as given, to three decimals at most ("3.9", "0.5", "10").
std::string shortNumber(double v) { return significantDigits(std::round(v * 1000.0) / 1000.0, 6); }

std::string triple(const QualitySetting& s) {
  return shortNumber(s.a) + ", " + shortNumber(s.b) + ", " + shortNumber(s.c);
}

// A setting under which the planner returned no pair (c = 0 makes every F zero) has no
// precision or recall: a gap in its curve.
Eigen::Vector2d prPoint(const PrecisionRecall& c) {
  if (c.tp + c.fp + c.fn == 0) return Eigen::Vector2d::Constant(std::nan(""));
  return {c.recall(), c.precision()};
}

}  // namespace

render::LinePlot drawPrCurves(const EvalResult& r, const EvalOptions& o, render::TextRenderer& text,
                              const cv::Size& size) {
  const char* names[3] = {"a", "b", "c"};
  const char* factors[3] = {"F\u03b1", "F\u03c7", "F\u03c1"};
  std::vector<render::PlotSeries> series;
  for (int k = 0; k < 3; ++k) {
    const std::vector<SettingFigures>& curve = r.selection.curves[k];
    if (curve.empty()) continue;
    render::PlotSeries s;
    // What the other two parameters were held at along this curve.
    const QualitySetting& h = curve.front().setting;
    const double held[3] = {h.a, h.b, h.c};
    s.label = std::string(names[k]) + " (" + factors[k] + ") varies;";
    for (int j = 0, listed = 0; j < 3; ++j)
      if (j != k)
        s.label += std::string(listed++ ? ", " : " ") + names[j] + " = " + shortNumber(held[j]);
    s.color = render::categoricalColor(k);
    for (const SettingFigures& f : curve) {
      s.points.push_back(prPoint(f.counts));
      const double v = k == 0 ? f.setting.a : k == 1 ? f.setting.b : f.setting.c;
      // Label whole values only; the rest would crowd the plot.
      s.point_labels.push_back(std::abs(v - std::round(v)) < 1e-9
                                   ? std::string(names[k]) + "=" + shortNumber(v)
                                   : std::string());
    }
    series.push_back(std::move(s));
  }

  std::vector<render::PlotHighlight> highlights;
  const PrecisionRecall& best = r.selection.best.counts;
  highlights.push_back(
      {prPoint(best),
       "best (" + triple(r.selection.best.setting) + "): F = " + fixedDigits(best.fMeasure(), 2),
       {0.0f, 0.0f, 0.0f}});
  highlights.push_back(
      {prPoint(r.paper.counts),
       "paper (" + triple(r.paper.setting) + "): F = " + fixedDigits(r.paper.counts.fMeasure(), 2),
       {0.45f, 0.45f, 0.45f}});

  render::LinePlotOptions po;
  po.size = size;
  po.title = "Precision\u2013recall, a, b, c in [0, " + shortNumber(o.grid_max) + "] step " +
             shortNumber(o.grid_step) + " (" + std::to_string(r.objects.size()) +
             (r.objects.size() == 1 ? " object" : " objects") + ", top " +
             std::to_string(o.topK()) + " pairs each)";
  po.x_label = "recall";
  po.y_label = "precision";
  // Both axes start at 0 and end a little past the largest value shown (at least 0.1, at most
  // 1): poor figures are still readable, and the ticks say where they are.
  double max_x = 0.0, max_y = 0.0;
  for (const render::PlotSeries& s : series)
    for (const Eigen::Vector2d& p : s.points)
      if (std::isfinite(p.x())) {
        max_x = std::max(max_x, p.x());
        max_y = std::max(max_y, p.y());
      }
  for (const render::PlotHighlight& h : highlights)
    if (std::isfinite(h.point.x())) {
      max_x = std::max(max_x, h.point.x());
      max_y = std::max(max_y, h.point.y());
    }
  auto axis = [](double top) {
    const double end = std::clamp(1.15 * top, 0.1, 1.0);
    return render::ScalarRange{-0.03 * end, 1.03 * end};
  };
  po.x_range = axis(max_x);
  po.y_range = axis(max_y);
  return render::drawLinePlot(series, highlights, po, text);
}

}  // namespace dk
