#include "app/figures/figure_scenes.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <numeric>
#include <stdexcept>
#include <unordered_map>

#include "core/mesh/surface_query.h"
#include "core/model/wave_fronts.h"
#include "core/util/errors.h"
#include "core/util/number_text.h"
#include "render/scene/colormaps.h"
#include "render/scene/glyph_geometry.h"

namespace dk {

namespace {

using render::Rgb;
using Vec3 = Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;
// Display triangles beyond which a coarse mesh is not subdivided further.
constexpr int kMaxDisplayTriangles = 300'000;
// Neighbouring faces meeting at more than this angle keep a sharp edge in the display.
constexpr double kCreaseDegrees = 35.0;
// How many kernels the legends and labels name; the rest are counted.
constexpr int kNamedKernels = 12;

// ---- Text.

// A true minus sign (U+2212) for printed negative numbers.
std::string withMinus(std::string s) {
  if (!s.empty() && s[0] == '-') s.replace(0, 1, "\u2212");
  return s;
}

std::string general(double v, int significant = 3) {
  return withMinus(significantDigits(v, significant));
}

std::string fixed(double v, int decimals) { return withMinus(fixedDigits(v, decimals)); }

std::string degrees(double radians) { return fixed(radians * 180.0 / kPi, 1) + "\u00b0"; }

std::string percent(double p) { return fixed(p, 1) + "%"; }

std::string kernelName(int k) { return k >= 0 ? "k" + std::to_string(k) : "none"; }

std::string fileName(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

// ---- Colours.

Rgb lighten(const Rgb& c, float amount) { return c + amount * (Rgb::Ones() - c); }

Rgb kernelColor(int k) { return render::categoricalColor(k); }

// Six strong colours for the kernel-pair panel (Paul Tol's "bright" scheme).
Rgb pairColor(int i) {
  static const int kBright[6][3] = {{68, 119, 170},  {34, 136, 51},  {204, 187, 68},
                                    {102, 204, 238}, {170, 51, 119}, {238, 102, 119}};
  const int* c = kBright[i % 6];
  return Rgb(c[0], c[1], c[2]) / 255.0f;
}

const Rgb kNormalColor(0.12f, 0.3f, 0.78f);
const Rgb kLineColor(0.08f, 0.08f, 0.08f);
const Rgb kGripperColor(0.38f, 0.39f, 0.45f);
const Rgb kWireColor(0.18f, 0.18f, 0.2f);
const Rgb kModelWireColor(0.82f, 0.82f,
                          0.85f);         // over viridis, which is dark where the fit is good
const Rgb kVotedColor(0.7f, 0.7f, 0.7f);  // TI nodes with votes in no kernel

// ---- The display mesh.

std::uint64_t edgeKey(int a, int b) {
  const auto lo = static_cast<std::uint64_t>(std::min(a, b));
  const auto hi = static_cast<std::uint64_t>(std::max(a, b));
  return (hi << 32) | lo;
}

// Every triangle split 1 -> 4 at its edge midpoints (shared midpoints, so no cracks).
TriangleMesh subdivideOnce(const TriangleMesh& mesh) {
  std::unordered_map<std::uint64_t, int> midpoint;
  midpoint.reserve(static_cast<size_t>(3 * mesh.triangleCount()));
  std::vector<Vec3> added;
  const int v0 = mesh.vertexCount();
  auto middle = [&](int a, int b) {
    const auto [it, inserted] =
        midpoint.try_emplace(edgeKey(a, b), v0 + static_cast<int>(added.size()));
    if (inserted) added.push_back(0.5 * (mesh.vertices.row(a) + mesh.vertices.row(b)).transpose());
    return it->second;
  };
  TriangleMesh out;
  out.triangles.resize(4 * mesh.triangleCount(), 3);
  for (int t = 0; t < mesh.triangleCount(); ++t) {
    const int a = mesh.triangles(t, 0), b = mesh.triangles(t, 1), c = mesh.triangles(t, 2);
    const int ab = middle(a, b), bc = middle(b, c), ca = middle(c, a);
    out.triangles.row(4 * t) << a, ab, ca;
    out.triangles.row(4 * t + 1) << ab, b, bc;
    out.triangles.row(4 * t + 2) << ca, bc, c;
    out.triangles.row(4 * t + 3) << ab, bc, ca;
  }
  out.vertices.resize(v0 + static_cast<int>(added.size()), 3);
  out.vertices.topRows(v0) = mesh.vertices;
  for (size_t i = 0; i < added.size(); ++i) out.vertices.row(v0 + static_cast<int>(i)) = added[i];
  return out;
}

// Subdivides until 95% of the edges are shorter than `target_edge`, so that values carried
// from TR's nodes vary across a coarse mesh's large triangles (a cube has twelve).
TriangleMesh subdivideForDisplay(const TriangleMesh& mesh, double target_edge) {
  TriangleMesh m = mesh;
  for (;;) {
    std::vector<double> lengths;
    lengths.reserve(static_cast<size_t>(3 * m.triangleCount()));
    for (int t = 0; t < m.triangleCount(); ++t)
      for (int k = 0; k < 3; ++k)
        lengths.push_back(
            (m.vertices.row(m.triangles(t, k)) - m.vertices.row(m.triangles(t, (k + 1) % 3)))
                .norm());
    if (lengths.empty()) return m;
    const auto p95 = lengths.begin() + static_cast<std::ptrdiff_t>(0.95 * (lengths.size() - 1));
    std::nth_element(lengths.begin(), p95, lengths.end());
    if (*p95 <= target_edge || 4 * m.triangleCount() > kMaxDisplayTriangles) return m;
    m = subdivideOnce(m);
  }
}

// Splits vertices where neighbouring faces meet at more than kCreaseDegrees, so that smooth
// shading keeps a cube's edges sharp and a scan's surface smooth: the corners of a vertex are
// grouped across the manifold edges that are not creases, and each group becomes one vertex
// with the area-weighted normal of its faces.
render::Mesh splitAtCreases(const TriangleMesh& mesh) {
  const int faces = mesh.triangleCount();
  render::Points face_normal(faces, 3);  // length = twice the area
  for (int f = 0; f < faces; ++f) {
    const Vec3 a = mesh.vertices.row(mesh.triangles(f, 0));
    const Vec3 b = mesh.vertices.row(mesh.triangles(f, 1));
    const Vec3 c = mesh.vertices.row(mesh.triangles(f, 2));
    face_normal.row(f) = (b - a).cross(c - a).transpose();
  }
  std::vector<int> parent(static_cast<size_t>(3 * faces));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[static_cast<size_t>(x)] != x) {
      parent[static_cast<size_t>(x)] = parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
      x = parent[static_cast<size_t>(x)];
    }
    return x;
  };
  auto unite = [&](int x, int y) {
    x = find(x);
    y = find(y);
    if (x != y) parent[static_cast<size_t>(std::max(x, y))] = std::min(x, y);
  };
  struct HalfEdge {
    std::uint64_t key;
    int face;
  };
  std::vector<HalfEdge> edges;
  edges.reserve(static_cast<size_t>(3 * faces));
  for (int f = 0; f < faces; ++f)
    for (int k = 0; k < 3; ++k)
      edges.push_back({edgeKey(mesh.triangles(f, k), mesh.triangles(f, (k + 1) % 3)), f});
  std::sort(edges.begin(), edges.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return x.key != y.key ? x.key < y.key : x.face < y.face;
  });
  const double cos_crease = std::cos(kCreaseDegrees * kPi / 180.0);
  auto corner = [&](int f, int v) {
    for (int k = 0; k < 3; ++k)
      if (mesh.triangles(f, k) == v) return 3 * f + k;
    return -1;
  };
  for (size_t i = 0; i + 1 < edges.size();) {
    size_t j = i + 1;
    while (j < edges.size() && edges[j].key == edges[i].key) ++j;
    if (j - i == 2) {  // manifold edge: smooth across it unless it is a crease
      const int f = edges[i].face, g = edges[i + 1].face;
      const Vec3 nf = face_normal.row(f), ng = face_normal.row(g);
      const double denominator = nf.norm() * ng.norm();
      if (denominator > 0 && nf.dot(ng) > cos_crease * denominator) {
        for (int v :
             {static_cast<int>(edges[i].key & 0xffffffffu), static_cast<int>(edges[i].key >> 32)})
          unite(corner(f, v), corner(g, v));
      }
    }
    i = j;
  }
  render::Mesh out;
  std::vector<int> group_vertex(static_cast<size_t>(3 * faces), -1);
  std::vector<int> source;
  std::vector<Vec3> normals;
  out.triangles.resize(faces, 3);
  for (int c = 0; c < 3 * faces; ++c) {
    const int root = find(c);
    int& v = group_vertex[static_cast<size_t>(root)];
    if (v < 0) {
      v = static_cast<int>(source.size());
      source.push_back(mesh.triangles(root / 3, root % 3));
      normals.push_back(Vec3::Zero());
    }
    normals[static_cast<size_t>(v)] += face_normal.row(c / 3).transpose();
    out.triangles(c / 3, c % 3) = v;
  }
  out.vertices.resize(static_cast<Eigen::Index>(source.size()), 3);
  out.vertex_normals.resize(static_cast<Eigen::Index>(source.size()), 3);
  for (size_t v = 0; v < source.size(); ++v) {
    out.vertices.row(static_cast<Eigen::Index>(v)) = mesh.vertices.row(source[v]);
    const double n = normals[v].norm();
    const Vec3 normal = n > 0 ? Vec3(normals[v] / n) : Vec3(Vec3::UnitZ());
    out.vertex_normals.row(static_cast<Eigen::Index>(v)) = normal.transpose();
  }
  return out;
}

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

// ---- Cameras.

render::Camera objectCamera(const ObjectDisplay& d) {
  render::Camera camera(d.frame.center, d.frame.radius);
  camera.setWorldAxes(d.axes.up, d.axes.front);
  camera.setView("iso");
  return camera;
}

// From the far side: the faces the iso view cannot see.
render::Camera oppositeCamera(const ObjectDisplay& d) {
  render::Camera camera = objectCamera(d);
  const Vec3 direction = -camera.direction();
  camera.lookAlong(direction, d.axes.up);
  return camera;
}

// TI is the unit sphere at the origin, seen from the object views' directions so that a
// direction on TI shows where the object faces of that normal appear.
render::Camera sphereCamera(const ObjectDisplay& d, bool opposite, double radius) {
  render::Camera camera(Vec3::Zero(), radius);
  camera.setWorldAxes(d.axes.up, d.axes.front);
  camera.setView("iso");
  if (opposite) {
    const Vec3 direction = -camera.direction();
    camera.lookAlong(direction, d.axes.up);
  }
  return camera;
}

// An image up direction for a camera looking along `direction`: the object's up unless the
// two are nearly parallel.
Vec3 imageUpFor(const Vec3& direction, const ViewAxes& axes) {
  const Vec3 dir = direction.normalized();
  return std::abs(dir.dot(axes.up.normalized())) < 0.95 ? axes.up : axes.front;
}

// ---- Scene pieces.

render::Mesh coloredObject(const ObjectDisplay& d, const render::Colors& face_colors) {
  render::Mesh mesh = d.mesh;
  mesh.face_colors = face_colors;
  return mesh;
}

// The kernel regions on the object: kernel colours (lightened by `lighten_by`), grey where a
// node is in no kernel, pale where TR does not reach.
render::Colors regionFaceColors(const Analysis& a, const ObjectDisplay& d, float lighten_by) {
  const std::vector<int> labels = carryLabelsToFaces(d, a.grasps.snr.node_kernel);
  render::Colors colors(static_cast<Eigen::Index>(labels.size()), 3);
  for (size_t f = 0; f < labels.size(); ++f) {
    const int k = labels[f];
    const Rgb c = k == -2 ? uncoveredColor() : lighten(kernelColor(k), lighten_by);
    colors.row(static_cast<Eigen::Index>(f)) = c.transpose();
  }
  return colors;
}

Vec3 nodePosition(const Analysis& a, int node) { return a.model.positions().row(node).transpose(); }
Vec3 nodeNormal(const Analysis& a, int node) { return a.model.normals.row(node).transpose(); }

double spacing(const Analysis& a) {
  const double s = a.model.fit.quality.spacing_mean;
  return s > 0 ? s : 2.0 * std::sqrt(kPi / std::max(1, a.model.nodeCount()));
}

// A node of kernel k's region near the region's middle, for its label; -1 for an empty region.
int regionLabelNode(const Analysis& a, int k) {
  const std::vector<int>& region = a.grasps.snr.kernels[static_cast<size_t>(k)].region;
  if (region.empty()) return -1;
  Vec3 mean = Vec3::Zero();
  for (int node : region) mean += nodePosition(a, node);
  mean /= static_cast<double>(region.size());
  int best = region.front();
  double best_distance = 1e300;
  for (int node : region) {
    const double distance = (nodePosition(a, node) - mean).squaredNorm();
    if (distance < best_distance) {
      best_distance = distance;
      best = node;
    }
  }
  return best;
}

// Legend entries for the kernels (largest first, as the kernel ids are ordered), the rest
// summed up in one entry.
std::vector<LegendEntry> kernelLegend(const Analysis& a) {
  std::vector<LegendEntry> legend;
  const auto& kernels = a.grasps.snr.kernels;
  double rest = 0;
  for (const DirectionKernel& k : kernels) {
    if (k.id < kNamedKernels)
      legend.push_back({kernelColor(k.id), kernelName(k.id) + " " + percent(k.amplitude_percent)});
    else
      rest += k.amplitude_percent;
  }
  if (static_cast<int>(kernels.size()) > kNamedKernels)
    legend.push_back(
        {lighten(render::noneColor(), 0.5f),
         "+" + std::to_string(kernels.size() - kNamedKernels) + " more, " + percent(rest)});
  return legend;
}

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

// WF_1 ... WF_jmax around `node` coloured by order (viridis over 1 ... color_max_order, so
// that two contacts share one colour bar), WF_jmax marked thick and black,
// and (with `show_breaks`) the first incomplete front, its nodes of another label as dark
// spheres. Lifted off the
// surface along the node normals so that they are not lost in it. Returns the radius the
// rings reach.
double addSafetyRings(render::Scene& scene, const Analysis& a, int node, double line_px,
                      bool show_breaks, int color_max_order) {
  const SafetyRings rings = safetyRings(a, node);
  const double lift = 0.3 * spacing(a);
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
    const Rgb color =
        !complete ? Rgb(0.55f, 0.55f, 0.55f)
        : order == jmax
            ? Rgb(0.0f, 0.0f, 0.0f)
            : render::viridis(color_max_order > 1 ? (order - 1.0) / (color_max_order - 1.0) : 0.0);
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
          scene.spheres.push_back({lifted(m), 0.22 * spacing(a), Rgb(0.12f, 0.12f, 0.12f)});
    }
  }
  return reach;
}

// The colour bar of the safety rings' orders WF_1 ... WF_jmax (viridis), nullopt below 2.
std::optional<render::ColorBarOptions> safetyOrderBar(int jmax) {
  if (jmax < 2) return std::nullopt;  // WF_1 ... WF_jmax-1 in viridis; WF_jmax is black
  render::ColorBarOptions bar;
  bar.colormap = render::Colormap::kViridis;
  bar.range = {1.0, static_cast<double>(jmax)};
  bar.label = "order j";
  bar.target_ticks = std::min(jmax, 6);
  return bar;
}

// How the picture of a grasp is set up: the camera looks perpendicular to PQ (both contacts
// apart on the image) from the side nearest the object views' direction, the object's up at
// the top; the hand moves across PQ in the image plane, from the side that needs the shorter
// fingers without passing through the object (from above on a tie).
struct GraspPose {
  Vec3 p, q, n_p, n_q;
  Vec3 approach;        // the direction the hand moves in, orthogonal to PQ
  Vec3 view_direction;  // from the eye towards the object, orthogonal to PQ
  Vec3 image_up;        // orthogonal to PQ and the view direction
  double finger_width = 0, finger_depth = 0, opening = 0;
};

GraspPose graspPose(const Analysis& a, const ObjectDisplay& d, const Grasp& g) {
  GraspPose pose;
  pose.p = nodePosition(a, g.p);
  pose.q = nodePosition(a, g.q);
  pose.n_p = nodeNormal(a, g.p).normalized();
  pose.n_q = nodeNormal(a, g.q).normalized();
  const GripperGeometry& gripper = a.grasp_options.gripper;
  pose.finger_width = gripper.width > 0 ? gripper.width : 0.08 * d.frame.radius;
  pose.opening = 0.05 * d.frame.radius;  // the hand is drawn opened by this on each side
  const Vec3 along = (pose.q - pose.p).normalized();

  const Vec3 iso = objectCamera(d).direction();
  Vec3 view = iso - iso.dot(along) * along;
  if (view.norm() < 1e-6) view = d.axes.front - d.axes.front.dot(along) * along;
  if (view.norm() < 1e-6) view = d.axes.up - d.axes.up.dot(along) * along;
  view.normalize();
  // The object stands as it does in the other views: its up is the image's up.
  pose.view_direction = view;
  pose.image_up = imageUpFor(view, d.axes);
  // The hand moves across PQ within the image plane, from above where it can.
  Vec3 across = along.cross(view).normalized();
  if (across.dot(pose.image_up) > 0) across = -across;

  // How far the object reaches behind the contacts within the palm's footprint, and whether a
  // finger's way in (outside its contact along PQ) crosses the object.
  const Vec3 middle = 0.5 * (pose.p + pose.q);
  const double half_span = 0.5 * (pose.q - pose.p).norm() + pose.opening + 0.3 * pose.finger_width;
  auto behind = [&](const Vec3& approach) {
    const Vec3 lateral = along.cross(approach);
    double extent = 0;
    for (Eigen::Index v = 0; v < d.mesh.vertices.rows(); ++v) {
      const Vec3 r = d.mesh.vertices.row(v).transpose() - middle;
      if (std::abs(r.dot(lateral)) <= 0.5 * pose.finger_width &&
          std::abs(r.dot(along)) <= half_span)
        extent = std::max(extent, -r.dot(approach));
    }
    return extent;
  };
  // In the image plane only, so that the hand reads as a U on the picture.
  double best_cost = 1e300;
  for (int side : {1, -1}) {  // the hand from above first, then from below
    const Vec3 approach = side * across;
    const double depth =
        gripper.depth > 0
            ? gripper.depth
            : std::max(0.3 * d.frame.radius, (behind(approach) + 0.08 * d.frame.radius) / 0.75);
    // A finger is blocked when some vertex of the object lies in the box it sweeps on its
    // way in, from behind the palm to the contact (display meshes have short edges).
    bool blocked = false;
    const Vec3 lateral = along.cross(approach);
    const double thickness = 0.3 * pose.finger_width;
    for (Eigen::Index v = 0; v < d.mesh.vertices.rows() && !blocked; ++v) {
      const Vec3 r = d.mesh.vertices.row(v).transpose() - middle;
      const double x = std::abs(r.dot(along)) - (half_span - thickness);  // into the finger
      const double back = -r.dot(approach);
      blocked = x >= 0 && x <= thickness && std::abs(r.dot(lateral)) <= 0.5 * pose.finger_width &&
                back >= 0 && back <= 0.75 * depth;
    }
    // Shorter fingers first; a small price for coming from below.
    const double cost = depth * (side < 0 ? 1.05 : 1.0) + (blocked ? 1e3 : 0.0);
    if (cost < best_cost) {
      best_cost = cost;
      pose.approach = approach;
      pose.finger_depth = depth;
    }
  }
  return pose;
}

// The grasp's glyphs: contact spheres, normals, the line PQ and the hand, opened slightly so
// that the contacts stay in sight (the pre-grasp pose).
void addGraspGlyphs(render::Scene& scene, const GraspPose& pose, double contact_radius,
                    const Rgb& contact, bool with_gripper) {
  scene.spheres.push_back({pose.p, contact_radius, contact});
  scene.spheres.push_back({pose.q, contact_radius, contact});
  const double normal_length = 6.0 * contact_radius;
  for (const auto& [point, normal] : {std::pair(pose.p, pose.n_p), std::pair(pose.q, pose.n_q)}) {
    render::Arrow arrow;
    arrow.origin = point;
    arrow.direction = normal;
    arrow.length = normal_length;
    arrow.color = kNormalColor;
    arrow.shaft_radius = 0.22 * contact_radius;
    scene.arrows.push_back(arrow);
  }
  render::Segment line;
  line.a = pose.p;
  line.b = pose.q;
  line.width = 0.3 * contact_radius;
  line.width_unit = render::WidthUnit::kWorld;
  line.color = kLineColor;
  scene.segments.push_back(line);
  if (with_gripper) {
    const Vec3 along = (pose.q - pose.p).normalized();
    render::ParallelGripper hand;
    hand.p = pose.p - pose.opening * along;
    hand.q = pose.q + pose.opening * along;
    hand.approach = pose.approach;
    hand.finger_width = pose.finger_width;
    hand.finger_depth = pose.finger_depth;
    hand.color = kGripperColor;
    scene.grippers.push_back(hand);
  }
}

std::string featureLine(const PairFeatures& f) {
  return "\u03c4 = " + general(f.tau) + "   \u03c3 = " + general(f.sigma) +
         "   \u03b1 = " + degrees(f.alpha) + "   \u03bb = " + fixed(f.lambda, 3) +
         "   \u03c7 = " + fixed(f.chi, 3) + "   \u03c1 = " + fixed(f.rho, 3);
}

std::string factorLine(const PairQuality& q) {
  const PairFactors& f = q.factors;
  return "F = " + fixed(q.quality, 4) + " = F\u03c4 " + general(f.tau) + " \u00b7 F\u03c3 " +
         general(f.sigma) + " \u00b7 F\u03b1 " + fixed(f.alpha, 3) + " \u00b7 F\u03bb " +
         fixed(f.lambda, 3) + " \u00b7 F\u03c7 " + fixed(f.chi, 3) + " \u00b7 F\u03c1 " +
         fixed(f.rho, 3);
}

// The glyphs of the grasp of rank `rank` (contacts, normals, PQ, the hand and, with `rings`, the
// safety rings) added to `scene`, and how to look at them.
GraspLayer graspGlyphs(render::Scene& scene, const Analysis& a, const ObjectDisplay& d, int rank,
                       bool rings) {
  const Grasp& g = a.grasps.search.top.at(static_cast<size_t>(rank - 1));
  const GraspPose pose = graspPose(a, d, g);
  const size_t first_hand = scene.grippers.size(), first_arrow = scene.arrows.size();
  const double contact_radius = 0.035 * d.frame.radius;
  addGraspGlyphs(scene, pose, contact_radius, contactColor(), true);
  if (rings) {
    const auto& order = a.grasps.safety.complete_order;
    const int max_order =
        std::max(order[static_cast<size_t>(g.p)], order[static_cast<size_t>(g.q)]);
    addSafetyRings(scene, a, g.p, 1.5, false, max_order);
    addSafetyRings(scene, a, g.q, 1.5, false, max_order);
  }
  GraspLayer layer;
  layer.p_unit = pose.p;
  layer.q_unit = pose.q;
  layer.approach = pose.approach;
  layer.view_direction = pose.view_direction;
  layer.image_up = pose.image_up;
  // The hand's corners and the normals' tips, so that views can fit them.
  std::vector<Vec3> extra;
  for (size_t i = first_hand; i < scene.grippers.size(); ++i)
    for (const render::OrientedBox& box : render::gripperBoxes(scene.grippers[i]))
      for (int corner = 0; corner < 8; ++corner) {
        const Vec3 signs((corner & 1) ? 1 : -1, (corner & 2) ? 1 : -1, (corner & 4) ? 1 : -1);
        extra.push_back(box.center + box.axes * signs.cwiseProduct(box.half_extents));
      }
  for (size_t i = first_arrow; i < scene.arrows.size(); ++i) {
    const render::Arrow& arrow = scene.arrows[i];
    extra.push_back(arrow.origin + arrow.length * arrow.direction.normalized());
  }
  layer.fit_points.resize(static_cast<Eigen::Index>(extra.size()), 3);
  for (size_t i = 0; i < extra.size(); ++i)
    layer.fit_points.row(static_cast<Eigen::Index>(i)) = extra[i].transpose();
  return layer;
}

// The picture of one grasp: the object see-through with the contacts' regions tinted, the
// glyphs, and the safety rings around both contacts.
Panel graspPanel(const Analysis& a, const ObjectDisplay& d, int rank) {
  const auto& top = a.grasps.search.top;
  const Grasp& g = top.at(static_cast<size_t>(rank - 1));
  PanelView view;
  // Only the contacts' two regions in their (pale) colours: σ at a glance.
  const auto& kernel = a.grasps.snr.node_kernel;
  const int kp = kernel[static_cast<size_t>(g.p)], kq = kernel[static_cast<size_t>(g.q)];
  const std::vector<int> labels = carryLabelsToFaces(d, kernel);
  render::Colors colors(static_cast<Eigen::Index>(labels.size()), 3);
  for (size_t f = 0; f < labels.size(); ++f) {
    const int k = labels[f];
    const Rgb c = k == -2                            ? uncoveredColor()
                  : (k >= 0 && (k == kp || k == kq)) ? lighten(kernelColor(k), 0.35f)
                                                     : objectColor();
    colors.row(static_cast<Eigen::Index>(f)) = c.transpose();
  }
  render::Mesh object = coloredObject(d, colors);
  object.opacity = 0.6f;
  view.scene.meshes.push_back(std::move(object));
  const GraspLayer grasp = graspGlyphs(view.scene, a, d, rank, true);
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
      general(a.normalization.lengthToInput((grasp.q_unit - grasp.p_unit).norm()), 4) +
      " input units");
  panel.legend = {{contactColor(), "contacts P, Q"},
                  {lighten(kernelColor(kp), 0.35f), "P's region " + kernelName(kp)},
                  {lighten(kernelColor(kq), 0.35f), "Q's region " + kernelName(kq)},
                  {kNormalColor, "normals"},
                  {kGripperColor, "gripper (opened)"},
                  {render::viridis(0.5), "safety rings WF\u2081\u2026"},
                  {Rgb(0, 0, 0), "WF_jmax (last complete)"}};
  return panel;
}

// The object with nothing on it, for panels whose subject is missing.
PanelView plainObjectView(const ObjectDisplay& d) {
  PanelView view;
  render::Mesh mesh = d.mesh;
  mesh.color = objectColor();
  view.scene.meshes.push_back(std::move(mesh));
  view.camera = objectCamera(d);
  view.fit_points = d.fit_points;
  return view;
}

const char* const kNoGrasp = "no grasp: no force-closure pair between two kernels";

}  // namespace

// ---- Public.

std::string subscript(int n) {
  static const char* const kDigits[] = {"\u2080", "\u2081", "\u2082", "\u2083", "\u2084",
                                        "\u2085", "\u2086", "\u2087", "\u2088", "\u2089"};
  std::string s;
  for (char c : std::to_string(n)) s += kDigits[c - '0'];
  return s;
}

ViewAxes viewAxesFor(const std::string& up_axis) {
  std::string name = up_axis;
  double sign = 1;
  if (!name.empty() && (name[0] == '-' || name[0] == '+')) {
    sign = name[0] == '-' ? -1 : 1;
    name.erase(0, 1);
  }
  Vec3 up;
  if (name == "x" || name == "X") {
    up = Vec3::UnitX();
  } else if (name == "y" || name == "Y") {
    up = Vec3::UnitY();
  } else if (name == "z" || name == "Z") {
    up = Vec3::UnitZ();
  } else {
    throw UsageError("--up must be x, y, z, -x, -y or -z, got '" + up_axis + "'");
  }
  ViewAxes axes;
  axes.up = sign * up;
  // The front view looks from -y for z-up objects and from +z for y-up ones (the two
  // conventions of scanned models), from +z for x-up.
  axes.front = name == "z" || name == "Z" ? Vec3(-Vec3::UnitY()) : Vec3(Vec3::UnitZ());
  return axes;
}

render::Camera fitCamera(const render::Camera& camera, const render::Points& points, int width,
                         int height, double padding) {
  if (points.rows() == 0 || width < 1 || height < 1) return camera;
  const Vec3 dir = camera.direction();
  const Vec3 up = camera.up();
  const Vec3 right = dir.cross(up);
  const Vec3 c0 = camera.center();
  // Centre the points' extent across the view, then back off until the farthest-out point
  // fits its half field of view (perspective: a nearer point needs more room).
  double x_lo = 1e300, x_hi = -1e300, y_lo = 1e300, y_hi = -1e300, z_lo = 1e300;
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const Vec3 r = points.row(i).transpose() - c0;
    x_lo = std::min(x_lo, r.dot(right));
    x_hi = std::max(x_hi, r.dot(right));
    y_lo = std::min(y_lo, r.dot(up));
    y_hi = std::max(y_hi, r.dot(up));
    z_lo = std::min(z_lo, r.dot(dir));
  }
  const Vec3 center = c0 + 0.5 * (x_lo + x_hi) * right + 0.5 * (y_lo + y_hi) * up;
  const double tan_y =
      std::tan(0.5 * render::Camera::kFovYDegrees * kPi / 180.0) * (1 - 2 * padding);
  const double tan_x = tan_y * width / height;
  double distance = 0;
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const Vec3 r = points.row(i).transpose() - center;
    const double z = r.dot(dir);
    distance =
        std::max({distance, std::abs(r.dot(right)) / tan_x - z, std::abs(r.dot(up)) / tan_y - z});
  }
  // Keep the eye in front of every point, with room for the near plane.
  distance = std::max(distance, 1.2 * (-z_lo + 1e-6));
  if (!(distance > 0)) return camera;
  // Camera::distance = radius * margin / sin(min half angle): solve for the radius.
  const double half_y = 0.5 * render::Camera::kFovYDegrees * kPi / 180.0;
  const double half_x = std::atan(std::tan(half_y) * width / height);
  render::Camera fitted(center, distance * std::sin(std::min(half_x, half_y)) / camera.margin());
  fitted.setMargin(camera.margin());
  fitted.lookAlong(dir, up);
  return fitted;
}

Rgb contactColor() { return Rgb(0.92f, 0.02f, 0.02f); }
Rgb foldedColor() { return Rgb(0.9f, 0.0f, 0.9f); }
Rgb bridgingColor() { return Rgb(1.0f, 0.55f, 0.0f); }
Rgb objectColor() { return Rgb(0.86f, 0.87f, 0.9f); }
Rgb uncoveredColor() { return Rgb(0.93f, 0.93f, 0.93f); }

ObjectDisplay prepareObjectDisplay(const Analysis& a, const ViewAxes& axes) {
  ObjectDisplay d;
  d.axes = axes;
  const double node_spacing = spacing(a);
  d.mesh = splitAtCreases(subdivideForDisplay(a.mesh_unit, 0.5 * node_spacing));
  d.mesh.color = objectColor();

  // The framing sphere: centred on the bounding box, through the farthest vertex.
  const Vec3 lo = a.mesh_unit.vertices.colwise().minCoeff().transpose();
  const Vec3 hi = a.mesh_unit.vertices.colwise().maxCoeff().transpose();
  d.frame.center = 0.5 * (lo + hi);
  d.frame.radius = 0;
  for (int v = 0; v < a.mesh_unit.vertexCount(); ++v)
    d.frame.radius =
        std::max(d.frame.radius, (a.mesh_unit.vertices.row(v).transpose() - d.frame.center).norm());
  if (!(d.frame.radius > 0)) d.frame.radius = 1;
  const int stride = std::max(1, a.mesh_unit.vertexCount() / 4000);
  d.fit_points.resize((a.mesh_unit.vertexCount() + stride - 1) / stride, 3);
  for (int v = 0, row = 0; v < a.mesh_unit.vertexCount(); v += stride, ++row)
    d.fit_points.row(row) = a.mesh_unit.vertices.row(v);

  // TR's values reach the object through TR's own surface: the nearest point of TR's patch
  // triangulation, interpolated between its three nodes (vertices) or its nearest node (faces).
  d.cover_distance = node_spacing;
  const int n = a.model.nodeCount();
  const int vertices = static_cast<int>(d.mesh.vertices.rows());
  const int faces = static_cast<int>(d.mesh.triangles.rows());
  d.vertex_nodes.setZero(vertices, 3);
  d.vertex_weights.setZero(vertices, 3);
  d.face_node.assign(static_cast<size_t>(faces), -1);
  if (n < 3) return d;
  const TriangleMesh tr = triangulatePatches(a.model.sphere, a.model.positions());
  const SurfaceQuery tr_surface(tr);
  auto locate = [&](const Vec3& p, Eigen::Vector3i& nodes, Vec3& weights) {
    const ClosestPoint c = tr_surface.closestPoint(p);
    if (c.triangle < 0) return false;
    nodes = tr.triangles.row(c.triangle).transpose();
    weights =
        barycentric(c.point, tr.vertices.row(nodes[0]).transpose(),
                    tr.vertices.row(nodes[1]).transpose(), tr.vertices.row(nodes[2]).transpose());
    return c.distance <= d.cover_distance;
  };
#pragma omp parallel for schedule(static)
  for (int v = 0; v < vertices; ++v) {
    Eigen::Vector3i nodes;
    Vec3 weights;
    if (locate(d.mesh.vertices.row(v).transpose(), nodes, weights)) {
      d.vertex_nodes.row(v) = nodes.transpose();
      d.vertex_weights.row(v) = weights.transpose();
    }
  }
  // A face takes the node with the largest weight summed over its three corners (TR's nearest
  // node to it, without another query); a face none of whose corners TR covers is uncovered.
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

// ---- Layers.

render::Colors kernelRegionColors(const Analysis& a, const ObjectDisplay& d) {
  return regionFaceColors(a, d, 0.0f);
}

std::vector<SurfaceLabel> kernelRegionLabels(const Analysis& a) {
  std::vector<SurfaceLabel> labels;
  for (const DirectionKernel& k : a.grasps.snr.kernels) {
    if (k.id >= kNamedKernels) break;
    const int node = regionLabelNode(a, k.id);
    if (node < 0) continue;
    labels.push_back(
        {{nodePosition(a, node), kernelName(k.id), Rgb(0.1f, 0.1f, 0.1f)}, nodeNormal(a, node)});
  }
  return labels;
}

std::optional<ScalarColoring> coneCurvatureColoring(const Analysis& a, const ObjectDisplay& d,
                                                    int order) {
  const Eigen::MatrixXd& cc = a.model.cone_curvature;
  if (order < 1 || order > cc.cols()) return std::nullopt;
  ScalarColoring out;
  const Eigen::VectorXd values = cc.col(order - 1);
  // Colours span +-(98th percentile of |CC|): one spike must not wash out the rest.
  std::vector<double> magnitudes(static_cast<size_t>(values.size()));
  for (Eigen::Index i = 0; i < values.size(); ++i)
    magnitudes[static_cast<size_t>(i)] = std::abs(values[i]);
  double limit = 1e-6;
  if (!magnitudes.empty()) {
    const auto at =
        magnitudes.begin() + static_cast<std::ptrdiff_t>(0.98 * (magnitudes.size() - 1));
    std::nth_element(magnitudes.begin(), at, magnitudes.end());
    limit = std::max(limit, *at);
  }
  const render::ScalarRange range{-limit, limit};
  out.vertex_colors =
      render::mapScalars(render::Colormap::kDiverging, carryToVertices(d, values), range);
  render::ColorBarOptions bar;
  bar.colormap = render::Colormap::kDiverging;
  bar.range = range;
  bar.label = "CC" + subscript(order) + " (rad)";
  out.color_bar = bar;
  std::vector<double> sorted(values.data(), values.data() + values.size());
  std::sort(sorted.begin(), sorted.end());
  if (!sorted.empty())
    out.summary = "over TR's nodes: min " + fixed(sorted.front(), 3) + ", median " +
                  fixed(sorted[sorted.size() / 2], 3) + ", max " + fixed(sorted.back(), 3) +
                  "; convex > 0 red, concave < 0 blue";
  return out;
}

ScalarColoring fitDistanceColoring(const Analysis& a, const ObjectDisplay& d) {
  const MwsModel& model = a.model;
  const int n = model.nodeCount();
  Eigen::VectorXd distance(n);
  for (int i = 0; i < n; ++i) distance[i] = model.fit.node_distance[static_cast<size_t>(i)];
  ScalarColoring out;
  const render::ScalarRange range{0.0, std::max(model.fit.quality.max_distance, 0.01)};
  out.vertex_colors =
      render::mapScalars(render::Colormap::kViridis, carryToVertices(d, distance), range);
  out.color_bar.colormap = render::Colormap::kViridis;
  out.color_bar.range = range;
  out.color_bar.label = "fit distance (unit)";
  out.summary = "fit distance node to S: mean " + general(model.fit.quality.mean_distance) +
                ", max " + general(model.fit.quality.max_distance) + " unit = " +
                general(a.normalization.lengthToInput(model.fit.quality.max_distance)) +
                " input units";
  return out;
}

GraspLayer addGraspLayer(render::Scene& scene, const Analysis& a, const ObjectDisplay& d, int rank,
                         bool safety_rings) {
  const auto& top = a.grasps.search.top;
  if (rank < 1 || rank > static_cast<int>(top.size()))
    throw std::out_of_range("grasp rank " + std::to_string(rank) + " of " +
                            std::to_string(top.size()));
  return graspGlyphs(scene, a, d, rank, safety_rings);
}

std::optional<render::ColorBarOptions> addSafetyLayer(render::Scene& scene, const Analysis& a,
                                                      double line_px) {
  const auto& top = a.grasps.search.top;
  if (top.empty()) return std::nullopt;
  const Grasp& g = top.front();
  const auto& complete_order = a.grasps.safety.complete_order;
  const int jmax_all =
      std::max(complete_order[static_cast<size_t>(g.p)], complete_order[static_cast<size_t>(g.q)]);
  for (int node : {g.p, g.q}) {
    addSafetyRings(scene, a, node, line_px, true, jmax_all);
    scene.spheres.push_back({nodePosition(a, node), 0.3 * spacing(a), contactColor()});
  }
  return safetyOrderBar(jmax_all);
}

Panel inputPanel(const Analysis& a, const ObjectDisplay& d) {
  Panel panel;
  panel.name = "01-input";
  panel.title = "Input: " + fileName(a.mesh_path);
  PanelView view = plainObjectView(d);
  // The input's own edges, where there are few enough to read.
  const TriangleMesh& m = a.mesh_unit;
  if (m.triangleCount() <= 4000) {
    std::vector<std::uint64_t> keys;
    for (int t = 0; t < m.triangleCount(); ++t)
      for (int k = 0; k < 3; ++k)
        keys.push_back(edgeKey(m.triangles(t, k), m.triangles(t, (k + 1) % 3)));
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    for (std::uint64_t key : keys) {
      render::Segment s;
      s.a = m.vertices.row(static_cast<int>(key & 0xffffffffu)).transpose();
      s.b = m.vertices.row(static_cast<int>(key >> 32)).transpose();
      s.width = 1.0;
      s.color = kWireColor;
      view.scene.segments.push_back(s);
    }
  }
  panel.views.push_back(std::move(view));
  const Vec3 extent =
      (a.mesh_input.vertices.colwise().maxCoeff() - a.mesh_input.vertices.colwise().minCoeff())
          .transpose();
  panel.notes.push_back(std::to_string(a.mesh_input.vertexCount()) + " vertices, " +
                        std::to_string(a.mesh_input.triangleCount()) + " triangles (" +
                        a.load.format + "); extent " + general(extent.x()) + " \u00d7 " +
                        general(extent.y()) + " \u00d7 " + general(extent.z()) + " input units");
  const MeshTopology& t = a.topology;
  std::string topology = t.watertight ? "watertight" : "open";
  if (t.boundary_edges > 0)
    topology += ", " + std::to_string(t.boundary_edges) + " boundary edges in " +
                std::to_string(t.boundary_loops) + " loops";
  if (t.genus) topology += ", genus " + std::to_string(*t.genus);
  topology +=
      ", " + std::to_string(t.components) + (t.components == 1 ? " component" : " components");
  panel.notes.push_back(topology);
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
  render::Mesh mesh;
  mesh.vertices = tr.vertices;
  mesh.triangles = tr.triangles;
  Eigen::VectorXd distance(n);
  for (int i = 0; i < n; ++i) distance[i] = model.fit.node_distance[static_cast<size_t>(i)];
  const render::ScalarRange range{0.0, std::max(q.max_distance, 0.01)};
  mesh.vertex_colors = render::mapScalars(render::Colormap::kViridis, distance, range);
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
        s.color = kModelWireColor;
        view.scene.segments.push_back(s);
      }
    }
  const double r = 0.4 * spacing(a);
  for (int i = 0; i < n; ++i) {
    if (model.fit.bridging[static_cast<size_t>(i)])
      view.scene.spheres.push_back({nodePosition(a, i), r, bridgingColor()});
    else if (model.fit.folded[static_cast<size_t>(i)])
      view.scene.spheres.push_back({nodePosition(a, i), r, foldedColor()});
  }
  view.camera = objectCamera(d);
  view.fit_points = model.positions();
  panel.views.push_back(std::move(view));
  render::ColorBarOptions bar;
  bar.colormap = render::Colormap::kViridis;
  bar.range = range;
  bar.label = "fit distance";
  panel.color_bar = bar;
  panel.legend = {{foldedColor(), "folded: " + std::to_string(q.folded_nodes)},
                  {bridgingColor(), "bridging: " + std::to_string(q.bridging_nodes)}};
  panel.notes.push_back(std::to_string(n) + " nodes (level " + std::to_string(model.sphere.level) +
                        "), fit distance (node to S): mean " + general(q.mean_distance) + ", max " +
                        general(q.max_distance) + " unit = " +
                        general(a.normalization.lengthToInput(q.max_distance)) + " input units");
  panel.notes.push_back("S to TR: mean " + general(q.coverage_mean) + ", max " +
                        general(q.coverage_max) + " unit; spacing " + general(q.spacing_mean) +
                        " \u00b1 " + fixed(100 * q.spacing_spread, 0) + "%");
  return panel;
}

Panel votesPanel(const Analysis& a, const ObjectDisplay& d) {
  Panel panel;
  panel.name = "03-votes";
  panel.title = "Votes g on TI (Figs. 4, 5b)";
  const TessellatedSphere& ti = a.model.sphere;
  const std::vector<int>& g = a.grasps.snr.votes;
  const int n = ti.nodeCount();
  const int g_max = g.empty() ? 1 : std::max(1, *std::max_element(g.begin(), g.end()));
  // Each TI node is a triangle of G: its cell, coloured by g; a spike out of it as long as g.
  render::Scene scene;
  render::Mesh primal;
  primal.vertices = ti.primal.vertices;
  primal.triangles = ti.primal.triangles;
  primal.face_colors.resize(n, 3);
  primal.shading = render::Shading::kFlat;
  primal.wireframe_width = n <= 5120 ? 0.6f : 0.0f;
  primal.wireframe_color = Rgb(0.72f, 0.72f, 0.72f);
  int voted = 0, arg_max = 0;
  for (int j = 0; j < n; ++j) {
    const int votes = g[static_cast<size_t>(j)];
    if (votes > g[static_cast<size_t>(arg_max)]) arg_max = j;
    const double t = static_cast<double>(votes) / g_max;
    primal.face_colors.row(j) =
        (votes > 0 ? render::viridis(t) : Rgb(0.95f, 0.95f, 0.95f)).transpose();
    if (votes <= 0) continue;
    ++voted;
    render::Segment spike;
    spike.a = ti.directions.row(j).transpose();
    spike.b = (1.0 + 0.28 * t) * spike.a;
    spike.width = 1.0 + 3.0 * std::sqrt(t);
    spike.color = render::viridis(t);
    scene.segments.push_back(spike);
  }
  scene.meshes.push_back(std::move(primal));
  const double radius = 1.3;
  for (bool opposite : {false, true}) {
    PanelView view;
    view.scene = scene;
    view.camera = sphereCamera(d, opposite, radius);
    view.caption = opposite ? "far side" : "as the object view";
    panel.views.push_back(std::move(view));
  }
  render::ColorBarOptions bar;
  bar.colormap = render::Colormap::kViridis;
  bar.range = {0.0, static_cast<double>(g_max)};
  bar.label = "votes g";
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
  render::Scene scene;
  render::Mesh primal;
  primal.vertices = ti.primal.vertices;
  primal.triangles = ti.primal.triangles;
  primal.face_colors.resize(n, 3);
  for (int j = 0; j < n; ++j) {
    const int k = snr.ti_node_kernel[static_cast<size_t>(j)];
    const Rgb c = k >= 0                                  ? kernelColor(k)
                  : snr.votes[static_cast<size_t>(j)] > 0 ? kVotedColor
                                                          : Rgb(0.95f, 0.95f, 0.95f);
    primal.face_colors.row(j) = c.transpose();
  }
  primal.shading = render::Shading::kFlat;
  primal.wireframe_width = n <= 5120 ? 0.6f : 0.0f;
  primal.wireframe_color = Rgb(0.6f, 0.6f, 0.6f);
  scene.meshes.push_back(std::move(primal));
  for (const DirectionKernel& k : snr.kernels) {
    render::Arrow arrow;
    arrow.origin = k.normal;
    arrow.direction = k.normal;
    arrow.length = 0.3;
    arrow.color = kernelColor(k.id);
    arrow.shaft_radius = 0.012;
    scene.arrows.push_back(arrow);
  }
  for (bool opposite : {false, true}) {
    PanelView view;
    view.scene = scene;
    view.camera = sphereCamera(d, opposite, 1.32);
    const Vec3 to_eye = -view.camera.direction();
    int labelled = 0;
    for (const DirectionKernel& k : snr.kernels) {
      if (labelled >= kNamedKernels || k.amplitude_percent < 1.0) break;
      if (k.normal.dot(to_eye) < 0.25) continue;
      view.labels.push_back({1.36 * k.normal, kernelName(k.id) + " " + percent(k.amplitude_percent),
                             Rgb(0.1f, 0.1f, 0.1f)});
      ++labelled;
    }
    view.caption = opposite ? "far side" : "as the object view";
    panel.views.push_back(std::move(view));
  }
  panel.legend = kernelLegend(a);
  panel.legend.push_back({kVotedColor, "votes, no kernel"});
  double total = 0;
  for (const DirectionKernel& k : snr.kernels) total += k.amplitude_percent;
  panel.notes.push_back(std::to_string(snr.kernels.size()) + " kernels hold " + percent(total) +
                        " of the votes; amplitude m(k) in % of n (eq. 3), arrows: normals (eq. 4)");
  return panel;
}

Panel kernelRegionsPanel(const Analysis& a, const ObjectDisplay& d) {
  Panel panel;
  panel.name = "05-kernel-regions";
  panel.title = "Kernel regions on the object (Figs. 5d, 6b)";
  const render::Colors colors = regionFaceColors(a, d, 0.0f);
  const auto& kernels = a.grasps.snr.kernels;
  for (bool opposite : {false, true}) {
    PanelView view;
    view.scene.meshes.push_back(coloredObject(d, colors));
    view.camera = opposite ? oppositeCamera(d) : objectCamera(d);
    view.fit_points = d.fit_points;
    const Vec3 to_eye = -view.camera.direction();
    for (const SurfaceLabel& label : kernelRegionLabels(a))
      if (label.normal.dot(to_eye) >= 0.3) view.labels.push_back(label.label);
    view.caption = opposite ? "far side" : "front";
    panel.views.push_back(std::move(view));
  }
  panel.legend = kernelLegend(a);
  panel.legend.push_back({render::noneColor(), "no kernel"});
  if (d.uncovered_faces > 0) panel.legend.push_back({uncoveredColor(), "not reached by TR"});
  int in_kernel = 0;
  for (int k : a.grasps.snr.node_kernel) in_kernel += k >= 0;
  panel.notes.push_back(std::to_string(kernels.size()) + " kernels; " + std::to_string(in_kernel) +
                        " of " + std::to_string(a.model.nodeCount()) +
                        " TR nodes lie in a region (the others are never contacts)");
  return panel;
}

Panel coneCurvaturePanel(const Analysis& a, const ObjectDisplay& d, int order) {
  Panel panel;
  char name[32];
  std::snprintf(name, sizeof name, "%02d-cone-curvature-%d",
                order == 2   ? 6
                : order == 5 ? 7
                             : 8,
                order);
  panel.name = name;
  panel.title = "Cone curvature CC" + subscript(order) + " (Fig. 8)";
  const Eigen::MatrixXd& cc = a.model.cone_curvature;
  if (order < 1 || order > cc.cols()) {
    panel.views.push_back(plainObjectView(d));
    panel.notes.push_back("CC" + subscript(order) + " was not computed (max order " +
                          std::to_string(cc.cols()) + ")");
    return panel;
  }
  const ScalarColoring coloring = *coneCurvatureColoring(a, d, order);
  PanelView view;
  render::Mesh mesh = d.mesh;
  mesh.vertex_colors = coloring.vertex_colors;
  view.scene.meshes.push_back(std::move(mesh));
  view.camera = objectCamera(d);
  view.fit_points = d.fit_points;
  panel.views.push_back(std::move(view));
  panel.color_bar = coloring.color_bar;
  if (!coloring.summary.empty()) panel.notes.push_back(coloring.summary);
  if (d.uncovered_faces > 0) panel.legend.push_back({render::noneColor(), "not reached by TR"});
  return panel;
}

Panel safetyWavefrontsPanel(const Analysis& a, const ObjectDisplay& d) {
  Panel panel;
  panel.name = "09-safety-wavefronts";
  panel.title = "Safety distance: complete wave-fronts (Fig. 9)";
  const auto& top = a.grasps.search.top;
  if (top.empty()) {
    panel.views.push_back(plainObjectView(d));
    panel.notes.push_back(kNoGrasp);
    return panel;
  }
  const Grasp& g = top.front();
  const auto& complete_order = a.grasps.safety.complete_order;
  const int jmax_all =
      std::max(complete_order[static_cast<size_t>(g.p)], complete_order[static_cast<size_t>(g.q)]);
  for (int node : {g.p, g.q}) {
    const int label = a.grasps.snr.node_kernel[static_cast<size_t>(node)];
    PanelView view;
    render::Colors colors(d.mesh.triangles.rows(), 3);
    const std::vector<int> labels = carryLabelsToFaces(d, a.grasps.snr.node_kernel);
    for (size_t f = 0; f < labels.size(); ++f) {
      const Rgb c = labels[f] == -2      ? uncoveredColor()
                    : labels[f] == label ? lighten(kernelColor(label), 0.4f)
                                         : Rgb(0.8f, 0.8f, 0.8f);
      colors.row(static_cast<Eigen::Index>(f)) = c.transpose();
    }
    view.scene.meshes.push_back(coloredObject(d, colors));
    const double reach = addSafetyRings(view.scene, a, node, 2.0, true, jmax_all);
    const double contact_radius = 0.3 * spacing(a);
    view.scene.spheres.push_back({nodePosition(a, node), contact_radius, contactColor()});
    const Vec3 normal = nodeNormal(a, node).normalized();
    view.camera = render::Camera(nodePosition(a, node), std::max(1.15 * reach, 3.0 * spacing(a)));
    view.camera.lookAlong(-normal, imageUpFor(normal, d.axes));
    const int jmax = a.grasps.safety.complete_order[static_cast<size_t>(node)];
    const double rho = a.grasps.safety.rho[static_cast<size_t>(node)];
    view.caption = std::string(node == g.p ? "P" : "Q") + " (node " + std::to_string(node) + ", " +
                   kernelName(label) + "): j_max = " + std::to_string(jmax) +
                   ", \u03c1 = " + fixed(rho, 3);
    panel.views.push_back(std::move(view));
  }
  panel.color_bar = safetyOrderBar(jmax_all);
  panel.legend = {{Rgb(0, 0, 0), "WF_jmax: last complete"},
                  {Rgb(0.55f, 0.55f, 0.55f), "first incomplete"},
                  {Rgb(0.12f, 0.12f, 0.12f), "its nodes of another label"},
                  {contactColor(), "contact"}};
  panel.notes.push_back(
      "best grasp: WF_j complete when all its nodes carry the contact's "
      "kernel; \u03c1 = distance to WF_jmax (unit), \u03c1(P,Q) = " +
      fixed(g.quality.features.rho, 3) + " = " +
      general(a.normalization.lengthToInput(g.quality.features.rho)) + " input units");
  return panel;
}

Panel bestGraspPanel(const Analysis& a, const ObjectDisplay& d) {
  if (a.grasps.search.top.empty()) {
    Panel panel;
    panel.views.push_back(plainObjectView(d));
    panel.notes.push_back(kNoGrasp);
    panel.name = "10-best-grasp";
    panel.title = "Best grasp (Figs. 7, 13a)";
    return panel;
  }
  Panel panel = graspPanel(a, d, 1);
  panel.name = "10-best-grasp";
  panel.title = "Best grasp, F = " + fixed(a.grasps.search.top.front().quality.quality, 3) +
                " (Figs. 7, 13a)";
  return panel;
}

Panel kernelPairsPanel(const Analysis& a, const ObjectDisplay& d) {
  Panel panel;
  panel.name = "11-kernel-pairs";
  panel.title = "Best grasps of the strongest kernel pairs (Fig. 13b)";
  const auto& kernels = a.grasps.snr.kernels;
  std::vector<const KernelPairGrasps*> pairs;
  for (const KernelPairGrasps& pair : a.grasps.search.kernel_pairs)
    if (!pair.grasps.empty()) pairs.push_back(&pair);
  auto strength = [&](const KernelPairGrasps* p) {
    return kernels[static_cast<size_t>(p->a)].votes + kernels[static_cast<size_t>(p->b)].votes;
  };
  std::stable_sort(pairs.begin(), pairs.end(),
                   [&](auto* x, auto* y) { return strength(x) > strength(y); });
  const size_t shown = std::min<size_t>(6, pairs.size());
  PanelView view;
  render::Mesh object = d.mesh;
  object.color = objectColor();
  object.opacity = 0.5f;
  view.scene.meshes.push_back(std::move(object));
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
                                   fixed(g.quality.quality, 3)});
  }
  view.camera = objectCamera(d);
  view.fit_points = d.fit_points;
  panel.views.push_back(std::move(view));
  if (shown == 0) panel.notes.push_back(kNoGrasp);
  panel.notes.push_back("strategy 2 (\u00a74.1): the best pair of each of the " +
                        std::to_string(shown) + " strongest kernel pairs (largest m(a) + m(b)); " +
                        std::to_string(pairs.size()) + " kernel pairs have a grasp");
  return panel;
}

Panel rankingPanel(const Analysis& a) {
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
    table.rows.push_back({std::to_string(i + 1), fixed(g.quality.quality, 4), general(f.tau),
                          general(f.sigma), degrees(f.alpha), fixed(f.lambda, 3), fixed(f.chi, 3),
                          fixed(f.rho, 3),
                          kernelName(kernel[static_cast<size_t>(g.p)]) + "\u2013" +
                              kernelName(kernel[static_cast<size_t>(g.q)]),
                          general(a.normalization.lengthToInput(width), 4)});
  }
  if (top.empty()) panel.notes.push_back(kNoGrasp);
  panel.table = table;
  panel.notes.push_back("strategy 1 (\u00a74.1): " + std::to_string(top.size()) +
                        " pairs kept of " + std::to_string(a.grasps.search.pairs_total) + "; " +
                        std::to_string(a.grasps.search.pairs_evaluated) + " evaluated");
  panel.notes.push_back("\u03b1 in degrees; \u03bb, \u03c1 in the unit frame; |PQ| in input units");
  return panel;
}

std::vector<std::function<Panel()>> sheetPanelBuilders(const Analysis& a, const ObjectDisplay& d) {
  return {[&a, &d] { return inputPanel(a, d); },
          [&a, &d] { return modelPanel(a, d); },
          [&a, &d] { return votesPanel(a, d); },
          [&a, &d] { return kernelSpherePanel(a, d); },
          [&a, &d] { return kernelRegionsPanel(a, d); },
          [&a, &d] { return coneCurvaturePanel(a, d, 2); },
          [&a, &d] { return coneCurvaturePanel(a, d, 5); },
          [&a, &d] { return coneCurvaturePanel(a, d, 10); },
          [&a, &d] { return safetyWavefrontsPanel(a, d); },
          [&a, &d] { return bestGraspPanel(a, d); },
          [&a, &d] { return kernelPairsPanel(a, d); },
          [&a] { return rankingPanel(a); }};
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
  panel.title = "Rank " + std::to_string(rank) + " of " + std::to_string(top.size()) +
                "  \u00b7  F = " + fixed(top[static_cast<size_t>(rank - 1)].quality.quality, 4) +
                "  \u00b7  " + fileName(a.mesh_path);
  return panel;
}

}  // namespace dk
