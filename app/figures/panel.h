// What one panel of the sheet (or a candidate) shows: views with their scenes, cameras, markers,
// labels and captions, a colour bar, a legend and notes; and the object view most panels start
// from. Geometry is in the unit frame (analysis.mesh_unit, TR positions) so that every object
// view frames the same; labels may quote input units.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "app/figures/object_display.h"
#include "render/image/color_bar.h"
#include "render/image/figure_layout.h"
#include "render/scene/camera.h"
#include "render/scene/scene.h"

namespace dk {

/// A text label pinned to a point of a view's world (unit frame), drawn over the image.
struct SceneLabel {
  Eigen::Vector3d p_unit = Eigen::Vector3d::Zero();  ///< anchor, unit frame
  std::string text;                                  ///< UTF-8
  render::Rgb color{0.1f, 0.1f, 0.1f};               ///< text colour
};

/// A label pinned to the object's surface, worth showing only where that surface faces the eye.
struct SurfaceLabel {
  SceneLabel label;                                   ///< anchor on the surface, text, colour
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< outward normal at the anchor, unit frame
};

/// A disc drawn over the image at a point's projection, whatever hides the point: contacts
/// must stay in sight through the object in front of them.
struct SceneMarker {
  Eigen::Vector3d p_unit = Eigen::Vector3d::Zero();  ///< the point, unit frame
  render::Rgb color{0.9f, 0.0f, 0.0f};               ///< fill; the outline is dark
  float scale = 1.0f;  ///< radius relative to the default (1.1% of the image's shorter side)
};

/// One rendered view of a panel.
struct PanelView {
  render::Scene scene;               ///< unit frame
  render::Camera camera;             ///< frames the view
  std::vector<SceneMarker> markers;  ///< discs over the render, under the labels
  std::vector<SceneLabel> labels;    ///< drawn over the render, on a light box
  std::string caption;               ///< small text in the view's top-left corner; may be empty
  /// If not empty, the camera is re-aimed and zoomed for the image's size so that these points
  /// (unit frame) fill it (fitCamera); its direction and up stay.
  render::Points fit_points;
};

/// A colour swatch and its meaning, in a panel's legend.
struct LegendEntry {
  render::Rgb color;
  std::string text;
};

/// Everything one panel shows; figure_sheet turns it into an image.
struct Panel {
  std::string name;                                  ///< file stem, e.g. "05-kernel-regions"
  std::string title;                                 ///< the title bar's text
  std::vector<PanelView> views;                      ///< side by side; empty for a table
  std::optional<render::ColorBarOptions> color_bar;  ///< drawn at the right edge
  std::vector<LegendEntry> legend;                   ///< swatches under the views
  std::vector<std::string> notes;                    ///< text lines under the legend
  std::vector<std::string> warnings;                 ///< lines after the notes, in a warning colour
  std::optional<render::Table> table;                ///< a table instead of views
};

/// `object` (the display mesh, coloured) seen as objectCamera (or, if `opposite`,
/// oppositeCamera) sees it, fitted to the object's points.
PanelView objectView(const ObjectDisplay& display, render::Mesh object, bool opposite = false);

/// objectView of the object with nothing on it, for panels whose subject is missing.
PanelView plainObjectView(const ObjectDisplay& display);

/// The display mesh with one colour per display triangle.
render::Mesh coloredObject(const ObjectDisplay& display, const render::Colors& face_colors);

/// The labels of `labels` whose surface faces the eye of `camera`: normal · (unit direction to
/// the eye) >= 0.3.
std::vector<SceneLabel> labelsFacing(const std::vector<SurfaceLabel>& labels,
                                     const render::Camera& camera);

}  // namespace dk
