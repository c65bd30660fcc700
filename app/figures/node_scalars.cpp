#include "app/figures/node_scalars.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "app/figures/figure_style.h"
#include "app/figures/figure_text.h"
#include "render/scene/colormaps.h"

namespace dk {

render::Colors vertexColors(const ObjectDisplay& d, const NodeScalar& scalar) {
  return mapThroughBar(carryToVertices(d, scalar.node_values), scalar.color_bar);
}

NodeScalar fitDistanceScalar(const Analysis& a) {
  const MwsModel& model = a.model;
  const int n = model.nodeCount();
  NodeScalar out;
  out.node_values.resize(n);
  for (int i = 0; i < n; ++i) out.node_values[i] = model.fit.node_distance[static_cast<size_t>(i)];
  out.color_bar.colormap = render::Colormap::kViridis;
  out.color_bar.range = {0.0, std::max(model.fit.quality.max_distance, 0.01)};
  out.color_bar.label = "fit distance (unit)";
  return out;
}

std::optional<NodeScalar> coneCurvatureScalar(const Analysis& a, int order) {
  const Eigen::MatrixXd& cc = a.model.cone_curvature;
  if (order < 1 || order > cc.cols()) return std::nullopt;
  NodeScalar out;
  out.node_values = cc.col(order - 1);
  const Eigen::VectorXd& values = out.node_values;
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
  out.color_bar.colormap = render::Colormap::kDiverging;
  out.color_bar.range = {-limit, limit};
  out.color_bar.label = "CC" + subscript(order) + " (rad)";
  std::vector<double> sorted(values.data(), values.data() + values.size());
  std::sort(sorted.begin(), sorted.end());
  if (!sorted.empty())
    out.summary = "over TR's nodes: min " + fixedText(sorted.front(), 3) + ", median " +
                  fixedText(sorted[sorted.size() / 2], 3) + ", max " + fixedText(sorted.back(), 3) +
                  "; convex > 0 red, concave < 0 blue";
  return out;
}

}  // namespace dk
