// How far the model TR is from the truth S, in words: the worst truncation (S far from TR) and
// the bridging (TR off S), for the sheet's header and 02-model's notes.
#pragma once

#include <string>

#include "app/figures/object_display.h"
#include "app/pipeline/analysis.h"

namespace dk {

/// The two ways TR can miss S, measured in the unit frame, input units and node spacings.
struct FitTruth {
  double truncation_unit = 0;      ///< farthest point of S from TR (coverage_max), unit frame
  double truncation_input = 0;     ///< the same in input units
  double truncation_spacings = 0;  ///< the same in TR node spacings
  int bridging_nodes = 0;          ///< nodes left off S
  double bridge_unit = 0;          ///< farthest bridging node from S, unit frame
  double bridge_spacings = 0;      ///< the same in node spacings
};

/// The truncation and bridging of `analysis`'s fit. With `display`, the truncation is the larger
/// of the fit's own measure (samples of S) and the display vertices' distance to TR, the one
/// 02-model paints, so that the words and the picture agree.
FitTruth fitTruth(const Analysis& analysis, const ObjectDisplay* display = nullptr);

/// One sentence naming the worst truncation and the bridging, e.g. "truncated: part of S is
/// 0.41 input units (1.8 node spacings) from the model; 41 nodes bridge gaps, up to 2.9
/// spacings off S". Below one spacing S counts as followed: a cell's sag over a curve, a cube's
/// corner rounded off.
std::string fitTruthText(const FitTruth& truth);

}  // namespace dk
