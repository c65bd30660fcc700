#include "core/quality/epsilon_ground_truth.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/mesh/surface_query.h"
#include "core/mesh/surface_samples.h"
#include "core/quality/pair_epsilon.h"
#include "core/util/errors.h"

namespace dk {

namespace {

// A candidate pair of samples i < j and its ε.
struct Scored {
  int i, j;
  double epsilon;
};

// The farther end-to-end distance of two pairs, in the order that fits them best.
double pairDistance(const GroundTruthPair& x, const GroundTruthPair& y) {
  const double straight = std::max((x.p - y.p).norm(), (x.q - y.q).norm());
  const double crossed = std::max((x.p - y.q).norm(), (x.q - y.p).norm());
  return std::min(straight, crossed);
}

}  // namespace

void validate(const GroundTruthOptions& o) {
  if (!(o.samples >= 2 && o.samples <= 20000))
    throw OptionError("ground_truth.samples", "must be in [2, 20000]");
  if (!(o.pairs >= 1 && o.pairs <= 1000))
    throw OptionError("ground_truth.pairs", "must be in [1, 1000]");
  if (!(o.separation >= 0.0 && o.separation <= 2.0))
    throw OptionError("ground_truth.separation", "must be in [0, 2] (unit frame)");
  validate(o.epsilon);
}

GroundTruthSearch searchGroundTruth(const TriangleMesh& mesh_unit, const GroundTruthOptions& o) {
  validate(o);
  GroundTruthSearch r;
  const SurfaceQuery surface(mesh_unit);
  const WrenchFrame frame = wrenchFrame(mesh_unit, Eigen::Vector3d::Zero());
  const SurfaceSamples s = sampleSurface(mesh_unit, o.samples, o.seed);
  const int m = static_cast<int>(s.points.rows());
  r.pairs_total = static_cast<long long>(m) * (m - 1) / 2;

  // Two contacts can only be in force closure when the line between them lies inside both
  // friction cones (the antipodal condition; ε = 0 otherwise). A little slack keeps the
  // prefilter safe where a sample's face normal and ε's contact face could differ.
  const double cos_limit = std::cos(std::atan(o.epsilon.mu) + 0.02);
  std::vector<std::vector<Scored>> rows(m);
#pragma omp parallel for schedule(dynamic, 4)
  for (int i = 0; i < m; ++i) {
    const Eigen::Vector3d p = s.points.row(i), np = s.normals.row(i);
    for (int j = i + 1; j < m; ++j) {
      const Eigen::Vector3d q = s.points.row(j), nq = s.normals.row(j);
      const Eigen::Vector3d pq = q - p;
      const double width = pq.norm();
      if (!(width > 1e-9)) continue;
      const Eigen::Vector3d d = pq / width;
      if (-np.dot(d) < cos_limit || nq.dot(d) < cos_limit) continue;
      rows[i].push_back({i, j, pairEpsilon(surface, frame, p, q, o.epsilon)});
    }
  }
  std::vector<Scored> scored;
  for (const std::vector<Scored>& row : rows) scored.insert(scored.end(), row.begin(), row.end());
  r.pairs_in_cones = static_cast<long long>(scored.size());
  std::erase_if(scored, [](const Scored& x) { return !(x.epsilon > 0.0); });
  r.pairs_positive = static_cast<long long>(scored.size());
  // Best ε first; ties by sample indices, so the order never depends on the threads.
  std::sort(scored.begin(), scored.end(), [](const Scored& x, const Scored& y) {
    if (x.epsilon != y.epsilon) return x.epsilon > y.epsilon;
    return x.i != y.i ? x.i < y.i : x.j < y.j;
  });
  for (const Scored& x : scored) {
    if (static_cast<int>(r.pairs.size()) >= o.pairs) break;
    const GroundTruthPair g{s.points.row(x.i).transpose(), s.points.row(x.j).transpose(),
                            x.epsilon};
    bool distinct = true;
    for (const GroundTruthPair& kept : r.pairs)
      distinct = distinct && pairDistance(g, kept) >= o.separation;
    if (distinct) r.pairs.push_back(g);
  }
  return r;
}

}  // namespace dk
