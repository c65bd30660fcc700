// Scalars of TR's nodes carried onto the object as per-vertex colours, with the colour bars that
// read them.
#pragma once

#include <optional>
#include <string>

#include "app/figures/object_display.h"
#include "app/pipeline/analysis.h"
#include "render/image/color_bar.h"
#include "render/scene/scene.h"

namespace dk {

/// A scalar carried onto the object as per-vertex colours, and the colour bar that reads them.
struct ScalarColoring {
  render::Colors vertex_colors;       ///< one row per display vertex; "none" colour where uncovered
  render::ColorBarOptions color_bar;  ///< colour map, range, label
  std::string summary;                ///< one line: min, median, max over TR's nodes; may be empty
};

/// CC_order carried onto the object in diverging colours over +-(98th percentile of |CC|), as
/// 06/07/08-cone-curvature-J show it; nullopt if that order was not computed.
std::optional<ScalarColoring> coneCurvatureColoring(const Analysis& analysis,
                                                    const ObjectDisplay& display, int order);

/// The fit distance (node to S, unit frame) carried onto the object, viridis from 0 to the
/// largest (at least 0.01), as 02-model colours TR.
ScalarColoring fitDistanceColoring(const Analysis& analysis, const ObjectDisplay& display);

}  // namespace dk
