#include "core/eval/quality_sweep.h"

#include <algorithm>
#include <cmath>

namespace dk {

namespace {

// The factors as evaluatePair computes them (same expressions, so the same bits).
double factorAlpha(double a, double alpha) { return std::exp(-a * alpha); }
double factorChi(double b, double chi) { return std::exp(-b * chi * chi); }
double factorRho(double c, double rho) { return 1.0 - std::exp(-c * rho); }

// The best k candidates seen so far, best first. Candidates arrive in index order, so a
// newcomer tied with the worst kept one ranks after it (ranksBefore: lower p, q first) and a
// tie never enters.
class TopK {
 public:
  explicit TopK(int k) : k_(k) { items_.reserve(static_cast<size_t>(k) + 1); }
  void clear() { items_.clear(); }
  double threshold() const {
    return static_cast<int>(items_.size()) < k_ ? 0.0 : items_.back().quality;
  }
  // Call only with quality > threshold().
  void insert(double quality, int index) {
    auto at = std::upper_bound(items_.begin(), items_.end(), quality,
                               [](double f, const Item& it) { return f > it.quality; });
    items_.insert(at, {quality, index});
    if (static_cast<int>(items_.size()) > k_) items_.pop_back();
  }
  template <typename Visit>
  void forEach(Visit&& visit) const {
    for (const Item& it : items_) visit(it.index);
  }

 private:
  struct Item {
    double quality;
    int index;
  };
  int k_;
  std::vector<Item> items_;
};

}  // namespace

SweepCandidates collectSweepCandidates(const GraspField& field, const QualityOptions& quality,
                                       const SearchOptions& search, const PairFilter& filter) {
  // a = b = 0 and c = 1 make F > 0 exactly where τσ > 0, both nodes are eligible, Fλ > 0 and
  // ρ > 0, which is where F > 0 for every a, b >= 0 and c > 0 (Fα, Fχ >= exp(-10 π) never
  // underflow on [0, 10]).
  QualityOptions probe = quality;
  probe.a = 0.0;
  probe.b = 0.0;
  probe.c = 1.0;
  std::vector<int> nodes;  // nodes that can be contacts at all
  const int n = static_cast<int>(field.positions.rows());
  for (int i = 0; i < n; ++i)
    if (field.eligible[i] && field.kernel[i] >= 0 && field.rho[i] > 0.0) nodes.push_back(i);

  SweepCandidates c;
  for (size_t s = 0; s < nodes.size(); ++s)
    for (size_t t = s + 1; t < nodes.size(); ++t) {
      const int p = nodes[s], q = nodes[t];
      if (field.kernel[p] == field.kernel[q]) continue;  // σ = 0
      const PairQuality g = evaluatePair(field, p, q, probe);
      if (!(g.quality > 0.0)) continue;
      if ((field.positions.row(p) - field.positions.row(q)).norm() > search.max_width) continue;
      if (filter && !filter(p, q)) continue;
      c.pairs.push_back({p, q});
      c.alpha.push_back(g.features.alpha);
      c.chi.push_back(g.features.chi);
      c.rho.push_back(g.features.rho);
      c.f_lambda.push_back(g.factors.lambda);
    }
  return c;
}

double candidateQuality(const SweepCandidates& c, int i, const QualitySetting& s) {
  // evaluatePair's product τ·σ·Fα·Fλ·Fχ·Fρ, left to right, with τ = σ = 1.
  return factorAlpha(s.a, c.alpha[i]) * c.f_lambda[i] * factorChi(s.b, c.chi[i]) *
         factorRho(s.c, c.rho[i]);
}

std::vector<int> rankCandidates(const SweepCandidates& c, const QualitySetting& s, int k) {
  std::vector<int> ranked;
  if (k <= 0) return ranked;
  TopK top(k);
  for (int i = 0; i < c.size(); ++i) {
    const double f = candidateQuality(c, i, s);
    if (f > top.threshold()) top.insert(f, i);
  }
  top.forEach([&](int i) { ranked.push_back(i); });
  return ranked;
}

QualitySetting QualityGrid::setting(int index) const {
  const int nb = static_cast<int>(b.size()), nc = static_cast<int>(c.size());
  return {a[index / (nb * nc)], b[(index / nc) % nb], c[index % nc]};
}

std::vector<PrecisionRecall> sweepPrecisionRecall(const std::vector<SweepObject>& objects,
                                                  const QualityGrid& grid, int k) {
  const int na = static_cast<int>(grid.a.size()), nb = static_cast<int>(grid.b.size()),
            nc = static_cast<int>(grid.c.size());
  std::vector<PrecisionRecall> counts(grid.size());
  if (k <= 0) return counts;
  for (const SweepObject& object : objects) {
    const SweepCandidates& cand = object.candidates;
    const int m = cand.size();
    // Factor tables, one row of m values per grid value.
    auto table = [m](const std::vector<double>& values, auto factor) {
      std::vector<double> t(values.size() * static_cast<size_t>(m));
      for (size_t v = 0; v < values.size(); ++v)
        for (int i = 0; i < m; ++i) t[v * m + i] = factor(values[v], i);
      return t;
    };
    const std::vector<double> fa =
        table(grid.a, [&](double a, int i) { return factorAlpha(a, cand.alpha[i]); });
    const std::vector<double> fx =
        table(grid.b, [&](double b, int i) { return factorChi(b, cand.chi[i]); });
    const std::vector<double> fr =
        table(grid.c, [&](double c, int i) { return factorRho(c, cand.rho[i]); });

#pragma omp parallel
    {
      std::vector<double> partial(m);
      TopK top(k);
#pragma omp for schedule(dynamic)
      for (int ab = 0; ab < na * nb; ++ab) {
        const int ia = ab / nb, ib = ab % nb;
        const double* rowA = fa.data() + static_cast<size_t>(ia) * m;
        const double* rowX = fx.data() + static_cast<size_t>(ib) * m;
        // Same association as candidateQuality: ((Fα · Fλ) · Fχ) · Fρ.
        for (int i = 0; i < m; ++i) partial[i] = rowA[i] * cand.f_lambda[i] * rowX[i];
        for (int ic = 0; ic < nc; ++ic) {
          const double* rowR = fr.data() + static_cast<size_t>(ic) * m;
          top.clear();
          for (int i = 0; i < m; ++i) {
            const double f = partial[i] * rowR[i];
            if (f > top.threshold()) top.insert(f, i);
          }
          PrecisionRecall& pr = counts[static_cast<size_t>(ab) * nc + ic];
          top.forEach([&](int i) { pr.add(object.labels[i]); });
        }
      }
    }
  }
  return counts;
}

}  // namespace dk
