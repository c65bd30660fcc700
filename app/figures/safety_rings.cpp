#include "app/figures/safety_rings.h"

#include <algorithm>
#include <cmath>
#include <span>
#include <utility>
#include <vector>

#include "app/figures/figure_style.h"
#include "app/figures/object_display.h"
#include "core/model/wave_fronts.h"

namespace dk {

namespace {

using render::Rgb;
using Vec3 = Eigen::Vector3d;

// The wave-fronts of a contact up to the first incomplete one (spec §8 (vi)).
struct SafetyRings {
  std::vector<std::vector<int>> layers;  // layers[j - 1] = WF_j
  int complete = 0;                      // j_max
};

SafetyRings safetyRings(const Analysis& a, int node) {
  SafetyRings rings;
  rings.complete = a.grasps.safety.complete_order[static_cast<size_t>(node)];
  WaveFrontWalker walker(a.model.sphere.neighbors);
  walker.walk(node, [&](int order, std::span<const int> layer) {
    rings.layers.emplace_back(layer.begin(), layer.end());
    return order <= rings.complete;
  });
  return rings;
}

// The nodes of one wave-front in angular order around the contact (the graph has no edges
// inside a layer, so the ring is drawn through its nodes in that order).
std::vector<int> ringOrder(const Analysis& a, int center, const std::vector<int>& layer) {
  const Vec3 p = nodePosition(a, center);
  const Vec3 n = nodeNormal(a, center).normalized();
  Eigen::Index axis = 0;
  n.cwiseAbs().minCoeff(&axis);
  const Vec3 e1 = Vec3::Unit(axis).cross(n).normalized();
  const Vec3 e2 = n.cross(e1);
  std::vector<std::pair<double, int>> angles;
  for (int node : layer) {
    const Vec3 r = nodePosition(a, node) - p;
    angles.push_back({std::atan2(r.dot(e2), r.dot(e1)), node});
  }
  std::sort(angles.begin(), angles.end());
  std::vector<int> ordered;
  for (const auto& [angle, node] : angles) ordered.push_back(node);
  return ordered;
}

}  // namespace

int largerCompleteOrder(const Analysis& a, const Grasp& g) {
  const auto& complete_order = a.grasps.safety.complete_order;
  return std::max(complete_order[static_cast<size_t>(g.p)],
                  complete_order[static_cast<size_t>(g.q)]);
}

render::ColorBarOptions safetyOrderScale(int max_order) {
  render::ColorBarOptions scale;
  scale.colormap = render::Colormap::kViridis;
  scale.range = {1.0, static_cast<double>(max_order)};
  scale.label = "order j";
  scale.target_ticks = std::min(max_order, 6);
  return scale;
}

std::optional<render::ColorBarOptions> safetyOrderBar(int max_order) {
  if (max_order < 2) return std::nullopt;  // WF_1 ... WF_jmax-1 in viridis; WF_jmax is black
  return safetyOrderScale(max_order);
}

double addSafetyRings(render::Scene& scene, const Analysis& a, int node, double line_px,
                      bool show_breaks, const render::ColorBarOptions& order_scale) {
  const SafetyRings rings = safetyRings(a, node);
  const double lift = 0.3 * nodeSpacing(a);
  const int label = a.grasps.snr.node_kernel[static_cast<size_t>(node)];
  const int jmax = rings.complete;
  auto lifted = [&](int m) {
    return Vec3(nodePosition(a, m) + lift * nodeNormal(a, m).normalized());
  };
  double reach = 0;
  for (size_t i = 0; i < rings.layers.size(); ++i) {
    const int order = static_cast<int>(i) + 1;
    const std::vector<int> ring = ringOrder(a, node, rings.layers[i]);
    for (int m : ring) reach = std::max(reach, (nodePosition(a, m) - nodePosition(a, node)).norm());
    const bool complete = order <= jmax;
    if (!complete && !show_breaks) continue;
    // An order below jmax lies inside the scale: jmax is at most the scale's end.
    const Rgb color = !complete       ? incompleteColor()
                      : order == jmax ? lastCompleteColor()
                                      : mapThroughBar(static_cast<double>(order), order_scale);
    const double width = order == jmax ? 2.2 * line_px : (complete ? line_px : 0.6 * line_px);
    for (size_t k = 0; k < ring.size() && ring.size() > 1; ++k) {
      render::Segment s;
      s.a = lifted(ring[k]);
      s.b = lifted(ring[(k + 1) % ring.size()]);
      s.width = width;
      s.color = color;
      scene.segments.push_back(s);
    }
    if (!complete) {
      for (int m : ring)
        if (a.grasps.snr.node_kernel[static_cast<size_t>(m)] != label)
          scene.spheres.push_back({lifted(m), 0.22 * nodeSpacing(a), breakColor()});
    }
  }
  return reach;
}

double addContactSafety(render::Scene& scene, const Analysis& a, int node, double line_px,
                        const render::ColorBarOptions& order_scale) {
  const double reach = addSafetyRings(scene, a, node, line_px, true, order_scale);
  scene.spheres.push_back({nodePosition(a, node), 0.3 * nodeSpacing(a), contactColor()});
  return reach;
}

std::optional<render::ColorBarOptions> addSafetyLayer(render::Scene& scene, const Analysis& a,
                                                      double line_px) {
  const auto& top = a.grasps.search.top;
  if (top.empty()) return std::nullopt;
  const Grasp& g = top.front();
  const int max_order = largerCompleteOrder(a, g);
  const render::ColorBarOptions order_scale = safetyOrderScale(max_order);
  for (int node : {g.p, g.q}) addContactSafety(scene, a, node, line_px, order_scale);
  return safetyOrderBar(max_order);
}

}  // namespace dk
