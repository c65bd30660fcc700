#include "core/grasp/grasp_approach.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace dk {

const char* graspRejectionName(GraspRejection r) {
  switch (r) {
    case GraspRejection::kNone:
      return "";
    case GraspRejection::kOpening:
      return "opening";
    case GraspRejection::kApproach:
      return "approach";
    case GraspRejection::kFingers:
      return "fingers";
    case GraspRejection::kSweep:
      return "sweep";
    case GraspRejection::kPalm:
      return "palm";
  }
  return "";
}

namespace {

using Triangle = std::array<Eigen::Vector3d, 3>;

double angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

bool aabbDisjoint(const AxisBox& box, const Triangle& t) {
  for (int k = 0; k < 3; ++k) {
    if (std::min({t[0][k], t[1][k], t[2][k]}) > box.hi[k]) return true;
    if (std::max({t[0][k], t[1][k], t[2][k]}) < box.lo[k]) return true;
  }
  return false;
}

// True if some triangle overlaps the box.
bool overlapsAny(const AxisBox& box, const std::vector<Triangle>& tris) {
  for (const Triangle& t : tris)
    if (!aabbDisjoint(box, t) && boxOverlapsTriangle(box, t[0], t[1], t[2])) return true;
  return false;
}

// The least distance from `box` to the triangles, at most `cap`; a finger's leaves out those
// wholly between the pad planes (|x| < `between`), the object its inner face closes on. Stops
// early once at or below `floor`.
double minDistance(const AxisBox& box, const std::vector<Triangle>& tris, double cap,
                   double between, double floor) {
  double best = cap;
  for (const Triangle& t : tris) {
    if (aabbDisjoint(box.inflated(best), t)) continue;
    if (std::max({std::abs(t[0].x()), std::abs(t[1].x()), std::abs(t[2].x())}) < between) continue;
    best = std::min(best, boxTriangleDistance(box, t[0], t[1], t[2]));
    if (best <= floor) return best;
  }
  return best;
}

Eigen::Matrix4d poseOf(const Eigen::Vector3d& x, const Eigen::Vector3d& z,
                       const Eigen::Vector3d& origin) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.block<3, 1>(0, 0) = x;
  T.block<3, 1>(0, 1) = z.cross(x);
  T.block<3, 1>(0, 2) = z;
  T.block<3, 1>(0, 3) = origin;
  return T;
}

}  // namespace

ApproachSearch::ApproachSearch(const SurfaceQuery& surface, const ParallelGripper& gripper,
                               const ApproachOptions& options)
    : surface_(surface), tree_(surface.mesh()), gripper_(gripper), options_(options) {}

bool ApproachSearch::inside(const Eigen::Vector3d& point) const {
  if (!options_.closed) return false;
  // Ray parity along a direction no face of a CAD mesh is likely to contain.
  const Eigen::Vector3d d = Eigen::Vector3d(0.5377, 0.6619, 0.5221).normalized();
  // Each crossing restarts the ray at the hit, a little past it: Embree's float t cannot step
  // past a hit by a double epsilon, and would report the same triangle again.
  int crossings = 0, last = -1;
  Eigen::Vector3d origin = point;
  double step = 0.0;
  for (int i = 0; i < 10000; ++i) {
    const RayHit hit = surface_.castRay(origin, d, step, 1e30);
    if (!hit.hit) break;
    if (hit.triangle == last) {
      step = 2 * step + 1e-9;
      continue;
    }
    ++crossings;
    last = hit.triangle;
    origin = hit.point;
    step = 1e-7 * (1.0 + origin.norm());
  }
  return crossings % 2 == 1;
}

std::vector<Eigen::Vector3d> approachDirections(const Eigen::Vector3d& x,
                                                const ApproachOptions& options) {
  const Eigen::Vector3d helper =
      std::abs(x.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d e1 = x.cross(helper).normalized(), e2 = x.cross(e1);
  // The one nearest to --approach-from first, then every step.
  std::vector<Eigen::Vector3d> approaches;
  const bool coned = options.from.squaredNorm() > 0.0;
  const Eigen::Vector3d from = coned ? options.from.normalized() : Eigen::Vector3d::Zero();
  if (coned) {
    const Eigen::Vector3d towards = -(from - from.dot(x) * x);
    if (towards.norm() > 1e-9) approaches.push_back(towards.normalized());
  }
  for (int k = 0; k < options.steps; ++k) {
    const double phi = 2.0 * std::numbers::pi * k / options.steps;
    approaches.push_back(std::cos(phi) * e1 + std::sin(phi) * e2);
  }
  if (coned) {
    const double cone = options.cone_degrees * std::numbers::pi / 180.0 + 1e-9;
    std::erase_if(approaches, [&](const Eigen::Vector3d& z) { return angle(-z, from) > cone; });
  }
  return approaches;
}

std::vector<AxisBox> ApproachSearch::padSweeps(const Eigen::Vector3d& p, const Eigen::Vector3d& q,
                                               double opening) const {
  // Each pad's sweep from open to its contact (in G) stops short where a pad tilted against
  // the surface would touch first.
  const ParallelGripper& g = gripper_;
  const double width = (q - p).norm();
  const Eigen::Vector3d x = (q - p) / width;
  const double pad_radius = 0.5 * std::hypot(g.pad_width, g.pad_depth);
  std::array<double, 2> standoff{};
  for (int side = 0; side < 2; ++side) {
    const Eigen::Vector3d contact = side == 0 ? p : q;
    const Eigen::Vector3d outward = side == 0 ? Eigen::Vector3d(-x) : x;
    const ClosestPoint c = surface_.closestPoint(contact, outward);
    const double tilt = std::min(angle(c.normal, outward), std::numbers::pi / 3);
    standoff[side] = options_.contact_tolerance + pad_radius * std::tan(tilt);
  }
  std::vector<AxisBox> sweeps;
  const double pad_y = 0.5 * g.pad_width, pad_z = 0.5 * g.pad_depth;
  if (0.5 * width + standoff[0] < 0.5 * opening)
    sweeps.push_back(
        {{-0.5 * opening, -pad_y, -pad_z}, {-0.5 * width - standoff[0], pad_y, pad_z}});
  if (0.5 * width + standoff[1] < 0.5 * opening)
    sweeps.push_back({{0.5 * width + standoff[1], -pad_y, -pad_z}, {0.5 * opening, pad_y, pad_z}});
  return sweeps;
}

GraspApproach ApproachSearch::find(const Eigen::Vector3d& p, const Eigen::Vector3d& q) const {
  const ParallelGripper& g = gripper_;
  GraspApproach best;
  const double width = (q - p).norm();
  if (!(width > 0.0) || width > g.max_opening || width < g.min_opening) {
    best.rejection = GraspRejection::kOpening;
    return best;
  }
  const double opening = std::min(width + 2.0 * g.margin, g.max_opening);
  const Eigen::Vector3d x = (q - p) / width, centre = 0.5 * (p + q);

  const std::vector<Eigen::Vector3d> approaches = approachDirections(x, options_);
  best.approaches_tried = static_cast<int>(approaches.size());
  if (approaches.empty()) {
    best.rejection = GraspRejection::kApproach;
    return best;
  }

  const std::array<AxisBox, 3> parts = gripperBoxes(g, opening);
  const std::vector<AxisBox> sweeps = padSweeps(p, q, opening);

  // Each part's triangles come from the box tree, posed, within the clearance cap.
  const double cap = options_.clearance_cap;
  std::vector<int> ids;
  std::array<std::vector<Triangle>, 3> near;  // per part, in G
  std::vector<Triangle> near_sweep;
  int furthest = 0;  // 0: fingers failed, 1: sweep failed, 2: palm failed
  for (const Eigen::Vector3d& z : approaches) {
    const Eigen::Matrix4d pose = poseOf(x, z, centre);
    const Eigen::Matrix3d R = pose.block<3, 3>(0, 0);
    auto gather = [&](const AxisBox& box, std::vector<Triangle>& into) {
      trianglesInBox(box, R, centre, ids, into);
    };
    auto world = [&](const Eigen::Vector3d& p_G) -> Eigen::Vector3d { return R * p_G + centre; };
    // Collisions first, part by part, on the triangles in each box; then the clearance, on
    // those within the cap of it, only for a free approach.
    bool blocked = false;
    for (int k : {kFingerAtP, kFingerAtQ}) {
      gather(parts[k], near[k]);
      blocked = overlapsAny(parts[k], near[k]) || inside(world(parts[k].centre()));
      if (blocked) break;
    }
    if (blocked) continue;
    for (const AxisBox& sweep : sweeps) {
      gather(sweep, near_sweep);
      if ((blocked = overlapsAny(sweep, near_sweep))) break;
    }
    if (blocked) {
      furthest = std::max(furthest, 1);
      continue;
    }
    gather(parts[kPalm], near[kPalm]);
    if (overlapsAny(parts[kPalm], near[kPalm]) || inside(world(parts[kPalm].centre()))) {
      furthest = 2;
      continue;
    }
    ++best.approaches_free;
    const bool first = best.approaches_free == 1;
    // Ties keep the earlier approach: stop measuring once this one cannot beat the best.
    const double floor = first ? -1.0 : best.clearance;
    gather(parts[kPalm].inflated(cap), near[kPalm]);
    double clearance = minDistance(parts[kPalm], near[kPalm], cap, 0.0, floor);
    for (int k : {kFingerAtP, kFingerAtQ}) {
      if (!(clearance > floor)) break;
      // What lies between the pad planes is left out of a finger's clearance, so the query
      // stops at its pad plane.
      AxisBox around = parts[k].inflated(clearance);
      if (k == kFingerAtP)
        around.hi.x() = parts[k].hi.x();
      else
        around.lo.x() = parts[k].lo.x();
      gather(around, near[k]);
      clearance =
          std::min(clearance, minDistance(parts[k], near[k], clearance, 0.5 * opening, floor));
    }
    if (first || clearance > best.clearance) {
      best.pose = pose;
      best.clearance = clearance;
    }
  }
  best.opening = opening;
  if (best.approaches_free == 0)
    best.rejection = furthest == 0   ? GraspRejection::kFingers
                     : furthest == 1 ? GraspRejection::kSweep
                                     : GraspRejection::kPalm;
  return best;
}

void ApproachSearch::trianglesInBox(const AxisBox& box, const Eigen::Matrix3d& R,
                                    const Eigen::Vector3d& origin, std::vector<int>& ids,
                                    std::vector<Triangle>& into) const {
  const TriangleMesh& mesh = surface_.mesh();
  ids.clear();
  tree_.query(box, R, origin, ids);
  into.clear();
  for (int t : ids) {
    Triangle tri;
    for (int k = 0; k < 3; ++k)
      tri[k] = R.transpose() * (mesh.vertices.row(mesh.triangles(t, k)).transpose() - origin);
    into.push_back(tri);
  }
}

PoseCollision ApproachSearch::check(const Eigen::Matrix4d& pose, double opening) const {
  const std::array<AxisBox, 3> parts = gripperBoxes(gripper_, opening);
  const Eigen::Matrix3d R = pose.block<3, 3>(0, 0);
  const Eigen::Vector3d origin = pose.block<3, 1>(0, 3);
  const double cap = options_.clearance_cap;
  PoseCollision r;
  r.clearance = cap;
  std::array<bool*, 3> hit{&r.finger_p, &r.finger_q, &r.palm};
  std::vector<int> ids;
  std::vector<Triangle> in_G;
  auto gather = [&](const AxisBox& box) {
    trianglesInBox(box, R, origin, ids, in_G);
    return std::cref(in_G);
  };
  for (int k = 0; k < 3; ++k)
    *hit[k] = overlapsAny(parts[k], gather(parts[k])) || inside(R * parts[k].centre() + origin);
  if (!r.free()) {
    r.clearance = 0.0;
    return r;
  }
  for (int k = 0; k < 3; ++k) {
    AxisBox around = parts[k].inflated(r.clearance);  // as in find(): fingers stop at the pads
    if (k == kFingerAtP) around.hi.x() = parts[k].hi.x();
    if (k == kFingerAtQ) around.lo.x() = parts[k].lo.x();
    r.clearance =
        minDistance(parts[k], gather(around), r.clearance, k == kPalm ? 0.0 : 0.5 * opening, -1.0);
  }
  return r;
}

}  // namespace dk
