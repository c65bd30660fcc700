// The surface's shape around contacts: 06/07/08-cone-curvature-J and 09-safety-wavefronts.
#include <algorithm>
#include <cstdio>
#include <optional>
#include <string>

#include "app/figures/figure_cameras.h"
#include "app/figures/figure_style.h"
#include "app/figures/figure_text.h"
#include "app/figures/kernel_palette.h"
#include "app/figures/kernel_regions.h"
#include "app/figures/node_scalars.h"
#include "app/figures/safety_rings.h"
#include "app/figures/sheet_panels.h"
#include "render/scene/colormaps.h"

namespace dk {

namespace {

using render::Rgb;
using Vec3 = Eigen::Vector3d;

// A view facing the contact at `node`: the object with the contact's kernel region tinted, the
// other regions grey, its safety rings and the contact.
PanelView contactSafetyView(const Analysis& a, const ObjectDisplay& d, const Grasp& g, int node,
                            const render::ColorBarOptions& order_scale) {
  const int label = a.grasps.snr.node_kernel[static_cast<size_t>(node)];
  const KernelPalette palette(a);
  PanelView view;
  const render::Colors colors = kernelFaceColors(a, d, [&](int k) {
    return k == label ? lighten(palette.color(label), 0.4f) : Rgb(0.8f, 0.8f, 0.8f);
  });
  view.scene.meshes.push_back(coloredObject(d, colors));
  const double reach = addContactSafety(view.scene, a, node, 2.0, order_scale);
  const Vec3 normal = nodeNormal(a, node).normalized();
  view.camera = render::Camera(nodePosition(a, node), std::max(1.15 * reach, 3.0 * nodeSpacing(a)));
  view.camera.lookAlong(-normal, imageUpFor(normal, d.axes));
  const int jmax = a.grasps.safety.complete_order[static_cast<size_t>(node)];
  const double rho = a.grasps.safety.rho[static_cast<size_t>(node)];
  const bool surface = a.grasps.surface.computed;
  const double rho_surface = surface ? a.grasps.surface.rho[static_cast<size_t>(node)] : 0.0;
  view.caption = std::string(node == g.p ? "P" : "Q") + " (node " + std::to_string(node) + ", " +
                 kernelName(label) + "): j_max = " + std::to_string(jmax) +
                 ", \u03c1_wf = " + fixedText(rho, 3) +
                 (surface ? ", \u03c1_s = " + fixedText(rho_surface, 3) : std::string());
  return view;
}

}  // namespace

Panel coneCurvaturePanel(const Analysis& a, const ObjectDisplay& d, int order) {
  Panel panel;
  char name[32];
  std::snprintf(name, sizeof name, "%02d-cone-curvature-%d",
                order == 2   ? 6
                : order == 5 ? 7
                             : 8,
                order);
  panel.name = name;
  panel.title = "Cone curvature CC" + subscript(order) + " (Fig. 8)";
  const std::optional<NodeScalar> cc = coneCurvatureScalar(a, order);
  if (!cc) {
    panel.views.push_back(plainObjectView(d));
    panel.notes.push_back("CC" + subscript(order) + " was not computed (max order " +
                          std::to_string(a.model.cone_curvature.cols()) + ")");
    return panel;
  }
  render::Mesh mesh = d.mesh;
  mesh.vertex_colors = vertexColors(d, *cc);
  panel.views.push_back(objectView(d, std::move(mesh)));
  panel.color_bar = cc->color_bar;
  if (!cc->summary.empty()) panel.notes.push_back(cc->summary);
  if (d.uncovered_faces > 0) panel.legend.emplace_back(render::noneColor(), "not reached by TR");
  return panel;
}

Panel safetyWavefrontsPanel(const Analysis& a, const ObjectDisplay& d) {
  Panel panel;
  panel.name = "09-safety-wavefronts";
  panel.title = "Safety distance: complete wave-fronts (Fig. 9)";
  const auto& top = a.grasps.search.top;
  // Without a grasp, the wave-fronts of the closest rejected pair: they show why ρ is 0.
  std::optional<RejectedPair> closest;
  if (top.empty()) {
    closest = d.closest_rejected;
    if (!closest) {
      panel.views.push_back(plainObjectView(d));
      panel.notes.push_back(noGraspNote(a));
      return panel;
    }
  }
  const Grasp& g = top.empty() ? closest->pair : top.front();
  const int max_order = largerCompleteOrder(a, g);
  const render::ColorBarOptions order_scale = safetyOrderScale(max_order);
  for (int node : {g.p, g.q}) {
    PanelView view = contactSafetyView(a, d, g, node, order_scale);
    view.caption = "zoomed on " + view.caption;
    panel.views.push_back(std::move(view));
  }
  if (closest) {
    panel.title = "Closest pair's wave-fronts (Fig. 9)";
    panel.notes.push_back(noGraspNote(a));
    panel.notes.push_back(rejectedPairNote(a, *closest));
  }
  panel.color_bar = safetyOrderBar(max_order);
  panel.legend = {{lastCompleteColor(), "WF_jmax: last complete"},
                  {incompleteColor(), "first incomplete"},
                  {breakColor(), "its nodes of another label"},
                  {contactColor(), "contact"}};
  const bool surface = a.grasps.surface.computed;
  panel.notes.push_back(
      std::string(closest ? "closest pair" : "best grasp") +
      ": WF_j complete when all its nodes carry the contact's kernel; \u03c1_wf = "
      "distance to WF_jmax (unit frame)" +
      (surface ? "; \u03c1_s = radius on S within which its normal stays in " +
                     fixedText(a.grasps.surface.cone_degrees, 1) + "\u00b0 of the kernel's"
               : std::string()));
  panel.notes.push_back(
      "F reads \u03c1_" +
      std::string(a.grasp_options.contact.rho == RhoSource::kSurface ? "s" : "wf") +
      ": \u03c1(P,Q) = " + fixedText(g.quality.features.rho, 3) + " = " +
      significantText(a.normalization.lengthToInput(g.quality.features.rho)) + " input units");
  return panel;
}

}  // namespace dk
