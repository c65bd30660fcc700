// The input and the model TR: 01-input and 02-model.
#include <algorithm>
#include <cmath>
#include <string>

#include "app/figures/display_mesh.h"
#include "app/figures/figure_cameras.h"
#include "app/figures/figure_style.h"
#include "app/figures/figure_text.h"
#include "app/figures/node_scalars.h"
#include "app/figures/sheet_panels.h"

namespace dk {

namespace {

using Vec3 = Eigen::Vector3d;

// The counts, extent and format of the input mesh.
std::string inputCountsNote(const Analysis& a) {
  const Vec3 extent =
      (a.mesh_input.vertices.colwise().maxCoeff() - a.mesh_input.vertices.colwise().minCoeff())
          .transpose();
  return std::to_string(a.mesh_input.vertexCount()) + " vertices, " +
         std::to_string(a.mesh_input.triangleCount()) + " triangles (" + a.load.format +
         "); extent " + significantText(extent.x()) + " \u00d7 " + significantText(extent.y()) +
         " \u00d7 " + significantText(extent.z()) + " input units";
}

// Watertight or open, boundaries, genus and components.
std::string topologyNote(const MeshTopology& t) {
  std::string topology = t.watertight ? "watertight" : "open";
  if (t.boundary_edges > 0)
    topology += ", " + std::to_string(t.boundary_edges) + " boundary edges in " +
                std::to_string(t.boundary_loops) + " loops";
  if (t.genus) topology += ", genus " + std::to_string(*t.genus);
  topology +=
      ", " + std::to_string(t.components) + (t.components == 1 ? " component" : " components");
  return topology;
}

}  // namespace

Panel inputPanel(const Analysis& a, const ObjectDisplay& d) {
  Panel panel;
  panel.name = "01-input";
  panel.title = "Input: " + fileName(a.mesh_path);
  PanelView view = plainObjectView(d);
  // The input's own edges, where there are few enough to read.
  const TriangleMesh& m = a.mesh_unit;
  if (m.triangleCount() <= 4000) {
    for (const auto& [lower, higher] : uniqueEdges(m)) {
      render::Segment s;
      s.a = m.vertices.row(lower).transpose();
      s.b = m.vertices.row(higher).transpose();
      s.width = 1.0;
      s.color = inputWireColor();
      view.scene.segments.push_back(s);
    }
  }
  panel.views.push_back(std::move(view));
  panel.notes.push_back(inputCountsNote(a));
  panel.notes.push_back(topologyNote(a.topology));
  if (a.warnings.empty()) panel.notes.push_back("no warnings");
  for (const std::string& w : a.warnings) panel.warnings.push_back("\u26a0 " + w);
  return panel;
}

Panel modelPanel(const Analysis& a, const ObjectDisplay& d) {
  Panel panel;
  panel.name = "02-model";
  panel.title = "Model TR: TI imploded onto the object (Fig. 3)";
  const MwsModel& model = a.model;
  const FitQuality& q = model.fit.quality;
  const int n = model.nodeCount();
  const TriangleMesh tr = triangulatePatches(model.sphere, model.positions());
  // TR's vertices are its nodes: the node values colour them directly, without carrying.
  NodeScalar fit = fitDistanceScalar(a);
  fit.color_bar.label = "fit distance";  // the unit is in the notes
  render::Mesh mesh;
  mesh.vertices = tr.vertices;
  mesh.triangles = tr.triangles;
  mesh.vertex_colors = mapThroughBar(fit.node_values, fit.color_bar);
  PanelView view;
  view.scene.meshes.push_back(std::move(mesh));
  // The 3-connected graph: each node to its three neighbours.
  const double width = std::clamp(1.6 * std::sqrt(1280.0 / n), 0.5, 1.6);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      const int j = model.sphere.neighbors(i, k);
      if (i < j) {
        render::Segment s;
        s.a = nodePosition(a, i);
        s.b = nodePosition(a, j);
        s.width = width;
        s.color = modelWireColor();
        view.scene.segments.push_back(s);
      }
    }
  const double r = 0.4 * nodeSpacing(a);
  for (int i = 0; i < n; ++i) {
    if (model.fit.bridging[static_cast<size_t>(i)])
      view.scene.spheres.push_back({nodePosition(a, i), r, bridgingColor()});
    else if (model.fit.folded[static_cast<size_t>(i)])
      view.scene.spheres.push_back({nodePosition(a, i), r, foldedColor()});
  }
  view.camera = objectCamera(d);
  view.fit_points = model.positions();
  panel.views.push_back(std::move(view));
  panel.color_bar = fit.color_bar;
  panel.legend = {{foldedColor(), "folded: " + std::to_string(q.folded_nodes)},
                  {bridgingColor(), "bridging: " + std::to_string(q.bridging_nodes)}};
  panel.notes.push_back(
      std::to_string(n) + " nodes (level " + std::to_string(model.sphere.level) +
      "), fit distance (node to S): mean " + significantText(q.mean_distance) + ", max " +
      significantText(q.max_distance) +
      " unit = " + significantText(a.normalization.lengthToInput(q.max_distance)) + " input units");
  panel.notes.push_back("S to TR: mean " + significantText(q.coverage_mean) + ", max " +
                        significantText(q.coverage_max) + " unit; spacing " +
                        significantText(q.spacing_mean) + " \u00b1 " +
                        fixedText(100 * q.spacing_spread, 0) + "%");
  return panel;
}

}  // namespace dk
