#include "app/pipeline/pair_scores.h"

#include "core/mesh/nearest_point.h"
#include "core/mesh/surface_query.h"

namespace dk {

std::vector<PairScore> scoreContactPairs(const Analysis& a, const std::vector<ContactPair>& pairs) {
  const SurfaceQuery& surface = *a.surface_unit;
  const GraspField& field = a.grasps.field;
  std::vector<PairScore> scores(pairs.size());
#pragma omp parallel for schedule(dynamic)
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
    s.quality = evaluatePair(field, std::min(s.node_p, s.node_q), std::max(s.node_p, s.node_q),
                             a.grasp_options.quality);
    s.contact_p = surfaceContact(surface, p, q);
    s.contact_q = surfaceContact(surface, q, p);
    s.epsilon = pairEpsilon(surface, a.wrench_frame, p, q, a.epsilon_options);
  }
  return scores;
}

}  // namespace dk
