#include "app/pipeline/pair_scores.h"

#include <limits>

#include "core/mesh/surface_query.h"

namespace dk {

namespace {

// Brute force: a few thousand nodes per query, cheap beside ε's hull.
int nearestNode(const Points& nodes, const Eigen::Vector3d& x, double& distance) {
  int best = 0;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (int i = 0; i < nodes.rows(); ++i) {
    const double d2 = (nodes.row(i).transpose() - x).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = i;
    }
  }
  distance = std::sqrt(best_d2);
  return best;
}

}  // namespace

std::vector<PairScore> scoreContactPairs(const Analysis& a, const std::vector<ContactPair>& pairs) {
  const SurfaceQuery surface(a.mesh_unit);
  const GraspField& field = a.grasps.field;
  std::vector<PairScore> scores(pairs.size());
#pragma omp parallel for schedule(dynamic)
  for (size_t i = 0; i < pairs.size(); ++i) {
    PairScore& s = scores[i];
    s.pair = pairs[i];
    const Eigen::Vector3d p = a.normalization.toUnit(pairs[i].p);
    const Eigen::Vector3d q = a.normalization.toUnit(pairs[i].q);
    s.node_p = nearestNode(field.positions, p, s.node_distance_p);
    s.node_q = nearestNode(field.positions, q, s.node_distance_q);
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
