// The votes and the Direction Kernels, on TI and on the object: 03-votes, 04-kernels-sphere and
// 05-kernel-regions.
#include <algorithm>
#include <cmath>
#include <string>

#include "app/figures/figure_cameras.h"
#include "app/figures/figure_style.h"
#include "app/figures/figure_text.h"
#include "app/figures/kernel_palette.h"
#include "app/figures/kernel_regions.h"
#include "app/figures/sheet_panels.h"
#include "render/scene/colormaps.h"

namespace dk {

namespace {

using render::Rgb;
using Vec3 = Eigen::Vector3d;

// TI's cells (the triangles of G, one per TI node) in `cell_colors`, flat, with a thin
// wireframe in `wire_color` where the cells are large enough to show it.
render::Mesh sphereCells(const TessellatedSphere& ti, const render::Colors& cell_colors,
                         const Rgb& wire_color) {
  render::Mesh cells;
  cells.vertices = ti.primal.vertices;
  cells.triangles = ti.primal.triangles;
  cells.face_colors = cell_colors;
  cells.shading = render::Shading::kFlat;
  cells.wireframe_width = ti.nodeCount() <= 5120 ? 0.6f : 0.0f;
  cells.wireframe_color = wire_color;
  return cells;
}

// A view of a TI scene from the object view's direction or (`opposite`) from the far side.
PanelView sphereView(const render::Scene& scene, const ObjectDisplay& d, bool opposite,
                     double radius) {
  PanelView view;
  view.scene = scene;
  view.camera = sphereCamera(d, opposite, radius);
  view.caption = opposite ? "far side" : "as the object view";
  return view;
}

}  // namespace

Panel votesPanel(const Analysis& a, const ObjectDisplay& d) {
  Panel panel;
  panel.name = "03-votes";
  panel.title = "Votes g on TI (Figs. 4, 5b)";
  const TessellatedSphere& ti = a.model.sphere;
  const std::vector<int>& g = a.grasps.snr.votes;
  const int n = ti.nodeCount();
  const int g_max = g.empty() ? 1 : std::max(1, *std::max_element(g.begin(), g.end()));
  render::ColorBarOptions bar;
  bar.colormap = render::Colormap::kViridis;
  bar.range = {0.0, static_cast<double>(g_max)};
  bar.label = "votes g";
  // Each TI node is a triangle of G: its cell, coloured by g; a spike out of it as long as g.
  render::Scene scene;
  render::Colors cell_colors(n, 3);
  int voted = 0, arg_max = 0;
  for (int j = 0; j < n; ++j) {
    const int votes = g[static_cast<size_t>(j)];
    if (votes > g[static_cast<size_t>(arg_max)]) arg_max = j;
    const Rgb color = votes > 0 ? mapThroughBar(static_cast<double>(votes), bar) : unvotedColor();
    cell_colors.row(j) = color.transpose();
    if (votes <= 0) continue;
    ++voted;
    const double t = static_cast<double>(votes) / g_max;
    render::Segment spike;
    spike.a = ti.directions.row(j).transpose();
    spike.b = (1.0 + 0.28 * t) * spike.a;
    spike.width = 1.0 + 3.0 * std::sqrt(t);
    spike.color = color;
    scene.segments.push_back(spike);
  }
  scene.meshes.push_back(sphereCells(ti, cell_colors, Rgb(0.72f, 0.72f, 0.72f)));
  for (bool opposite : {false, true}) panel.views.push_back(sphereView(scene, d, opposite, 1.3));
  panel.color_bar = bar;
  panel.notes.push_back(
      "each TR node votes for the TI direction nearest its normal (\u00a72.2); "
      "\u03a3g = n = " +
      std::to_string(n));
  panel.notes.push_back(std::to_string(voted) + " of " + std::to_string(n) +
                        " TI nodes have votes; largest g = " + std::to_string(g_max) + " (node " +
                        std::to_string(arg_max) + ")");
  return panel;
}

Panel kernelSpherePanel(const Analysis& a, const ObjectDisplay& d) {
  Panel panel;
  panel.name = "04-kernels-sphere";
  panel.title = "Direction Kernels on TI (Fig. 5c)";
  const TessellatedSphere& ti = a.model.sphere;
  const SimplifiedNormalRepresentation& snr = a.grasps.snr;
  const int n = ti.nodeCount();
  const KernelPalette palette(a);
  render::Colors cell_colors(n, 3);
  for (int j = 0; j < n; ++j) {
    const int k = snr.ti_node_kernel[static_cast<size_t>(j)];
    const Rgb c = k >= 0                                  ? palette.color(k)
                  : snr.votes[static_cast<size_t>(j)] > 0 ? votedColor()
                                                          : unvotedColor();
    cell_colors.row(j) = c.transpose();
  }
  render::Scene scene;
  scene.meshes.push_back(sphereCells(ti, cell_colors, Rgb(0.6f, 0.6f, 0.6f)));
  // Arrows for the named kernels only: the others share one colour, their arrows would say
  // nothing but clutter.
  for (const DirectionKernel& k : snr.kernels) {
    if (!palette.named(k.id)) continue;
    render::Arrow arrow;
    arrow.origin = k.normal;
    arrow.direction = k.normal;
    arrow.length = 0.3;
    arrow.color = palette.color(k.id);
    arrow.shaft_radius = 0.012;
    scene.arrows.push_back(arrow);
  }
  for (bool opposite : {false, true}) {
    PanelView view = sphereView(scene, d, opposite, 1.32);
    const Vec3 to_eye = -view.camera.direction();
    for (int id : palette.namedKernels()) {
      const DirectionKernel& k = snr.kernels[static_cast<size_t>(id)];
      if (k.normal.dot(to_eye) < 0.25) continue;
      view.labels.push_back({1.36 * k.normal,
                             kernelName(k.id) + " " + percentText(k.amplitude_percent),
                             Rgb(0.1f, 0.1f, 0.1f)});
    }
    panel.views.push_back(std::move(view));
  }
  panel.legend = kernelLegend(a);
  panel.legend.emplace_back(votedColor(), "votes, no kernel");
  double total = 0;
  for (const DirectionKernel& k : snr.kernels) total += k.amplitude_percent;
  panel.notes.push_back(std::to_string(snr.kernels.size()) + " kernels hold " + percentText(total) +
                        " of the votes; amplitude m(k) in % of n (eq. 3), arrows: normals (eq. 4)");
  return panel;
}

Panel kernelRegionsPanel(const Analysis& a, const ObjectDisplay& d) {
  Panel panel;
  panel.name = "05-kernel-regions";
  panel.title = "Kernel regions on the object (Figs. 5d, 6b)";
  const render::Colors colors = kernelRegionColors(a, d);
  const std::vector<render::Segment> outlines = kernelRegionOutlines(a, d);
  const std::vector<SurfaceLabel> labels = kernelRegionLabels(a);
  for (bool opposite : {false, true}) {
    PanelView view = objectView(d, coloredObject(d, colors), opposite);
    view.scene.segments = outlines;
    view.labels = labelsFacing(labels, view.camera);
    view.caption = opposite ? "far side" : "front";
    panel.views.push_back(std::move(view));
  }
  panel.legend = kernelLegend(a);
  panel.legend.push_back({render::noneColor(), "no kernel"});
  if (d.uncovered_faces > 0) panel.legend.emplace_back(uncoveredColor(), "not reached by TR");
  int in_kernel = 0;
  for (int k : a.grasps.snr.node_kernel) in_kernel += k >= 0;
  panel.notes.push_back(std::to_string(a.grasps.snr.kernels.size()) + " kernels; " +
                        std::to_string(in_kernel) + " of " + std::to_string(a.model.nodeCount()) +
                        " TR nodes lie in a region (the others are never contacts)");
  return panel;
}

}  // namespace dk
