// Scalars of TR's nodes as the figures colour them: the values and one colour bar (map, range,
// label) that both colours them and reads them, so that the colours and the bar cannot part.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "app/figures/object_display.h"
#include "app/pipeline/analysis.h"
#include "render/image/color_bar.h"
#include "render/scene/scene.h"

namespace dk {

/// A scalar per TR node and the colour bar that colours and reads it.
struct NodeScalar {
  Eigen::VectorXd node_values;        ///< one per TR node
  render::ColorBarOptions color_bar;  ///< colour map, range, label: the colours follow it
  std::string summary;                ///< one line: min, median, max over TR's nodes; may be empty
};

/// `scalar` carried onto the object: one colour per display vertex, noneColor() where TR does
/// not reach.
render::Colors vertexColors(const ObjectDisplay& display, const NodeScalar& scalar);

/// The fit distance node to S (unit frame), viridis from 0 to the largest (at least 0.01), as
/// 02-model colours TR and the turntable's fit layer the object. No summary.
NodeScalar fitDistanceScalar(const Analysis& analysis);

/// CC_order in diverging colours over +-(98th percentile of |CC|), with its summary, as
/// 06/07/08-cone-curvature-J show it; nullopt if that order was not computed.
std::optional<NodeScalar> coneCurvatureScalar(const Analysis& analysis, int order);

}  // namespace dk
