#include "app/figures/turntable_layers.h"

#include <algorithm>
#include <cstdio>
#include <optional>

#include "app/figures/figure_style.h"
#include "app/figures/figure_text.h"
#include "app/figures/grasp_pose.h"
#include "app/figures/kernel_regions.h"
#include "app/figures/node_scalars.h"
#include "app/figures/safety_rings.h"
#include "core/util/errors.h"

namespace dk {

namespace {

// Highest cone curvature order a layer may name; the analysis computes 10 unless told more.
constexpr int kMaxLayerConeOrder = 20;

std::string format(const char* pattern, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, value);
  return buffer;
}

bool colorsObject(TurntableLayerKind kind) {
  return kind == TurntableLayerKind::kKernels || kind == TurntableLayerKind::kConeCurvature ||
         kind == TurntableLayerKind::kFit;
}

TurntableLayer parseOne(const std::string& name) {
  if (name == "kernels") return {TurntableLayerKind::kKernels, 0, name};
  if (name == "fit") return {TurntableLayerKind::kFit, 0, name};
  if (name == "grasp") return {TurntableLayerKind::kGrasp, 0, name};
  if (name == "safety") return {TurntableLayerKind::kSafety, 0, name};
  if (name.rfind("cc:", 0) == 0) {
    const std::string digits = name.substr(3);
    const bool numeric =
        !digits.empty() && digits.size() <= 3 &&
        std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; });
    const int order = numeric ? std::stoi(digits) : 0;
    if (order < 1 || order > kMaxLayerConeOrder)
      throw OptionError("turntable.layers",
                        ": '" + name + "': the cone curvature order J of cc:J must be in [1, " +
                            std::to_string(kMaxLayerConeOrder) + "]");
    return {TurntableLayerKind::kConeCurvature, order, "cc:" + std::to_string(order)};
  }
  throw OptionError("turntable.layers",
                    ": unknown layer '" + name + "' (layers: kernels, cc:J, fit, grasp, safety)");
}

}  // namespace

std::vector<std::string> defaultTurntableLayers() { return {"kernels", "grasp"}; }

std::vector<TurntableLayer> parseTurntableLayers(const std::vector<std::string>& names) {
  std::vector<std::string> split;
  for (const std::string& list : names) {
    size_t start = 0;
    while (start <= list.size()) {
      size_t end = list.find(',', start);
      if (end == std::string::npos) end = list.size();
      std::string item = list.substr(start, end - start);
      item.erase(0, item.find_first_not_of(' '));
      item.erase(item.find_last_not_of(' ') + 1);
      if (item.empty())
        throw OptionError("turntable.layers", ": empty layer name in '" + list + "'");
      split.push_back(item);
      start = end + 1;
    }
  }
  if (split.empty()) split = defaultTurntableLayers();
  std::vector<TurntableLayer> layers;
  std::string surface;  // the layer that colours the object, if any yet
  for (const std::string& name : split) {
    const TurntableLayer layer = parseOne(name);
    if (std::any_of(layers.begin(), layers.end(),
                    [&](const TurntableLayer& l) { return l.name == layer.name; }))
      continue;
    layers.push_back(layer);
    if (colorsObject(layer.kind)) {
      if (!surface.empty())
        throw OptionError("turntable.layers",
                          ": '" + surface + "' and '" + layer.name +
                              "' both colour the object; choose one of kernels, cc:J, fit");
      surface = layer.name;
    }
  }
  return layers;
}

TurntableScene buildTurntableScene(const Analysis& a, const ObjectDisplay& d,
                                   const std::vector<TurntableLayer>& layers) {
  TurntableScene out;
  std::vector<std::string> names;
  std::vector<std::string>& details = out.details;
  render::Mesh object = d.mesh;
  object.color = objectColor();
  std::vector<render::Points> extra_fit;
  std::optional<render::ColorBarOptions> safety_bar;
  const auto& top = a.grasps.search.top;
  // A scalar layer: the object's vertices in its colours, its colour bar in the caption.
  const auto colorObjectBy = [&](const NodeScalar& scalar) {
    object.vertex_colors = vertexColors(d, scalar);
    out.color_bars.push_back(scalar.color_bar);
  };
  for (const TurntableLayer& layer : layers) {
    switch (layer.kind) {
      case TurntableLayerKind::kKernels: {
        object.face_colors = kernelRegionColors(a, d);
        for (render::Segment& s : kernelRegionOutlines(a, d)) out.scene.segments.push_back(s);
        out.labels = kernelRegionLabels(a);
        names.push_back("kernel regions");
        std::string text = std::to_string(a.grasps.snr.kernels.size()) + " kernels";
        const auto& kernels = a.grasps.snr.kernels;
        for (size_t k = 0; k < std::min<size_t>(3, kernels.size()); ++k)
          text += (k == 0 ? ": k" : ", k") + std::to_string(kernels[k].id) + " " +
                  format("%.0f%%", kernels[k].amplitude_percent);
        if (kernels.size() > 3) text += ", \u2026";
        details.push_back(text);
        break;
      }
      case TurntableLayerKind::kConeCurvature: {
        const std::optional<NodeScalar> cc = coneCurvatureScalar(a, layer.order);
        if (!cc)
          throw OptionError("turntable.layers", layer.name +
                                                    ": cone curvature was computed up to order " +
                                                    std::to_string(a.model.cone_curvature.cols()));
        colorObjectBy(*cc);
        names.push_back("cone curvature CC" + subscript(layer.order));
        details.push_back("CC" + subscript(layer.order) +
                          " carried from TR: convex > 0 red, concave < 0 blue");
        break;
      }
      case TurntableLayerKind::kFit: {
        colorObjectBy(fitDistanceScalar(a));
        names.push_back("fit distance");
        const FitQuality& q = a.model.fit.quality;
        details.push_back("fit distance node to S: mean " + format("%.3g", q.mean_distance) +
                          ", max " + format("%.3g", q.max_distance) + " (unit frame)");
        break;
      }
      case TurntableLayerKind::kGrasp: {
        names.push_back("best grasp");
        if (top.empty()) {
          details.push_back(noGraspNote(a));
          break;
        }
        const GraspLayer grasp = addGraspLayer(out.scene, a, d, 1, false);
        extra_fit.push_back(grasp.fit_points);
        const double width = a.normalization.lengthToInput((grasp.q_unit - grasp.p_unit).norm());
        details.push_back("best grasp F = " + format("%.3f", top.front().quality.quality) +
                          ", |PQ| = " + format("%.3g", width) +
                          " input units; contacts red, normals blue, gripper opened");
        break;
      }
      case TurntableLayerKind::kSafety: {
        names.push_back("safety wave-fronts");
        if (top.empty()) {
          details.push_back("no grasp: no safety wave-fronts");
          break;
        }
        if (const auto bar = addSafetyLayer(out.scene, a, 2.0)) safety_bar = bar;
        const auto& order = a.grasps.safety.complete_order;
        details.push_back("safety rings at P, Q: j_max " +
                          std::to_string(order[static_cast<size_t>(top.front().p)]) + ", " +
                          std::to_string(order[static_cast<size_t>(top.front().q)]) +
                          "; by order in viridis, the last complete black");
        break;
      }
    }
  }
  // One colour bar: the surface layer's, else the safety rings' orders.
  if (out.color_bars.empty() && safety_bar) out.color_bars.push_back(*safety_bar);
  out.scene.meshes.insert(out.scene.meshes.begin(), std::move(object));
  Eigen::Index rows = d.fit_points.rows();
  for (const render::Points& p : extra_fit) rows += p.rows();
  out.fit_points.resize(rows, 3);
  out.fit_points.topRows(d.fit_points.rows()) = d.fit_points;
  Eigen::Index row = d.fit_points.rows();
  for (const render::Points& p : extra_fit) {
    out.fit_points.middleRows(row, p.rows()) = p;
    row += p.rows();
  }
  out.title = fileName(a.mesh_path);
  for (size_t i = 0; i < names.size(); ++i) out.title += (i == 0 ? "  \u00b7  " : " + ") + names[i];
  return out;
}

}  // namespace dk
