// The paper's selection of a, b, c (§3.2, Fig. 10b; spec §10): sweep them over [0, 10], count
// true/false positives and false negatives over every object, and keep the best F-measure;
// the precision-recall curves vary one parameter with the other two held.
#pragma once

#include <array>
#include <vector>

#include "core/eval/quality_sweep.h"

namespace dk {

/// How the settings are visited.
enum class SweepMode {
  kGrid,  ///< every combination of the values (values³ settings); curves through the best
  kAxes,  ///< one parameter at a time from `base` (a, then b, then c), as the paper's Fig. 10b
};

/// What to sweep.
struct ParameterSelectionOptions {
  std::vector<double> values;  ///< the values each of a, b, c takes (>= 0)
  SweepMode mode = SweepMode::kGrid;
  QualitySetting base;  ///< kAxes: the held values before each is chosen
  int top_k = 10;       ///< pairs per object that the planner returns
};

/// A setting and what it scored over the whole dataset.
struct SettingFigures {
  QualitySetting setting;
  PrecisionRecall counts;
};

/// The outcome of the sweep.
struct ParameterSelection {
  std::vector<SettingFigures> settings;  ///< every setting evaluated, in sweep order
  /// curves[0]: a varies over `values` (b, c held), curves[1]: b varies, curves[2]: c varies.
  /// kGrid holds the other two at the best; kAxes at the values the one-at-a-time sweep had.
  std::array<std::vector<SettingFigures>, 3> curves;
  SettingFigures best;  ///< the highest F-measure (ties: higher precision, then sweep order)
};

/// True if `x` scores better than `y`: higher F-measure, then higher precision.
bool scoresBetter(const PrecisionRecall& x, const PrecisionRecall& y);

/// Sweeps the settings over `objects`. Throws std::invalid_argument for no values, a negative
/// value or top_k < 1.
ParameterSelection selectParameters(const std::vector<SweepObject>& objects,
                                    const ParameterSelectionOptions& options);

/// `[0, max]` in steps of `step` (the last value is `max` when step divides it within 1e-9;
/// values are i * step, not accumulated). Throws std::invalid_argument unless step > 0, max >= 0
/// and there are at most 1001 values.
std::vector<double> sweepValues(double max, double step);

}  // namespace dk
