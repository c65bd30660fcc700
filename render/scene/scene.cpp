#include "render/scene/scene.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

#include "render/scene/glyph_geometry.h"

namespace dk::render {

namespace {

// Collects points (with a radius of slack around each) into a box, then a sphere about the box
// centre. Two passes over the same points: the first finds the box, the second the radius.
class BoundsAccumulator {
 public:
  void add(const Eigen::Vector3d& p, double slack = 0.0) {
    if (!p.allFinite()) return;
    items_.push_back({p, std::max(0.0, slack)});
    min_ = min_.cwiseMin(p - Eigen::Vector3d::Constant(slack));
    max_ = max_.cwiseMax(p + Eigen::Vector3d::Constant(slack));
  }

  BoundingSphere sphere() const {
    BoundingSphere result;
    if (items_.empty()) return result;
    result.center = 0.5 * (min_ + max_);
    for (const auto& item : items_) {
      result.radius = std::max(result.radius, (item.p - result.center).norm() + item.slack);
    }
    return result;
  }

 private:
  struct Item {
    Eigen::Vector3d p;
    double slack;
  };
  std::vector<Item> items_;
  Eigen::Vector3d min_ = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d max_ = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
};

}  // namespace

BoundingSphere boundingSphere(const Scene& scene) {
  BoundsAccumulator bounds;
  for (const Mesh& mesh : scene.meshes) {
    // Only vertices that faces use: a loader's stray vertices would skew the framing.
    std::vector<bool> used(static_cast<size_t>(mesh.vertices.rows()), false);
    for (Eigen::Index f = 0; f < mesh.triangles.rows(); ++f) {
      for (int k = 0; k < 3; ++k) {
        const int v = mesh.triangles(f, k);
        if (v >= 0 && v < mesh.vertices.rows()) used[static_cast<size_t>(v)] = true;
      }
    }
    for (Eigen::Index v = 0; v < mesh.vertices.rows(); ++v) {
      if (used[static_cast<size_t>(v)]) bounds.add(mesh.vertices.row(v).transpose());
    }
  }
  for (const Sphere& sphere : scene.spheres) bounds.add(sphere.center, std::abs(sphere.radius));
  for (const Segment& segment : scene.segments) {
    const double slack = segment.width_unit == WidthUnit::kWorld ? 0.5 * segment.width : 0.0;
    bounds.add(segment.a, slack);
    bounds.add(segment.b, slack);
  }
  for (const Arrow& arrow : scene.arrows) {
    const double norm = arrow.direction.norm();
    bounds.add(arrow.origin);
    if (norm > 0.0) bounds.add(arrow.origin + arrow.length / norm * arrow.direction);
  }
  for (const ParallelGripper& gripper : scene.grippers) {
    try {
      for (const OrientedBox& box : gripperBoxes(gripper)) {
        for (int corner = 0; corner < 8; ++corner) {
          Eigen::Vector3d signs((corner & 1) ? 1 : -1, (corner & 2) ? 1 : -1,
                                (corner & 4) ? 1 : -1);
          bounds.add(box.center + box.axes * signs.cwiseProduct(box.half_extents));
        }
      }
    } catch (const std::invalid_argument&) {
      // Malformed grippers are reported by the renderer; framing just uses the contacts.
      bounds.add(gripper.p);
      bounds.add(gripper.q);
    }
  }
  for (const Box& box : scene.boxes)
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d signs((corner & 1) ? 1 : -1, (corner & 2) ? 1 : -1,
                                  (corner & 4) ? 1 : -1);
      bounds.add(box.center + box.axes * signs.cwiseProduct(box.half_extents));
    }
  for (const Point& point : scene.points) bounds.add(point.position);
  return bounds.sphere();
}

}  // namespace dk::render
