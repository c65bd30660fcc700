// The safety wave-fronts around a contact as the figures draw them (Fig. 9): WF_1 ... WF_jmax
// coloured by order, the last complete one marked, and the first incomplete one with the nodes
// that break it.
#pragma once

#include <optional>

#include "app/pipeline/analysis.h"
#include "render/image/color_bar.h"
#include "render/scene/scene.h"

namespace dk {

/// The larger j_max of grasp `grasp`'s two contacts: where their rings' colour scale ends, so
/// that both contacts share one.
int largerCompleteOrder(const Analysis& analysis, const Grasp& grasp);

/// The rings' colours by order: viridis over WF_1 ... WF_max_order, labelled "order j".
render::ColorBarOptions safetyOrderScale(int max_order);

/// safetyOrderScale as a colour bar, nullopt below 2 (WF_jmax itself is black, not on the bar).
std::optional<render::ColorBarOptions> safetyOrderBar(int max_order);

/// Adds WF_1 ... WF_jmax around TR node `node` to `scene`, coloured through `order_scale`,
/// WF_jmax thick and black, lines `line_px` wide; with `show_breaks` also the first incomplete
/// front, its nodes of another label as dark spheres. The rings are lifted off the surface
/// along the node normals so that they are not lost in it. Returns the radius they reach.
double addSafetyRings(render::Scene& scene, const Analysis& analysis, int node, double line_px,
                      bool show_breaks, const render::ColorBarOptions& order_scale);

/// addSafetyRings with the breaks shown, and the contact at `node` as a sphere, as
/// 09-safety-wavefronts draws each contact. Returns the radius the rings reach.
double addContactSafety(render::Scene& scene, const Analysis& analysis, int node, double line_px,
                        const render::ColorBarOptions& order_scale);

/// Adds the best grasp's safety wave-fronts to `scene` as 09-safety-wavefronts draws them
/// around each contact (addContactSafety on both), lines `line_px` wide. Returns the colour bar
/// of the orders (nullopt when j_max < 2); adds nothing without a grasp.
std::optional<render::ColorBarOptions> addSafetyLayer(render::Scene& scene,
                                                      const Analysis& analysis, double line_px);

}  // namespace dk
