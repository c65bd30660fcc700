// The input and the model TR: 01-input and 02-model.
#include <algorithm>
#include <cmath>
#include <string>

#include "app/figures/display_mesh.h"
#include "app/figures/figure_cameras.h"
#include "app/figures/figure_style.h"
#include "app/figures/figure_text.h"
#include "app/figures/fit_truth.h"
#include "app/figures/node_scalars.h"
#include "app/figures/sheet_panels.h"
#include "render/scene/colormaps.h"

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

namespace {

// The colour bar of 02-model: S's distance to TR in input units, read in node spacings too;
// it tops out at the farthest vertex, but never below half a spacing, so that a good fit (a
// sphere's sag between nodes) stays at the dark end instead of stretching over the map.
render::ColorBarOptions truncationBar(const Analysis& a, const ObjectDisplay& d) {
  const double spacing = nodeSpacing(a);
  const double farthest =
      d.vertex_model_distance.size() > 0 ? d.vertex_model_distance.maxCoeff() : 0.0;
  render::ColorBarOptions bar;
  bar.colormap = render::Colormap::kViridis;
  bar.range = {0.0, a.normalization.lengthToInput(std::max(farthest, 0.5 * spacing))};
  bar.label = "S to TR";  // the notes give the units: input units (node spacings)
  bar.second_scale = 1.0 / a.normalization.lengthToInput(spacing);
  bar.second_unit = " sp";
  return bar;
}

}  // namespace

Panel modelPanel(const Analysis& a, const ObjectDisplay& d) {
  Panel panel;
  panel.name = "02-model";
  panel.title = "Model TR over S: where TR misses S (Fig. 3)";
  const MwsModel& model = a.model;
  const FitQuality& q = model.fit.quality;
  const int n = model.nodeCount();
  // S, not TR, carries the colour: every node lies on S (its distance is ~1e-16), so only S's
  // distance to TR shows the parts the model cut off.
  const render::ColorBarOptions bar = truncationBar(a, d);
  Eigen::VectorXd distance_input(d.vertex_model_distance.size());
  for (Eigen::Index v = 0; v < distance_input.size(); ++v)
    distance_input[v] = a.normalization.lengthToInput(d.vertex_model_distance[v]);
  render::Mesh surface = d.mesh;
  surface.vertex_colors = mapThroughBar(distance_input, bar);
  PanelView view = objectView(d, std::move(surface));
  // TR's 3-connected graph, lifted off S by a twentieth of a spacing along the node normals so
  // that S does not hide the edges' chords where it bulges between nodes.
  const double spacing = nodeSpacing(a);
  const double width = std::clamp(1.6 * std::sqrt(1280.0 / std::max(n, 1)), 0.5, 1.6);
  auto lifted = [&](int i) { return Vec3(nodePosition(a, i) + 0.05 * spacing * nodeNormal(a, i)); };
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      const int j = model.sphere.neighbors(i, k);
      if (i < j) {
        render::Segment s;
        s.a = lifted(i);
        s.b = lifted(j);
        s.width = width;
        s.color = modelWireColor();
        view.scene.segments.push_back(s);
      }
    }
  // Bridging cells: TR's triangles with two or more bridging corners, the membrane spanning the
  // gap, in the bridging colour; every bridging node and folded node also as a marker, which
  // stays in sight through S.
  const auto bridging = [&](int i) { return model.fit.bridging[static_cast<size_t>(i)] != 0; };
  if (q.bridging_nodes > 0 && n >= 3) {
    const TriangleMesh tr = triangulatePatches(model.sphere, model.positions());
    render::Mesh cells;
    cells.vertices = tr.vertices;
    std::vector<int> kept;
    for (int t = 0; t < tr.triangleCount(); ++t) {
      int corners = 0;
      for (int c = 0; c < 3; ++c) corners += bridging(tr.triangles(t, c));
      if (corners >= 2) kept.push_back(t);
    }
    cells.triangles.resize(static_cast<Eigen::Index>(kept.size()), 3);
    for (size_t k = 0; k < kept.size(); ++k)
      cells.triangles.row(static_cast<Eigen::Index>(k)) = tr.triangles.row(kept[k]);
    cells.color = lighten(bridgingColor(), 0.35f);
    cells.shading = render::Shading::kFlat;
    if (!kept.empty()) view.scene.meshes.push_back(std::move(cells));
  }
  for (int i = 0; i < n; ++i) {
    if (bridging(i))
      view.markers.push_back({nodePosition(a, i), bridgingColor(), 0.6f});
    else if (model.fit.folded[static_cast<size_t>(i)])
      view.markers.push_back({nodePosition(a, i), foldedColor(), 0.6f});
  }
  panel.views.push_back(std::move(view));
  panel.color_bar = bar;
  panel.legend = {
      {foldedColor(), "folded nodes: " + std::to_string(q.folded_nodes)},
      {bridgingColor(), "bridging nodes and cells: " + std::to_string(q.bridging_nodes)},
      {modelWireColor(), "TR's graph"}};
  panel.notes.push_back(fitTruthText(fitTruth(a, &d)));
  panel.notes.push_back(
      "S coloured by its distance to TR, in input units (node spacings, sp): mean " +
      significantText(q.coverage_mean) + ", max " + significantText(q.coverage_max) +
      " unit; 1 node spacing = " + significantText(a.normalization.lengthToInput(spacing)) +
      " input units");
  panel.notes.push_back(std::to_string(n) + " nodes (level " + std::to_string(model.sphere.level) +
                        "); nodes to S: max " + significantText(q.max_distance) +
                        " unit; spacing " + significantText(q.spacing_mean) + " \u00b1 " +
                        fixedText(100 * q.spacing_spread, 0) + "%");
  return panel;
}

}  // namespace dk
