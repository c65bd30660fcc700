// Re-ranking one object's contact pairs for many settings of a, b, c (spec §9, eq. 12-13).
// Only Fα = exp(-a α), Fχ = exp(-b χ²) and Fρ = 1 - exp(-c ρ) depend on a, b, c; τ, σ, λ and
// the features themselves do not. So the pairs that can have F > 0 and their features are
// collected once, and each setting only multiplies factors and keeps the top K.
#pragma once

#include <vector>

#include "core/eval/pair_matching.h"
#include "core/grasp/grasp_search.h"
#include "core/grasp/pair_features.h"

namespace dk {

/// One setting of the quality function's parameters.
struct QualitySetting {
  double a = 3.9, b = 5.8, c = 4.1;  ///< Fα, Fχ, Fρ parameters (the paper's values)
};

/// The pairs of one object that have F > 0 for every a, b >= 0 and c > 0, with the features F
/// reads. Pairs are in (p, q) order with p < q, so index order is the search's tie order.
struct SweepCandidates {
  std::vector<NodePair> pairs;   ///< TR nodes, p < q
  std::vector<double> alpha;     ///< facing angle α, radians
  std::vector<double> chi;       ///< cone curvature χ (Fχ uses χ²)
  std::vector<double> rho;       ///< safety distance ρ > 0, unit frame
  std::vector<double> f_lambda;  ///< Fλ (already in (0, 1])

  int size() const { return static_cast<int>(pairs.size()); }
};

/// Every pair (p < q) with F > 0 under `quality`'s μ and options (its a, b, c are ignored),
/// no wider than `search.max_width`, and kept by `filter` if one is given: exactly the pairs the
/// search ranks (searchGrasps), for any a, b >= 0 and c > 0.
SweepCandidates collectSweepCandidates(const GraspField& field, const QualityOptions& quality,
                                       const SearchOptions& search,
                                       const PairFilter& filter = nullptr);

/// F of candidate `i` at `setting`: bit-identical to evaluatePair with those a, b, c.
double candidateQuality(const SweepCandidates& candidates, int i, const QualitySetting& setting);

/// The top `k` candidates at `setting` (indices into `candidates`), best first, by ranksBefore's
/// order (F, then p, then q); only F > 0. The same pairs in the same order as searchGrasps'
/// strategy 1 with those a, b, c and top_k = k.
std::vector<int> rankCandidates(const SweepCandidates& candidates, const QualitySetting& setting,
                                int k);

/// A grid of settings: every combination of the listed values. Setting index
/// (ia * b.size() + ib) * c.size() + ic.
struct QualityGrid {
  std::vector<double> a, b, c;  ///< values of each parameter, each >= 0

  int size() const { return static_cast<int>(a.size() * b.size() * c.size()); }
  QualitySetting setting(int index) const;
};

/// One object of a sweep: its candidates and the label of each (from PairMatcher).
struct SweepObject {
  SweepCandidates candidates;
  std::vector<MatchLabel> labels;  ///< one per candidate
};

/// For every setting of `grid`, the labels of every object's top `k` pairs summed over the
/// objects. Threads over the (a, b) combinations; deterministic. Memory: 3 tables of
/// (grid values x candidates) doubles per object.
std::vector<PrecisionRecall> sweepPrecisionRecall(const std::vector<SweepObject>& objects,
                                                  const QualityGrid& grid, int k);

}  // namespace dk
