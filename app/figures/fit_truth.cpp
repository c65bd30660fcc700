#include "app/figures/fit_truth.h"

#include <algorithm>

#include "app/figures/figure_text.h"
#include "app/figures/object_display.h"

namespace dk {

FitTruth fitTruth(const Analysis& a, const ObjectDisplay* d) {
  const FitQuality& q = a.model.fit.quality;
  const double spacing = nodeSpacing(a);
  FitTruth t;
  t.truncation_unit = q.coverage_max;
  if (d && d->vertex_model_distance.size() > 0)
    t.truncation_unit = std::max(t.truncation_unit, d->vertex_model_distance.maxCoeff());
  t.truncation_input = a.normalization.lengthToInput(t.truncation_unit);
  t.truncation_spacings = t.truncation_unit / spacing;
  t.bridging_nodes = q.bridging_nodes;
  for (size_t i = 0; i < a.model.fit.bridging.size(); ++i)
    if (a.model.fit.bridging[i])
      t.bridge_unit = std::max(t.bridge_unit, a.model.fit.node_distance[i]);
  t.bridge_spacings = t.bridge_unit / spacing;
  return t;
}

std::string fitTruthText(const FitTruth& t) {
  // One spacing: the sag of a TR cell over a curved S and a cube's rounded corner (0.6) stay
  // below it, a missing limb or ear (the dino's toes 1.8) is above it.
  std::string text = t.truncation_spacings >= 1.0
                         ? "truncated: part of S is " + significantText(t.truncation_input) +
                               " input units (" + significantText(t.truncation_spacings, 2) +
                               " node spacings) from the model"
                         : "not truncated: S is within " +
                               significantText(t.truncation_spacings, 2) + " node spacings (" +
                               significantText(t.truncation_input) + " input units) of the model";
  if (t.bridging_nodes > 0)
    text += "; " + std::to_string(t.bridging_nodes) +
            (t.bridging_nodes == 1 ? " node bridges" : " nodes bridge") + " gaps, up to " +
            significantText(t.bridge_spacings, 2) + " spacings off S";
  else
    text += "; no bridging node";
  return text;
}

}  // namespace dk
