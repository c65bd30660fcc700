// analysis.json (schema dkgrasp.analysis/1, docs/analysis-schema.md).
#pragma once

#include <nlohmann/json.hpp>

#include "app/pipeline/analysis.h"

namespace dk {

/// The analysis as JSON; points in the input frame and units unless a field says otherwise.
/// `per_node` adds the per-node arrays. Every field but timings_ms is deterministic.
nlohmann::json analysisToJson(const Analysis& analysis, bool per_node);

/// The "parameters" object of analysis.json: every value the kernels, F, the search and ε used.
nlohmann::json parametersToJson(const Analysis& analysis);

/// {"features": {tau, ...}, "factors": {F_tau, ...}} of one pair, as in analysis.json.
nlohmann::json pairQualityToJson(const PairQuality& quality);

}  // namespace dk
