#include "core/eval/parameter_selection.h"

#include <cmath>
#include <stdexcept>

namespace dk {

namespace {

// The best of `figures` by scoresBetter; the first wins a tie.
size_t bestIndex(const std::vector<SettingFigures>& figures) {
  size_t best = 0;
  for (size_t i = 1; i < figures.size(); ++i)
    if (scoresBetter(figures[i].counts, figures[best].counts)) best = i;
  return best;
}

std::vector<SettingFigures> sweepGrid(const std::vector<SweepObject>& objects,
                                      const QualityGrid& grid, int k) {
  const std::vector<PrecisionRecall> counts = sweepPrecisionRecall(objects, grid, k);
  std::vector<SettingFigures> figures(counts.size());
  for (size_t i = 0; i < counts.size(); ++i)
    figures[i] = {grid.setting(static_cast<int>(i)), counts[i]};
  return figures;
}

}  // namespace

bool scoresBetter(const PrecisionRecall& x, const PrecisionRecall& y) {
  if (x.fMeasure() != y.fMeasure()) return x.fMeasure() > y.fMeasure();
  return x.precision() > y.precision();
}

std::vector<double> sweepValues(double max, double step) {
  if (!(step > 0.0) || !(max >= 0.0) || !std::isfinite(max))
    throw std::invalid_argument("sweep values need step > 0 and max >= 0");
  const double count = std::floor(max / step + 1e-9) + 1.0;
  if (count > 1001.0) throw std::invalid_argument("sweep values: more than 1001 values");
  std::vector<double> values;
  for (int i = 0; i < static_cast<int>(count); ++i) values.push_back(i * step);
  return values;
}

ParameterSelection selectParameters(const std::vector<SweepObject>& objects,
                                    const ParameterSelectionOptions& o) {
  if (o.values.empty()) throw std::invalid_argument("parameter sweep: no values");
  for (double v : o.values)
    if (!(v >= 0.0)) throw std::invalid_argument("parameter sweep: values must be >= 0");
  if (o.top_k < 1) throw std::invalid_argument("parameter sweep: top_k must be >= 1");
  ParameterSelection r;
  const std::vector<double>& v = o.values;
  const int n = static_cast<int>(v.size());

  if (o.mode == SweepMode::kGrid) {
    r.settings = sweepGrid(objects, {v, v, v}, o.top_k);
    const size_t best = bestIndex(r.settings);
    r.best = r.settings[best];
    // Index (ia * n + ib) * n + ic: step along one parameter through the best.
    const int ia = static_cast<int>(best) / (n * n), ib = (static_cast<int>(best) / n) % n,
              ic = static_cast<int>(best) % n;
    for (int i = 0; i < n; ++i) {
      r.curves[0].push_back(r.settings[(static_cast<size_t>(i) * n + ib) * n + ic]);
      r.curves[1].push_back(r.settings[(static_cast<size_t>(ia) * n + i) * n + ic]);
      r.curves[2].push_back(r.settings[(static_cast<size_t>(ia) * n + ib) * n + i]);
    }
    return r;
  }

  // One at a time: each parameter takes its best value before the next one is swept.
  QualitySetting held = o.base;
  for (int parameter = 0; parameter < 3; ++parameter) {
    QualityGrid grid{{held.a}, {held.b}, {held.c}};
    (parameter == 0 ? grid.a : parameter == 1 ? grid.b : grid.c) = v;
    r.curves[parameter] = sweepGrid(objects, grid, o.top_k);
    const SettingFigures& best = r.curves[parameter][bestIndex(r.curves[parameter])];
    held = best.setting;
    r.settings.insert(r.settings.end(), r.curves[parameter].begin(), r.curves[parameter].end());
  }
  r.best = r.curves[2][bestIndex(r.curves[2])];
  return r;
}

}  // namespace dk
