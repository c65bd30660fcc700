#include "app/figures/fit_truth.h"

#include <algorithm>

#include "app/figures/figure_text.h"
#include "app/figures/object_display.h"

namespace dk {

FitTruth fitTruth(const Analysis& a) {
  const FitQuality& q = a.model.fit.quality;
  const double spacing = nodeSpacing(a);
  FitTruth t;
  t.truncation_unit = q.coverage_max;
  t.truncation_input = a.normalization.lengthToInput(q.coverage_max);
  t.truncation_spacings = q.coverage_max / spacing;
  t.bridging_nodes = q.bridging_nodes;
  for (size_t i = 0; i < a.model.fit.bridging.size(); ++i)
    if (a.model.fit.bridging[i])
      t.bridge_unit = std::max(t.bridge_unit, a.model.fit.node_distance[i]);
  t.bridge_spacings = t.bridge_unit / spacing;
  return t;
}

std::string fitTruthText(const FitTruth& t) {
  // Half a spacing: the sag of a TR cell over a curved S stays well below it, a missing limb
  // or ear is above it.
  std::string text =
      t.truncation_spacings >= 0.5
          ? "truncated: part of S is " + significantText(t.truncation_input) + " input units (" +
                significantText(t.truncation_spacings, 2) + " node spacings) from the model"
          : "not truncated: S is within " + significantText(t.truncation_spacings, 2) +
                " node spacings of the model";
  if (t.bridging_nodes > 0)
    text += "; " + std::to_string(t.bridging_nodes) +
            (t.bridging_nodes == 1 ? " node bridges" : " nodes bridge") + " gaps, up to " +
            significantText(t.bridge_spacings, 2) + " spacings off S";
  else
    text += "; no bridging node";
  return text;
}

}  // namespace dk
