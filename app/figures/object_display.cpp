#include "app/figures/object_display.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "app/figures/display_mesh.h"
#include "app/figures/figure_style.h"
#include "core/mesh/surface_query.h"

namespace dk {

namespace {

using Vec3 = Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;

// Barycentric coordinates of p (on or near the triangle's plane) in (a, b, c), clamped.
Vec3 barycentric(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 v0 = b - a, v1 = c - a, v2 = p - a;
  const double d00 = v0.dot(v0), d01 = v0.dot(v1), d11 = v1.dot(v1);
  const double d20 = v2.dot(v0), d21 = v2.dot(v1);
  const double denominator = d00 * d11 - d01 * d01;
  if (!(std::abs(denominator) > 0)) return Vec3(1, 0, 0);
  const double v = (d11 * d20 - d01 * d21) / denominator;
  const double w = (d00 * d21 - d01 * d20) / denominator;
  Vec3 weights(1.0 - v - w, v, w);
  weights = weights.cwiseMax(0.0);
  const double sum = weights.sum();
  return sum > 0 ? Vec3(weights / sum) : Vec3(1, 0, 0);
}

// The framing sphere: centred on the bounding box, through the farthest vertex; and up to a few
// thousand vertices (every stride-th) for fitCamera.
void frameObject(const TriangleMesh& mesh, ObjectDisplay& d) {
  const Vec3 lo = mesh.vertices.colwise().minCoeff().transpose();
  const Vec3 hi = mesh.vertices.colwise().maxCoeff().transpose();
  d.frame.center = 0.5 * (lo + hi);
  d.frame.radius = 0;
  for (int v = 0; v < mesh.vertexCount(); ++v)
    d.frame.radius =
        std::max(d.frame.radius, (mesh.vertices.row(v).transpose() - d.frame.center).norm());
  if (!(d.frame.radius > 0)) d.frame.radius = 1;
  const int stride = std::max(1, mesh.vertexCount() / 4000);
  d.fit_points.resize((mesh.vertexCount() + stride - 1) / stride, 3);
  for (int v = 0, row = 0; v < mesh.vertexCount(); v += stride, ++row)
    d.fit_points.row(row) = mesh.vertices.row(v);
}

// TR's values reach the object through TR's own surface: the nearest point of TR's patch
// triangulation, interpolated between its three nodes.
void locateVerticesOnModel(const Analysis& a, ObjectDisplay& d) {
  const TriangleMesh tr = triangulatePatches(a.model.sphere, a.model.positions());
  const SurfaceQuery tr_surface(tr);
  auto locate = [&](const Vec3& p, Eigen::Vector3i& nodes, Vec3& weights, double& distance) {
    const ClosestPoint c = tr_surface.closestPoint(p);
    if (c.triangle < 0) return false;
    distance = c.distance;
    nodes = tr.triangles.row(c.triangle).transpose();
    weights =
        barycentric(c.point, tr.vertices.row(nodes[0]).transpose(),
                    tr.vertices.row(nodes[1]).transpose(), tr.vertices.row(nodes[2]).transpose());
    return c.distance <= d.cover_distance;
  };
  const int vertices = static_cast<int>(d.mesh.vertices.rows());
#pragma omp parallel for schedule(static)
  for (int v = 0; v < vertices; ++v) {
    Eigen::Vector3i nodes;
    Vec3 weights;
    if (locate(d.mesh.vertices.row(v).transpose(), nodes, weights, d.vertex_model_distance[v])) {
      d.vertex_nodes.row(v) = nodes.transpose();
      d.vertex_weights.row(v) = weights.transpose();
    }
  }
}

// A face takes the node with the largest weight summed over its three corners (TR's nearest
// node to it, without another query); a face none of whose corners TR covers is uncovered.
void assignFaceNodes(ObjectDisplay& d) {
  const int faces = static_cast<int>(d.mesh.triangles.rows());
  int uncovered = 0;
  for (int f = 0; f < faces; ++f) {
    int best = -1;
    double best_weight = 0;
    for (int corner = 0; corner < 3; ++corner) {
      const int v = d.mesh.triangles(f, corner);
      for (int k = 0; k < 3; ++k) {
        const int node = d.vertex_nodes(v, k);
        if (!(d.vertex_weights(v, k) > 0)) continue;
        double weight = 0;
        for (int c = 0; c < 3; ++c) {
          const int u = d.mesh.triangles(f, c);
          for (int l = 0; l < 3; ++l)
            if (d.vertex_nodes(u, l) == node) weight += d.vertex_weights(u, l);
        }
        if (weight > best_weight || (weight == best_weight && node < best)) {
          best_weight = weight;
          best = node;
        }
      }
    }
    d.face_node[static_cast<size_t>(f)] = best;
    uncovered += best < 0;
  }
  d.uncovered_faces = uncovered;
}

}  // namespace

ObjectDisplay prepareObjectDisplay(const Analysis& a, const ViewAxes& axes) {
  ObjectDisplay d;
  d.axes = axes;
  const double node_spacing = nodeSpacing(a);
  d.mesh = splitAtCreases(subdivideForDisplay(a.mesh_unit, 0.5 * node_spacing));
  d.mesh.color = objectColor();
  frameObject(a.mesh_unit, d);
  if (a.grasps.search.top.empty())
    d.closest_rejected =
        closestRejectedPair(a.grasps.field, a.grasp_options.quality, a.grasp_options.search);

  d.cover_distance = node_spacing;
  const int vertices = static_cast<int>(d.mesh.vertices.rows());
  const int faces = static_cast<int>(d.mesh.triangles.rows());
  d.vertex_nodes.setZero(vertices, 3);
  d.vertex_weights.setZero(vertices, 3);
  d.face_node.assign(static_cast<size_t>(faces), -1);
  d.vertex_model_distance.setZero(vertices);
  if (a.model.nodeCount() < 3) return d;
  locateVerticesOnModel(a, d);
  assignFaceNodes(d);
  return d;
}

Eigen::VectorXd carryToVertices(const ObjectDisplay& d, const Eigen::VectorXd& node_values) {
  const Eigen::Index vertices = d.vertex_weights.rows();
  Eigen::VectorXd out(vertices);
  for (Eigen::Index v = 0; v < vertices; ++v) {
    double value = 0, weight = 0;
    for (int k = 0; k < 3; ++k) {
      const double w = d.vertex_weights(v, k);
      if (w > 0) {
        value += w * node_values[d.vertex_nodes(v, k)];
        weight += w;
      }
    }
    out[v] = weight > 0 ? value / weight : std::numeric_limits<double>::quiet_NaN();
  }
  return out;
}

std::vector<int> carryLabelsToFaces(const ObjectDisplay& d, const std::vector<int>& node_labels) {
  std::vector<int> out(d.face_node.size(), -2);
  for (size_t f = 0; f < d.face_node.size(); ++f)
    if (d.face_node[f] >= 0) out[f] = node_labels[static_cast<size_t>(d.face_node[f])];
  return out;
}

Eigen::Vector3d nodePosition(const Analysis& a, int node) {
  return a.model.positions().row(node).transpose();
}

Eigen::Vector3d nodeNormal(const Analysis& a, int node) {
  return a.model.normals.row(node).transpose();
}

double nodeSpacing(const Analysis& a) {
  const double s = a.model.fit.quality.spacing_mean;
  return s > 0 ? s : 2.0 * std::sqrt(kPi / std::max(1, a.model.nodeCount()));
}

}  // namespace dk
