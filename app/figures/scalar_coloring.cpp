#include "app/figures/scalar_coloring.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "app/figures/figure_text.h"
#include "render/scene/colormaps.h"

namespace dk {

std::optional<ScalarColoring> coneCurvatureColoring(const Analysis& a, const ObjectDisplay& d,
                                                    int order) {
  const Eigen::MatrixXd& cc = a.model.cone_curvature;
  if (order < 1 || order > cc.cols()) return std::nullopt;
  ScalarColoring out;
  const Eigen::VectorXd values = cc.col(order - 1);
  // Colours span +-(98th percentile of |CC|): one spike must not wash out the rest.
  std::vector<double> magnitudes(static_cast<size_t>(values.size()));
  for (Eigen::Index i = 0; i < values.size(); ++i)
    magnitudes[static_cast<size_t>(i)] = std::abs(values[i]);
  double limit = 1e-6;
  if (!magnitudes.empty()) {
    const auto at =
        magnitudes.begin() + static_cast<std::ptrdiff_t>(0.98 * (magnitudes.size() - 1));
    std::nth_element(magnitudes.begin(), at, magnitudes.end());
    limit = std::max(limit, *at);
  }
  const render::ScalarRange range{-limit, limit};
  out.vertex_colors =
      render::mapScalars(render::Colormap::kDiverging, carryToVertices(d, values), range);
  render::ColorBarOptions bar;
  bar.colormap = render::Colormap::kDiverging;
  bar.range = range;
  bar.label = "CC" + subscript(order) + " (rad)";
  out.color_bar = bar;
  std::vector<double> sorted(values.data(), values.data() + values.size());
  std::sort(sorted.begin(), sorted.end());
  if (!sorted.empty())
    out.summary = "over TR's nodes: min " + fixedText(sorted.front(), 3) + ", median " +
                  fixedText(sorted[sorted.size() / 2], 3) + ", max " + fixedText(sorted.back(), 3) +
                  "; convex > 0 red, concave < 0 blue";
  return out;
}

ScalarColoring fitDistanceColoring(const Analysis& a, const ObjectDisplay& d) {
  const MwsModel& model = a.model;
  const int n = model.nodeCount();
  Eigen::VectorXd distance(n);
  for (int i = 0; i < n; ++i) distance[i] = model.fit.node_distance[static_cast<size_t>(i)];
  ScalarColoring out;
  const render::ScalarRange range{0.0, std::max(model.fit.quality.max_distance, 0.01)};
  out.vertex_colors =
      render::mapScalars(render::Colormap::kViridis, carryToVertices(d, distance), range);
  out.color_bar.colormap = render::Colormap::kViridis;
  out.color_bar.range = range;
  out.color_bar.label = "fit distance (unit)";
  out.summary = "fit distance node to S: mean " + significantText(model.fit.quality.mean_distance) +
                ", max " + significantText(model.fit.quality.max_distance) + " unit = " +
                significantText(a.normalization.lengthToInput(model.fit.quality.max_distance)) +
                " input units";
  return out;
}

}  // namespace dk
