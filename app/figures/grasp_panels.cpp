// The grasps: 10-best-grasp, 11-kernel-pairs, 12-ranking and the candidates' pictures.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>

#include "app/figures/figure_cameras.h"
#include "app/figures/figure_style.h"
#include "app/figures/figure_text.h"
#include "app/figures/grasp_pose.h"
#include "app/figures/kernel_palette.h"
#include "app/figures/kernel_regions.h"
#include "app/figures/sheet_panels.h"
#include "core/grasp/strongest_kernel_pairs.h"
#include "render/scene/colormaps.h"

namespace dk {

namespace {

using render::Rgb;
using Vec3 = Eigen::Vector3d;

// The picture of one grasp: the object see-through with the contacts' regions tinted, the
// glyphs, and the safety rings around both contacts.
Panel graspPanel(const Analysis& a, const ObjectDisplay& d, int rank) {
  const Grasp& g = a.grasps.search.top.at(static_cast<size_t>(rank - 1));
  PanelView view;
  // Only the contacts' two regions in their (pale) colours: σ at a glance.
  const auto& kernel = a.grasps.snr.node_kernel;
  const int kp = kernel[static_cast<size_t>(g.p)], kq = kernel[static_cast<size_t>(g.q)];
  const KernelPalette palette(a);
  const render::Colors colors = kernelFaceColors(a, d, [&](int k) {
    return k >= 0 && (k == kp || k == kq) ? lighten(palette.color(k), 0.35f) : objectColor();
  });
  render::Mesh object = coloredObject(d, colors);
  object.opacity = 0.6f;
  view.scene.meshes.push_back(std::move(object));
  const GraspLayer grasp = addGraspLayer(view.scene, a, d, rank, true);
  const render::BoundingSphere bounds = render::boundingSphere(view.scene);
  view.camera = render::Camera(bounds.center, std::max(bounds.radius, d.frame.radius));
  view.camera.lookAlong(grasp.view_direction, grasp.image_up);
  // Fit the object, the hand and the normals' tips.
  view.fit_points.resize(d.fit_points.rows() + grasp.fit_points.rows(), 3);
  view.fit_points.topRows(d.fit_points.rows()) = d.fit_points;
  view.fit_points.bottomRows(grasp.fit_points.rows()) = grasp.fit_points;
  view.markers.push_back({grasp.p_unit, contactColor()});
  view.markers.push_back({grasp.q_unit, contactColor()});
  const Vec3 along = (grasp.q_unit - grasp.p_unit).normalized();
  // Inside the object's outline, beside the contacts: clear of the fingers and the markers.
  const double offset = 0.1 * d.frame.radius;
  view.labels.push_back({grasp.p_unit + offset * along + 0.6 * offset * grasp.approach, "P"});
  view.labels.push_back({grasp.q_unit - offset * along + 0.6 * offset * grasp.approach, "Q"});
  view.caption = "seen perpendicular to PQ";

  Panel panel;
  panel.views.push_back(std::move(view));
  panel.notes.push_back(factorLine(g.quality));
  panel.notes.push_back(featureLine(g.quality.features));
  panel.notes.push_back(
      "P: node " + std::to_string(g.p) + " in " + kernelName(kp) + ", j_max " +
      std::to_string(a.grasps.safety.complete_order[static_cast<size_t>(g.p)]) + "   Q: node " +
      std::to_string(g.q) + " in " + kernelName(kq) + ", j_max " +
      std::to_string(a.grasps.safety.complete_order[static_cast<size_t>(g.q)]) + "   |PQ| = " +
      significantText(a.normalization.lengthToInput((grasp.q_unit - grasp.p_unit).norm()), 4) +
      " input units");
  panel.legend = {{contactColor(), "contacts P, Q"},
                  {lighten(palette.color(kp), 0.35f), "P's region " + kernelName(kp)},
                  {lighten(palette.color(kq), 0.35f), "Q's region " + kernelName(kq)},
                  {normalColor(), "normals"},
                  {gripperColor(), a.gripper ? a.gripper->name + " gripper, as checked"
                                             : std::string("gripper (opened)")},
                  {render::viridis(0.5), "safety rings WF\u2081\u2026"},
                  {lastCompleteColor(), "WF_jmax (last complete)"}};
  return panel;
}

}  // namespace

Panel bestGraspPanel(const Analysis& a, const ObjectDisplay& d) {
  if (a.grasps.search.top.empty()) {
    Panel panel;
    panel.name = "10-best-grasp";
    panel.title = "No grasp: the closest pair (Figs. 7, 13a)";
    const std::optional<RejectedPair>& closest = d.closest_rejected;
    if (!closest) {
      panel.views.push_back(plainObjectView(d));
      panel.notes.push_back(noGraspNote(a));
      return panel;
    }
    // What zeroed it, where: its two regions tinted, the contacts and PQ over the object.
    const Grasp& g = closest->pair;
    const auto& kernel = a.grasps.snr.node_kernel;
    const int kp = kernel[static_cast<size_t>(g.p)], kq = kernel[static_cast<size_t>(g.q)];
    const KernelPalette palette(a);
    render::Mesh object = coloredObject(
        d, kernelFaceColors(a, d, [&](int k) {
          return k >= 0 && (k == kp || k == kq) ? lighten(palette.color(k), 0.35f) : objectColor();
        }));
    object.opacity = 0.6f;
    PanelView view = objectView(d, std::move(object));
    render::Segment pq;
    pq.a = nodePosition(a, g.p);
    pq.b = nodePosition(a, g.q);
    pq.width = 2.0;
    pq.color = pqLineColor();
    view.scene.segments.push_back(pq);
    view.markers.push_back({pq.a, contactColor()});
    view.markers.push_back({pq.b, contactColor()});
    view.labels.push_back({pq.a, "P"});
    view.labels.push_back({pq.b, "Q"});
    view.caption = "closest rejected pair";
    panel.views.push_back(std::move(view));
    panel.legend = {{contactColor(), "closest pair P, Q"},
                    {lighten(palette.color(kp), 0.35f), "P's region " + kernelName(kp)},
                    {lighten(palette.color(kq), 0.35f), "Q's region " + kernelName(kq)}};
    panel.notes.push_back(noGraspNote(a));
    panel.notes.push_back(rejectedPairNote(a, *closest));
    panel.notes.push_back(factorLine(g.quality));
    panel.notes.push_back(featureLine(g.quality.features));
    return panel;
  }
  Panel panel = graspPanel(a, d, 1);
  panel.name = "10-best-grasp";
  panel.title = "Best grasp, F = " + qualityText(a.grasps.search.top.front().quality.quality) +
                " (Figs. 7, 13a)";
  return panel;
}

Panel kernelPairsPanel(const Analysis& a, const ObjectDisplay& d) {
  Panel panel;
  panel.name = "11-kernel-pairs";
  panel.title = "Best grasps of the strongest kernel pairs (Fig. 13b)";
  const std::vector<const KernelPairGrasps*> pairs =
      strongestKernelPairs(a.grasps.search.kernel_pairs, a.grasps.snr.kernels, SIZE_MAX);
  const size_t shown = std::min<size_t>(6, pairs.size());
  render::Mesh object = d.mesh;
  object.color = objectColor();
  object.opacity = 0.5f;
  PanelView view = objectView(d, std::move(object));
  const double r = 0.03 * d.frame.radius;
  for (size_t i = 0; i < shown; ++i) {
    const Grasp& g = pairs[i]->grasps.front();
    const Vec3 p = nodePosition(a, g.p), q = nodePosition(a, g.q);
    const Rgb c = pairColor(static_cast<int>(i));
    view.scene.spheres.push_back({p, r, c});
    view.scene.spheres.push_back({q, r, c});
    render::Segment s;
    s.a = p;
    s.b = q;
    s.width = 0.35 * r;
    s.width_unit = render::WidthUnit::kWorld;
    s.color = c;
    view.scene.segments.push_back(s);
    panel.legend.push_back({c, kernelName(pairs[i]->a) + " + " + kernelName(pairs[i]->b) + ": F " +
                                   qualityText(g.quality.quality)});
  }
  panel.views.push_back(std::move(view));
  if (shown == 0) panel.notes.push_back(noGraspNote(a));
  panel.notes.push_back("strategy 2 (\u00a74.1): the best pair of each of the " +
                        std::to_string(shown) + " strongest kernel pairs (largest m(a) + m(b)); " +
                        std::to_string(pairs.size()) + " kernel pairs have a grasp");
  return panel;
}

Panel rankingPanel(const Analysis& a, const ObjectDisplay& d) {
  Panel panel;
  panel.name = "12-ranking";
  panel.title = "Ranking: the top 10 grasps (eq. 12)";
  render::Table table;
  table.header = {"#",      "F",      "\u03c4", "\u03c3",  "\u03b1",
                  "\u03bb", "\u03c7", "\u03c1", "kernels", "|PQ|"};
  table.align = {render::HAlign::kRight,  render::HAlign::kRight, render::HAlign::kCenter,
                 render::HAlign::kCenter, render::HAlign::kRight, render::HAlign::kRight,
                 render::HAlign::kRight,  render::HAlign::kRight, render::HAlign::kCenter,
                 render::HAlign::kRight};
  const auto& top = a.grasps.search.top;
  const auto& kernel = a.grasps.snr.node_kernel;
  for (size_t i = 0; i < std::min<size_t>(10, top.size()); ++i) {
    const Grasp& g = top[i];
    const PairFeatures& f = g.quality.features;
    const double width = (nodePosition(a, g.q) - nodePosition(a, g.p)).norm();
    table.rows.push_back({std::to_string(i + 1), qualityText(g.quality.quality, 4),
                          significantText(f.tau), significantText(f.sigma), degreesText(f.alpha),
                          fixedText(f.lambda, 3), fixedText(f.chi, 3), fixedText(f.rho, 3),
                          kernelName(kernel[static_cast<size_t>(g.p)]) + "\u2013" +
                              kernelName(kernel[static_cast<size_t>(g.q)]),
                          significantText(a.normalization.lengthToInput(width), 4)});
  }
  if (top.empty()) {
    // No rank to give: the closest pair in the table's one row, what zeroed it in the notes.
    panel.notes.push_back(noGraspNote(a));
    if (const std::optional<RejectedPair>& closest = d.closest_rejected) {
      const Grasp& g = closest->pair;
      const PairFeatures& f = g.quality.features;
      const double width = (nodePosition(a, g.q) - nodePosition(a, g.p)).norm();
      table.rows.push_back({"\u2013", "0", significantText(f.tau), significantText(f.sigma),
                            degreesText(f.alpha), fixedText(f.lambda, 3), fixedText(f.chi, 3),
                            fixedText(f.rho, 3),
                            kernelName(kernel[static_cast<size_t>(g.p)]) + "\u2013" +
                                kernelName(kernel[static_cast<size_t>(g.q)]),
                            significantText(a.normalization.lengthToInput(width), 4)});
      panel.notes.push_back(rejectedPairNote(a, *closest));
    }
  }
  panel.table = table;
  panel.notes.push_back("strategy 1 (\u00a74.1): " + std::to_string(top.size()) +
                        " pairs kept of " + std::to_string(a.grasps.search.pairs_total) + "; " +
                        std::to_string(a.grasps.search.pairs_evaluated) + " evaluated");
  panel.notes.push_back("\u03b1 in degrees; \u03bb, \u03c1 in the unit frame; |PQ| in input units");
  return panel;
}

Panel candidatePanel(const Analysis& a, const ObjectDisplay& d, int rank) {
  const auto& top = a.grasps.search.top;
  if (rank < 1 || rank > static_cast<int>(top.size()))
    throw std::out_of_range("candidate rank " + std::to_string(rank) + " of " +
                            std::to_string(top.size()));
  Panel panel = graspPanel(a, d, rank);
  char name[32];
  std::snprintf(name, sizeof name, "rank-%02d", rank);
  panel.name = name;
  panel.title =
      "Rank " + std::to_string(rank) + " of " + std::to_string(top.size()) +
      "  \u00b7  F = " + qualityText(top[static_cast<size_t>(rank - 1)].quality.quality, 4) +
      "  \u00b7  " + fileName(a.mesh_path);
  return panel;
}

}  // namespace dk
