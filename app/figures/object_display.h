// The object prepared once for every figure of one analysis: the display mesh in the unit frame,
// where TR's nodes carry their values onto it, and the sphere that frames every object view.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "app/figures/view_axes.h"
#include "app/pipeline/analysis.h"
#include "core/grasp/closest_rejected_pair.h"
#include "render/scene/scene.h"

namespace dk {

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
  /// Per mesh vertex: its distance to TR's surface (unit frame), however far: where it is large
  /// the model truncates the object (02-model colours S by it).
  Eigen::VectorXd vertex_model_distance;
  double cover_distance = 0.0;   ///< unit frame
  int uncovered_faces = 0;       ///< display triangles TR does not cover
  render::BoundingSphere frame;  ///< encloses the object, unit frame: every object view frames it
  render::Points fit_points;     ///< up to a few thousand of the object's vertices, for fitCamera
  ViewAxes axes;                 ///< the named views' axes
  /// Without a grasp: the pair nearest to one (closestRejectedPair), which 09, 10 and 12 show
  /// with the factor that zeroed it; found once here, for it costs an O(n^2) pass.
  std::optional<RejectedPair> closest_rejected;
};

/// Builds the display of `analysis`'s object. `axes` are copied into it.
ObjectDisplay prepareObjectDisplay(const Analysis& analysis, const ViewAxes& axes);

/// Per display vertex: TR's per-node `node_values` interpolated onto it, NaN where not covered.
Eigen::VectorXd carryToVertices(const ObjectDisplay& display, const Eigen::VectorXd& node_values);

/// Per display triangle: its nearest node's label, -2 where TR does not cover it.
std::vector<int> carryLabelsToFaces(const ObjectDisplay& display,
                                    const std::vector<int>& node_labels);

/// TR node `node`'s position, unit frame.
Eigen::Vector3d nodePosition(const Analysis& analysis, int node);

/// TR node `node`'s normal as the model stores it (spec §5), unit frame.
Eigen::Vector3d nodeNormal(const Analysis& analysis, int node);

/// The mean distance between neighbouring TR nodes (unit frame), or an estimate from the node
/// count when the fit did not measure it: the scale of glyphs drawn at nodes.
double nodeSpacing(const Analysis& analysis);

}  // namespace dk
