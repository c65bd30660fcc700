// Analysis results as scenes: one builder per panel of the sheet (after the paper's Figs. 3-9
// and 13) and one for a grasp candidate. Geometry is in the unit frame (analysis.mesh_unit, TR
// positions) so that every object view frames the same; labels may quote input units.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "app/pipeline/analysis.h"
#include "render/image/color_bar.h"
#include "render/image/figure_layout.h"
#include "render/scene/camera.h"
#include "render/scene/scene.h"

namespace dk {

/// The object's axes for named views: `up` is the top of the image, `front` faces the viewer
/// of the "front" view. Unit frame (the input's axes: normalisation does not rotate).
struct ViewAxes {
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d front = -Eigen::Vector3d::UnitY();
};

/// Axes with `up` along one signed coordinate axis ("x", "y", "z", "-x", "-y", "-z") and a
/// front orthogonal to it. Throws UsageError for any other name.
ViewAxes viewAxesFor(const std::string& up_axis);

/// n >= 0 in Unicode subscript digits, for captions (WF₃, CC₂).
std::string subscript(int n);

/// Colours with one meaning in every figure.
render::Rgb contactColor();    ///< contact spheres P and Q (saturated red)
render::Rgb foldedColor();     ///< folded TR nodes (magenta)
render::Rgb bridgingColor();   ///< bridging TR nodes (orange)
render::Rgb objectColor();     ///< the object where nothing is mapped onto it
render::Rgb uncoveredColor();  ///< object parts TR does not reach (pale grey)

/// A text label pinned to a point of a view's world (unit frame), drawn over the image.
struct SceneLabel {
  Eigen::Vector3d p_unit = Eigen::Vector3d::Zero();  ///< anchor, unit frame
  std::string text;                                  ///< UTF-8
  render::Rgb color{0.1f, 0.1f, 0.1f};               ///< text colour
};

/// A disc drawn over the image at a point's projection, whatever hides the point: contacts
/// must stay in sight through the object in front of them.
struct SceneMarker {
  Eigen::Vector3d p_unit = Eigen::Vector3d::Zero();  ///< the point, unit frame
  render::Rgb color{0.9f, 0.0f, 0.0f};               ///< fill; the outline is dark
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

/// `camera` looking the same way, moved across its view and along it so that every point of
/// `points_world` falls inside a width x height image with `padding` (fraction of each side)
/// to spare. Returns `camera` unchanged for no points.
render::Camera fitCamera(const render::Camera& camera, const render::Points& points_world,
                         int width, int height, double padding = 0.04);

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

/// The object prepared once for every figure of one analysis: a display mesh in the unit frame
/// (coarse meshes subdivided, vertices split at creases so edges stay sharp) and, for every
/// display vertex and triangle, where TR's nodes carry their values onto it.
struct ObjectDisplay {
  render::Mesh mesh;  ///< unit frame, with vertex_normals; no colours
  /// Per mesh vertex: the three TR nodes of the TR triangle nearest to it ...
  Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor> vertex_nodes;
  /// ... and the barycentric weights of its nearest point there; all zero where TR does not
  /// cover the vertex (farther than `cover_distance`).
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> vertex_weights;
  /// Per mesh triangle: its nearest TR node (the largest weight summed over its corners), -1
  /// where TR covers none of its corners.
  std::vector<int> face_node;
  double cover_distance = 0.0;   ///< unit frame
  int uncovered_faces = 0;       ///< display triangles TR does not cover
  render::BoundingSphere frame;  ///< encloses the object, unit frame: every object view frames it
  render::Points fit_points;     ///< up to a few thousand of the object's vertices, for fitCamera
  ViewAxes axes;                 ///< the named views' axes
};

/// A grasp's glyphs as added to a scene, and how they are best seen.
struct GraspLayer {
  Eigen::Vector3d p_unit = Eigen::Vector3d::Zero();     ///< contact P, unit frame
  Eigen::Vector3d q_unit = Eigen::Vector3d::Zero();     ///< contact Q, unit frame
  Eigen::Vector3d approach = Eigen::Vector3d::UnitZ();  ///< unit: the way the hand moves in
  /// Unit: from the eye towards the object, perpendicular to PQ (both contacts apart).
  Eigen::Vector3d view_direction = Eigen::Vector3d::UnitY();
  Eigen::Vector3d image_up = Eigen::Vector3d::UnitZ();  ///< unit: the top of that view
  render::Points fit_points;  ///< the hand's box corners and the normals' tips, unit frame
};

/// A label pinned to the object's surface, worth showing only where that surface faces the eye.
struct SurfaceLabel {
  SceneLabel label;                                   ///< anchor on the surface, text, colour
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< outward normal at the anchor, unit frame
};

/// A scalar carried onto the object as per-vertex colours, and the colour bar that reads them.
struct ScalarColoring {
  render::Colors vertex_colors;       ///< one row per display vertex; "none" colour where uncovered
  render::ColorBarOptions color_bar;  ///< colour map, range, label
  std::string summary;                ///< one line: min, median, max over TR's nodes; may be empty
};

/// Builds the display of `analysis`'s object. `axes` are copied into it.
ObjectDisplay prepareObjectDisplay(const Analysis& analysis, const ViewAxes& axes);

/// Per display vertex: TR's per-node `node_values` interpolated onto it, NaN where not covered.
Eigen::VectorXd carryToVertices(const ObjectDisplay& display, const Eigen::VectorXd& node_values);

/// Per display triangle: its nearest node's label, -2 where TR does not cover it.
std::vector<int> carryLabelsToFaces(const ObjectDisplay& display,
                                    const std::vector<int>& node_labels);

// ---- The twelve panels of the sheet, in order. Each throws nothing for an analysis without
// grasps or kernels: it says so in its notes.

/// 01-input: the shaded input mesh, its counts and every warning.
Panel inputPanel(const Analysis& analysis, const ObjectDisplay& display);
/// 02-model: TR as its own mesh coloured by the fit distance, its 3-connected wireframe, folded
/// and bridging nodes as warning-coloured spheres (Fig. 3).
Panel modelPanel(const Analysis& analysis, const ObjectDisplay& display);
/// 03-votes: TI with each node's votes g as sphere size and colour (Figs. 4, 5b), two views.
Panel votesPanel(const Analysis& analysis, const ObjectDisplay& display);
/// 04-kernels-sphere: the kernels on TI in their colours, normals and amplitudes (Fig. 5c).
Panel kernelSpherePanel(const Analysis& analysis, const ObjectDisplay& display);
/// 05-kernel-regions: every kernel's region on the object, two opposite views (Figs. 5d, 6b).
Panel kernelRegionsPanel(const Analysis& analysis, const ObjectDisplay& display);
/// 06/07/08-cone-curvature-J: CC_order on the object, diverging colours (Fig. 8).
Panel coneCurvaturePanel(const Analysis& analysis, const ObjectDisplay& display, int order);
/// 09-safety-wavefronts: WF_1 ... WF_jmax+1 around the best grasp's contacts, coloured by
/// order, the last complete one marked (Fig. 9); one view facing each contact.
Panel safetyWavefrontsPanel(const Analysis& analysis, const ObjectDisplay& display);
/// 10-best-grasp: the best grasp with its F and six features (Figs. 7, 13a).
Panel bestGraspPanel(const Analysis& analysis, const ObjectDisplay& display);
/// 11-kernel-pairs: the best grasp of each of the strongest kernel pairs (Fig. 13b).
Panel kernelPairsPanel(const Analysis& analysis, const ObjectDisplay& display);
/// 12-ranking: a table of the top 10 grasps with their features.
Panel rankingPanel(const Analysis& analysis);

// ---- Layers: the panels' pieces, for figures that compose their own views (turntables).

/// Per display triangle: its kernel's colour, grey in no kernel, pale where TR does not reach
/// (as 05-kernel-regions colours the object).
render::Colors kernelRegionColors(const Analysis& analysis, const ObjectDisplay& display);
/// The names of the first twelve kernels, each at a node near the middle of its region.
std::vector<SurfaceLabel> kernelRegionLabels(const Analysis& analysis);
/// CC_order carried onto the object in diverging colours over +-(98th percentile of |CC|), as
/// 06/07/08-cone-curvature-J show it; nullopt if that order was not computed.
std::optional<ScalarColoring> coneCurvatureColoring(const Analysis& analysis,
                                                    const ObjectDisplay& display, int order);
/// The fit distance (node to S, unit frame) carried onto the object, viridis from 0 to the
/// largest (at least 0.01), as 02-model colours TR.
ScalarColoring fitDistanceColoring(const Analysis& analysis, const ObjectDisplay& display);
/// Adds the glyphs of the grasp of rank `rank` (1-based) to `scene`: contact spheres, normals,
/// line PQ, the hand opened slightly and, with `safety_rings`, thin safety rings, as 10-best-grasp
/// draws them. Throws std::out_of_range if there is no such grasp.
GraspLayer addGraspLayer(render::Scene& scene, const Analysis& analysis,
                         const ObjectDisplay& display, int rank, bool safety_rings);
/// Adds the best grasp's safety wave-fronts to `scene` as 09-safety-wavefronts draws them
/// around each contact (WF_1 ... WF_jmax, the first incomplete front and its nodes of another
/// label, the contact as a sphere), lines `line_px` wide. Returns the colour bar of the orders
/// (nullopt when j_max < 2); adds nothing without a grasp.
std::optional<render::ColorBarOptions> addSafetyLayer(render::Scene& scene,
                                                      const Analysis& analysis, double line_px);

/// The builders of the twelve panels, in order; each refers to `analysis` and `display`, which
/// must outlive it. Building one at a time keeps one scene alive at a time.
std::vector<std::function<Panel()>> sheetPanelBuilders(const Analysis& analysis,
                                                       const ObjectDisplay& display);

/// The grasp of rank `rank` (1-based) seen perpendicular to PQ with contacts, normals, line PQ,
/// gripper glyph and safety rings; rank, F and the six features in its title and notes.
/// Throws std::out_of_range if there is no such grasp.
Panel candidatePanel(const Analysis& analysis, const ObjectDisplay& display, int rank);

}  // namespace dk
