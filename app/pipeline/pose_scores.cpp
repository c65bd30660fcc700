#include "app/pipeline/pose_scores.h"

#include <stdexcept>

#include "core/grasp/grasp_approach.h"

namespace dk {

std::vector<PoseScore> scoreGripperPoses(const Analysis& a, const std::vector<GripperPose>& poses,
                                         PoseConvention convention) {
  if (!a.gripper) throw std::logic_error("scoreGripperPoses: the analysis has no gripper");
  const double unit_per_metre = a.normalization.scale / a.metres_per_unit;
  const ApproachSearch search(*a.surface_unit, a.gripper->scaled(unit_per_metre), a.approach);
  const ParallelGripper& hand = search.gripper();
  const SurfaceQuery& surface = *a.surface_unit;
  std::vector<PoseScore> scores(poses.size());
  std::vector<ContactPair> pairs;
  std::vector<size_t> with_contacts;
#pragma omp parallel for schedule(dynamic)
  for (size_t i = 0; i < poses.size(); ++i) {
    PoseScore& s = scores[i];
    s.given = poses[i];
    s.pose_G = poses[i].pose;
    if (convention == PoseConvention::kAcronymPanda)  // the TCP sits up the approach axis
      s.pose_G.block<3, 1>(0, 3) +=
          s.pose_G.block<3, 1>(0, 2) * (kAcronymPandaTcp * a.unitsPerMetre());
    Eigen::Matrix4d pose_unit = s.pose_G;
    pose_unit.block<3, 1>(0, 3) = a.normalization.toUnit(s.pose_G.block<3, 1>(0, 3));
    const Eigen::Vector3d x = pose_unit.block<3, 1>(0, 0).normalized();
    const Eigen::Vector3d tcp = pose_unit.block<3, 1>(0, 3);
    const double half = 0.5 * hand.max_opening;
    // Each pad closes from the fully open gripper to the first surface it meets.
    const Eigen::Vector3d start_p = tcp - half * x, start_q = tcp + half * x;
    if (search.inside(start_p) || search.inside(start_q)) {
      s.rejection = "opening";  // the object is wider than the open gripper here
      continue;
    }
    const RayHit hit_p = surface.castRay(start_p, x, 0.0, 2 * half);
    const RayHit hit_q = surface.castRay(start_q, -x, 0.0, 2 * half);
    if (!hit_p.hit || !hit_q.hit || (hit_q.point - hit_p.point).dot(x) <= 0.0) {
      s.rejection = "no contact";
      continue;
    }
    s.contacts = true;
    const double reach = std::max(-(hit_p.point - tcp).dot(x), (hit_q.point - tcp).dot(x));
    const double opening = std::min(2 * reach + 2 * hand.margin, hand.max_opening);
    s.opening = a.normalization.lengthToInput(opening);
    s.collision = search.check(pose_unit, opening);
    s.collision.clearance = a.normalization.lengthToInput(s.collision.clearance);
    if (s.collision.finger_p || s.collision.finger_q)
      s.rejection = "fingers";
    else if (s.collision.palm)
      s.rejection = "palm";
    s.pair.pair = {a.normalization.toInput(hit_p.point), a.normalization.toInput(hit_q.point),
                   poses[i].line};
  }
  for (size_t i = 0; i < scores.size(); ++i)
    if (scores[i].contacts) {
      pairs.push_back(scores[i].pair.pair);
      with_contacts.push_back(i);
    }
  const std::vector<PairScore> pair_scores = scoreContactPairs(a, pairs);
  for (size_t k = 0; k < with_contacts.size(); ++k) scores[with_contacts[k]].pair = pair_scores[k];
  return scores;
}

}  // namespace dk
