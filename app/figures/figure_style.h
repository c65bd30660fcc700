// The figures' palette: colours with one meaning in every panel, candidate and turntable, and
// scalars coloured as the colour bar that reads them.
#pragma once

#include <Eigen/Core>

#include "render/image/color_bar.h"
#include "render/scene/scene.h"

namespace dk {

render::Rgb contactColor();    ///< contact spheres P and Q (saturated red)
render::Rgb foldedColor();     ///< folded TR nodes (magenta)
render::Rgb bridgingColor();   ///< bridging TR nodes and their cells (red-orange)
render::Rgb objectColor();     ///< the object where nothing is mapped onto it
render::Rgb uncoveredColor();  ///< object parts TR does not reach (pale grey)

/// `color` moved towards white by `amount` in [0, 1].
render::Rgb lighten(const render::Rgb& color, float amount);
/// The i-th of six strong colours, repeating, for the kernel-pair panel's grasps.
render::Rgb pairColor(int i);

render::Rgb normalColor();        ///< contact normal arrows (blue)
render::Rgb pqLineColor();        ///< the line PQ between the contacts (near black)
render::Rgb gripperColor();       ///< the parallel gripper glyph (slate grey)
render::Rgb inputWireColor();     ///< the input mesh's edges over the plain object (dark)
render::Rgb modelWireColor();     ///< TR's 3-connected graph over the fit distance (light)
render::Rgb votedColor();         ///< TI nodes with votes in no kernel (grey)
render::Rgb unvotedColor();       ///< TI nodes without votes (near white)
render::Rgb lastCompleteColor();  ///< the last complete wave-front WF_jmax (black)
render::Rgb incompleteColor();    ///< the first incomplete wave-front (mid grey)
render::Rgb breakColor();         ///< its nodes of another label, breaking it (near black)

/// `values` as `bar` colours them: its colour map over its range, noneColor() for NaN. Colours
/// chosen this way and the bar drawn from it cannot disagree.
render::Colors mapThroughBar(const Eigen::VectorXd& values, const render::ColorBarOptions& bar);

/// One value as `bar` colours it.
render::Rgb mapThroughBar(double value, const render::ColorBarOptions& bar);

}  // namespace dk
