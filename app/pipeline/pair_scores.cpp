#include "app/pipeline/pair_scores.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "core/grasp/grasp_approach.h"
#include "core/grasp/gripper_clearance.h"
#include "core/grasp/pair_rejections.h"
#include "core/mesh/nearest_point.h"
#include "core/mesh/surface_query.h"

namespace dk {

namespace {

// The surface safety distance at a given contact x (unit frame): on S at the point closest to
// x, with S's own normal there (averaged over the contact disc) as the reference, since an
// external contact has no kernel. -1 where x has no point on S.
double rhoAtContact(const Analysis& a, const Eigen::Vector3d& x, PatchWorkspace& workspace) {
  const ClosestPoint c = a.surface_unit->closestPoint(x);
  if (c.triangle < 0) return -1.0;
  const GraspOptions& g = a.grasp_options;
  const SurfacePoint at{c.point, c.triangle};
  const Eigen::Vector3d reference = a.patches_unit->smoothedNormal(
      at, g.contact.normal_disc_spacings * a.model.fit.quality.spacing_mean, workspace);
  const double cos_angle = std::cos(rhoConeDegrees(g) * std::numbers::pi / 180.0);
  return a.patches_unit->normalConeRadius(at, reference, cos_angle, g.contact.rho_max, workspace);
}

// F of nodes (i, j) with their ρ replaced by `rho_i`, `rho_j` (where not negative): the same
// evaluatePair on a field of just the two nodes, lower index first as the search calls it.
PairQuality qualityWithRho(const GraspField& field, int i, int j, double rho_i, double rho_j,
                           const QualityOptions& options) {
  if (i > j) {
    std::swap(i, j);
    std::swap(rho_i, rho_j);
  }
  GraspField two;
  two.positions.resize(2, 3);
  two.normals.resize(2, 3);
  int row = 0;
  for (const auto& [node, rho] : {std::pair{i, rho_i}, std::pair{j, rho_j}}) {
    two.positions.row(row) = field.positions.row(node);
    two.normals.row(row) = field.normals.row(node);
    two.kernel.push_back(field.kernel[node]);
    two.cc2.push_back(field.cc2[node]);
    two.cc3.push_back(field.cc3[node]);
    two.rho.push_back(rho >= 0.0 ? rho : field.rho[node]);
    two.eligible.push_back(field.eligible[node]);
    ++row;
  }
  return evaluatePair(two, 0, 1, options);
}

}  // namespace

std::vector<PairScore> scoreContactPairs(const Analysis& a, const std::vector<ContactPair>& pairs) {
  const SurfaceQuery& surface = *a.surface_unit;
  const GraspField& field = a.grasps.field;
  std::vector<PairScore> scores(pairs.size());
  const bool surface_rho = a.patches_unit && a.grasp_options.contact.rho == RhoSource::kSurface;
  const GripperGeometry& gripper = a.grasp_options.gripper;
  const GripperClearance clearance(surface, gripper);
  std::optional<ApproachSearch> hand;  // --gripper: the approach search the analysis ran
  if (a.gripper)
    hand.emplace(surface, a.gripper->scaled(a.normalization.scale / a.metres_per_unit), a.approach);
#pragma omp parallel
  {
    PatchWorkspace workspace;  // one per thread; each pair's answer depends on it only
#pragma omp for schedule(dynamic)
    for (size_t i = 0; i < pairs.size(); ++i) {
      PairScore& s = scores[i];
      s.pair = pairs[i];
      const Eigen::Vector3d p = a.normalization.toUnit(pairs[i].p);
      const Eigen::Vector3d q = a.normalization.toUnit(pairs[i].q);
      s.node_p = nearestPoint(field.positions, p);
      s.node_q = nearestPoint(field.positions, q);
      s.node_distance_p = (field.positions.row(s.node_p).transpose() - p).norm();
      s.node_distance_q = (field.positions.row(s.node_q).transpose() - q).norm();
      // evaluatePair is symmetric up to rounding; the search calls it with the lower node
      // first, so do the same and a pair scores exactly as analysis.json ranks it.
      if (surface_rho)  // ρ_s of the given contacts, referred to S's normal there
        s.quality = qualityWithRho(field, s.node_p, s.node_q, rhoAtContact(a, p, workspace),
                                   rhoAtContact(a, q, workspace), a.grasp_options.quality);
      else
        s.quality = evaluatePair(field, std::min(s.node_p, s.node_q), std::max(s.node_p, s.node_q),
                                 a.grasp_options.quality);
      // The search's order: F's own zeros, then the opening, then the finger boxes (costly).
      s.rejected = pairRejection(field, s.node_p, s.node_q, s.quality, (q - p).norm(),
                                 a.grasp_options.search);
      if (s.rejected.empty() && gripper.width > 0.0 && !clearance.reachable(p, q))
        s.rejected = "fingers";
      if (s.rejected.empty() && hand) {
        const GraspApproach found = hand->find(p, q);
        if (!found.found()) s.rejected = graspRejectionName(found.rejection);
      }
      if (!s.rejected.empty()) s.quality.quality = 0.0;
      s.contact_p = surfaceContact(surface, p, q);
      s.contact_q = surfaceContact(surface, q, p);
      s.epsilon = pairEpsilon(surface, a.wrench_frame, p, q, a.epsilon_options);
    }
  }
  return scores;
}

}  // namespace dk
