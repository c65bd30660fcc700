#include "render/scene/scene_geometry.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "render/scene/glyph_geometry.h"

namespace dk::render {

namespace {

std::uint8_t toByte(float value) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(value, 0.0f, 1.0f) * 255.0f));
}

void setColor(std::uint8_t* out, const Rgb& rgb) {
  for (int i = 0; i < 3; ++i) out[i] = toByte(rgb[i]);
  out[3] = 255;
}

void checkFinite(const Eigen::Vector3d& v, const std::string& what) {
  if (!v.allFinite()) throw std::invalid_argument(what + ": coordinate is not finite");
}

// Any two unit vectors completing `axis` to a right-handed frame; the helper is the world axis
// least aligned with `axis`, so the choice is stable and never degenerate.
Eigen::Matrix3d frameAround(const Eigen::Vector3d& axis) {
  Eigen::Index smallest = 0;
  axis.cwiseAbs().minCoeff(&smallest);
  const Eigen::Vector3d helper = Eigen::Vector3d::Unit(smallest);
  const Eigen::Vector3d e1 = helper.cross(axis).normalized();
  Eigen::Matrix3d frame;
  frame.col(0) = e1;
  frame.col(1) = axis.cross(e1);
  frame.col(2) = axis;
  return frame;
}

GlyphInstance makeInstance(const Eigen::Matrix3d& linear, const Eigen::Vector3d& offset,
                           const Rgb& color) {
  GlyphInstance instance;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) instance.model_rows[4 * r + c] = static_cast<float>(linear(r, c));
    instance.model_rows[4 * r + 3] = static_cast<float>(offset[r]);
  }
  // The shader normalises, so any positive multiple of the inverse transpose would do.
  const Eigen::Matrix3d normal_matrix = linear.inverse().transpose();
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r)
      instance.normal_columns[3 * c + r] = static_cast<float>(normal_matrix(r, c));
  }
  setColor(instance.color, color);
  return instance;
}

// A cylinder or cone of `radius` from `base` along unit `axis` for `length`.
GlyphInstance alongAxis(const Eigen::Vector3d& base, const Eigen::Vector3d& axis, double length,
                        double radius, const Rgb& color) {
  const Eigen::Matrix3d frame = frameAround(axis);
  Eigen::Matrix3d linear;
  linear.col(0) = radius * frame.col(0);
  linear.col(1) = radius * frame.col(1);
  linear.col(2) = length * frame.col(2);
  return makeInstance(linear, base, color);
}

void appendMesh(const Mesh& mesh, size_t mesh_index, SceneGeometry& out) {
  const std::string name = "mesh " + std::to_string(mesh_index);
  const Eigen::Index vertex_count = mesh.vertices.rows();
  const Eigen::Index face_count = mesh.triangles.rows();
  if (face_count == 0) return;
  if (!mesh.vertices.allFinite()) throw std::invalid_argument(name + ": non-finite vertex");
  if (mesh.triangles.minCoeff() < 0 || mesh.triangles.maxCoeff() >= vertex_count) {
    throw std::invalid_argument(name + ": a triangle refers to a vertex outside [0, " +
                                std::to_string(vertex_count) + ")");
  }
  const bool per_face = mesh.face_colors.rows() > 0;
  const bool per_vertex = mesh.vertex_colors.rows() > 0;
  if (per_face && per_vertex) {
    throw std::invalid_argument(name + ": give vertex_colors or face_colors, not both");
  }
  if (per_face && mesh.face_colors.rows() != face_count) {
    throw std::invalid_argument(name + ": face_colors needs one row per triangle");
  }
  if (per_vertex && mesh.vertex_colors.rows() != vertex_count) {
    throw std::invalid_argument(name + ": vertex_colors needs one row per vertex");
  }
  const bool given_normals = mesh.vertex_normals.rows() > 0;
  if (given_normals && mesh.vertex_normals.rows() != vertex_count) {
    throw std::invalid_argument(name + ": vertex_normals needs one row per vertex");
  }
  if (!(mesh.opacity >= 0.0f && mesh.opacity <= 1.0f)) {
    throw std::invalid_argument(name + ": opacity must be in [0, 1]");
  }

  // Face normals, unnormalised: their length is twice the area, which is the weight smooth
  // normals want.
  Points face_normals(face_count, 3);
  for (Eigen::Index f = 0; f < face_count; ++f) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(f, 0));
    const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(f, 1));
    const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(f, 2));
    face_normals.row(f) = (b - a).cross(c - a).transpose();
  }
  Points normals;
  if (mesh.shading == Shading::kSmooth) {
    if (given_normals) {
      normals = mesh.vertex_normals;
    } else {
      normals = Points::Zero(vertex_count, 3);
      for (Eigen::Index f = 0; f < face_count; ++f) {
        for (int k = 0; k < 3; ++k) normals.row(mesh.triangles(f, k)) += face_normals.row(f);
      }
    }
    normals.rowwise().normalize();
  } else {
    face_normals.rowwise().normalize();
  }

  MeshDraw draw;
  draw.first = static_cast<int>(out.mesh_vertices.size());
  draw.count = static_cast<int>(3 * face_count);
  draw.opacity = mesh.opacity;
  draw.wireframe_width = std::max(0.0f, mesh.wireframe_width);
  draw.wireframe_color = mesh.wireframe_color;
  draw.center =
      0.5 * (mesh.vertices.colwise().minCoeff() + mesh.vertices.colwise().maxCoeff()).transpose();
  out.mesh_vertices.resize(out.mesh_vertices.size() + static_cast<size_t>(draw.count));
  SoupVertex* soup = out.mesh_vertices.data() + draw.first;
  std::uint8_t uniform[4];
  setColor(uniform, mesh.color);
  for (Eigen::Index f = 0; f < face_count; ++f) {
    std::uint8_t face_color[4];
    if (per_face) setColor(face_color, mesh.face_colors.row(f).transpose());
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.triangles(f, k);
      SoupVertex& corner = *soup++;
      const auto normal = mesh.shading == Shading::kSmooth ? normals.row(v) : face_normals.row(f);
      for (int i = 0; i < 3; ++i) {
        corner.position[i] = static_cast<float>(mesh.vertices(v, i));
        // Zero-area faces leave NaN after normalising; zero lets the shader fall back safely.
        const double n = normal[i];
        corner.normal[i] = std::isfinite(n) ? static_cast<float>(n) : 0.0f;
      }
      if (per_face) {
        std::copy(face_color, face_color + 4, corner.color);
      } else if (per_vertex) {
        setColor(corner.color, mesh.vertex_colors.row(v).transpose());
      } else {
        std::copy(uniform, uniform + 4, corner.color);
      }
    }
  }
  out.mesh_draws.push_back(draw);
}

// Whether an element of this size is drawn: throws for a negative (or NaN) `what`, false for
// zero.
bool drawnSize(double size, const std::string& name, const char* what) {
  if (!(size >= 0.0)) throw std::invalid_argument(name + ": " + what + " must be >= 0");
  return size != 0.0;
}

// A segment from a to b, or a point where a == b, drawn `width` pixels wide.
ScreenInstance screenInstance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double width,
                              const Rgb& color) {
  ScreenInstance instance;
  for (int k = 0; k < 3; ++k) {
    instance.start[k] = static_cast<float>(a[k]);
    instance.end[k] = static_cast<float>(b[k]);
  }
  instance.half_width_pixels = static_cast<float>(0.5 * width);
  setColor(instance.color, color);
  return instance;
}

void appendSphere(const Sphere& sphere, size_t index, SceneGeometry& out) {
  const std::string name = "sphere " + std::to_string(index);
  checkFinite(sphere.center, name);
  if (!drawnSize(sphere.radius, name, "radius")) return;
  out.glyphs[kGlyphSphere].push_back(
      makeInstance(sphere.radius * Eigen::Matrix3d::Identity(), sphere.center, sphere.color));
}

void appendSegment(const Segment& segment, size_t index, SceneGeometry& out) {
  const std::string name = "segment " + std::to_string(index);
  checkFinite(segment.a, name);
  checkFinite(segment.b, name);
  if (!drawnSize(segment.width, name, "width")) return;
  if (segment.width_unit == WidthUnit::kPixels) {
    out.screen_segments.push_back(
        screenInstance(segment.a, segment.b, segment.width, segment.color));
    return;
  }
  const Eigen::Vector3d span = segment.b - segment.a;
  const double length = span.norm();
  if (length == 0.0) return;
  out.glyphs[kGlyphCylinder].push_back(
      alongAxis(segment.a, span / length, length, 0.5 * segment.width, segment.color));
}

// A shaft (cylinder) unless the head takes the whole length, and a head (cone).
void appendArrow(const Arrow& arrow, size_t index, SceneGeometry& out) {
  const std::string name = "arrow " + std::to_string(index);
  checkFinite(arrow.origin, name);
  checkFinite(arrow.direction, name);
  if (!(arrow.length >= 0.0) || arrow.shaft_radius < 0.0 || arrow.head_length < 0.0 ||
      arrow.head_radius < 0.0) {
    throw std::invalid_argument(name + ": sizes must be >= 0");
  }
  const double norm = arrow.direction.norm();
  if (norm == 0.0 || arrow.length == 0.0) return;
  const Eigen::Vector3d axis = arrow.direction / norm;
  const double shaft_radius = arrow.shaft_radius > 0.0 ? arrow.shaft_radius : 0.025 * arrow.length;
  const double head_length =
      std::min(arrow.length, arrow.head_length > 0.0 ? arrow.head_length : 0.25 * arrow.length);
  const double head_radius = arrow.head_radius > 0.0 ? arrow.head_radius : 2.4 * shaft_radius;
  const double shaft_length = arrow.length - head_length;
  if (shaft_length > 0.0) {
    out.glyphs[kGlyphCylinder].push_back(
        alongAxis(arrow.origin, axis, shaft_length, shaft_radius, arrow.color));
  }
  out.glyphs[kGlyphCone].push_back(
      alongAxis(arrow.origin + shaft_length * axis, axis, head_length, head_radius, arrow.color));
}

// Its two fingers and palm, as boxes.
void appendGripper(const ParallelGripper& gripper, size_t index, SceneGeometry& out) {
  const std::string name = "gripper " + std::to_string(index);
  checkFinite(gripper.p, name);
  checkFinite(gripper.q, name);
  checkFinite(gripper.approach, name);
  std::array<OrientedBox, 3> boxes;
  try {
    boxes = gripperBoxes(gripper);
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(name + ": " + error.what());
  }
  for (const OrientedBox& box : boxes) {
    // The unit cube has edge 1, so each axis scales by the full edge length.
    const Eigen::Matrix3d linear = box.axes * (2.0 * box.half_extents).asDiagonal();
    out.glyphs[kGlyphBox].push_back(makeInstance(linear, box.center, gripper.color));
  }
}

void appendBox(const Box& box, size_t index, SceneGeometry& out) {
  const std::string name = "box " + std::to_string(index);
  checkFinite(box.center, name);
  if (!box.axes.allFinite() || !box.half_extents.allFinite() ||
      (box.half_extents.array() < 0).any())
    throw std::invalid_argument(name + ": axes and half extents must be finite, extents >= 0");
  const Eigen::Matrix3d linear = box.axes * (2.0 * box.half_extents).asDiagonal();
  out.glyphs[kGlyphBox].push_back(makeInstance(linear, box.center, box.color));
}

void appendPoint(const Point& point, size_t index, SceneGeometry& out) {
  const std::string name = "point " + std::to_string(index);
  checkFinite(point.position, name);
  if (!drawnSize(point.size, name, "size")) return;
  out.screen_points.push_back(
      screenInstance(point.position, point.position, point.size, point.color));
}

}  // namespace

SceneGeometry buildSceneGeometry(const Scene& scene) {
  SceneGeometry out;
  for (size_t i = 0; i < scene.meshes.size(); ++i) appendMesh(scene.meshes[i], i, out);
  for (size_t i = 0; i < scene.spheres.size(); ++i) appendSphere(scene.spheres[i], i, out);
  for (size_t i = 0; i < scene.segments.size(); ++i) appendSegment(scene.segments[i], i, out);
  for (size_t i = 0; i < scene.arrows.size(); ++i) appendArrow(scene.arrows[i], i, out);
  for (size_t i = 0; i < scene.grippers.size(); ++i) appendGripper(scene.grippers[i], i, out);
  for (size_t i = 0; i < scene.boxes.size(); ++i) appendBox(scene.boxes[i], i, out);
  for (size_t i = 0; i < scene.points.size(); ++i) appendPoint(scene.points[i], i, out);
  return out;
}

}  // namespace dk::render
