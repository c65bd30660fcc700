#include "app/figures/grasp_pose.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "app/figures/figure_cameras.h"
#include "app/figures/figure_style.h"
#include "app/figures/safety_rings.h"
#include "render/scene/glyph_geometry.h"

namespace dk {

namespace {

using Vec3 = Eigen::Vector3d;

// The hand's box corners and the normals' tips among the glyphs added from `first_hand`,
// `first_box` and `first_arrow` on, so that views can fit them.
render::Points glyphFitPoints(const render::Scene& scene, size_t first_hand, size_t first_box,
                              size_t first_arrow) {
  std::vector<Vec3> extra;
  for (size_t i = first_box; i < scene.boxes.size(); ++i) {
    const render::Box& box = scene.boxes[i];
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3 signs((corner & 1) ? 1 : -1, (corner & 2) ? 1 : -1, (corner & 4) ? 1 : -1);
      extra.push_back(box.center + box.axes * signs.cwiseProduct(box.half_extents));
    }
  }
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
  render::Points points(static_cast<Eigen::Index>(extra.size()), 3);
  for (size_t i = 0; i < extra.size(); ++i)
    points.row(static_cast<Eigen::Index>(i)) = extra[i].transpose();
  return points;
}

// The gripper the search checked for the pair (p, q) at the pose it chose, as boxes in the unit
// frame; empty without a gripper or a collision-free approach.
std::vector<render::Box> checkedHand(const Analysis& a, const Grasp& g) {
  if (!a.gripper) return {};
  const auto found = a.approaches.find({std::min(g.p, g.q), std::max(g.p, g.q)});
  if (found == a.approaches.end() || !found->second.found()) return {};
  const GraspApproach& approach = found->second;
  const ParallelGripper hand = a.gripper->scaled(a.normalization.scale / a.metres_per_unit);
  const Eigen::Matrix3d rotation = approach.pose.topLeftCorner<3, 3>();
  const Vec3 origin = approach.pose.topRightCorner<3, 1>();
  std::vector<render::Box> boxes;
  for (const AxisBox& part : gripperBoxes(hand, approach.opening)) {
    render::Box box;
    box.center = origin + rotation * part.centre();
    box.axes = rotation;
    box.half_extents = 0.5 * (part.hi - part.lo);
    box.color = gripperColor();
    boxes.push_back(box);
  }
  return boxes;
}

}  // namespace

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
  pose.checked_hand = checkedHand(a, g);
  if (!pose.checked_hand.empty()) {
    // The hand moves in along z of G, the approach it was checked at, and is seen along y of G
    // (from the side nearer the object views), so its fingers stand apart on either contact.
    const Eigen::Matrix3d& frame = pose.checked_hand.front().axes;
    pose.approach = frame.col(2);
    pose.view_direction =
        frame.col(1).dot(pose.view_direction) >= 0 ? Vec3(frame.col(1)) : Vec3(-frame.col(1));
    pose.image_up = imageUpFor(pose.view_direction, d.axes);
  }
  return pose;
}

void addGraspGlyphs(render::Scene& scene, const GraspPose& pose, double contact_radius,
                    const render::Rgb& contact, bool with_gripper) {
  scene.spheres.push_back({pose.p, contact_radius, contact});
  scene.spheres.push_back({pose.q, contact_radius, contact});
  const double normal_length = 6.0 * contact_radius;
  for (const auto& [point, normal] : {std::pair(pose.p, pose.n_p), std::pair(pose.q, pose.n_q)}) {
    render::Arrow arrow;
    arrow.origin = point;
    arrow.direction = normal;
    arrow.length = normal_length;
    arrow.color = normalColor();
    arrow.shaft_radius = 0.22 * contact_radius;
    scene.arrows.push_back(arrow);
  }
  render::Segment line;
  line.a = pose.p;
  line.b = pose.q;
  line.width = 0.3 * contact_radius;
  line.width_unit = render::WidthUnit::kWorld;
  line.color = pqLineColor();
  scene.segments.push_back(line);
  if (with_gripper && !pose.checked_hand.empty()) {
    scene.boxes.insert(scene.boxes.end(), pose.checked_hand.begin(), pose.checked_hand.end());
  } else if (with_gripper) {
    const Vec3 along = (pose.q - pose.p).normalized();
    render::ParallelGripper hand;
    hand.p = pose.p - pose.opening * along;
    hand.q = pose.q + pose.opening * along;
    hand.approach = pose.approach;
    hand.finger_width = pose.finger_width;
    hand.finger_depth = pose.finger_depth;
    hand.color = gripperColor();
    scene.grippers.push_back(hand);
  }
}

GraspLayer addGraspLayer(render::Scene& scene, const Analysis& a, const ObjectDisplay& d, int rank,
                         bool safety_rings) {
  const auto& top = a.grasps.search.top;
  if (rank < 1 || rank > static_cast<int>(top.size()))
    throw std::out_of_range("grasp rank " + std::to_string(rank) + " of " +
                            std::to_string(top.size()));
  const Grasp& g = top[static_cast<size_t>(rank - 1)];
  const GraspPose pose = graspPose(a, d, g);
  const size_t first_hand = scene.grippers.size(), first_box = scene.boxes.size(),
               first_arrow = scene.arrows.size();
  const double contact_radius = 0.035 * d.frame.radius;
  addGraspGlyphs(scene, pose, contact_radius, contactColor(), true);
  if (safety_rings) {
    const render::ColorBarOptions order_scale = safetyOrderScale(largerCompleteOrder(a, g));
    addSafetyRings(scene, a, g.p, 1.5, false, order_scale);
    addSafetyRings(scene, a, g.q, 1.5, false, order_scale);
  }
  GraspLayer layer;
  layer.p_unit = pose.p;
  layer.q_unit = pose.q;
  layer.approach = pose.approach;
  layer.view_direction = pose.view_direction;
  layer.image_up = pose.image_up;
  layer.fit_points = glyphFitPoints(scene, first_hand, first_box, first_arrow);
  return layer;
}

}  // namespace dk
