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

/// A 4 × 4 pose as row-major nested lists [[T00, T01, T02, T03], ...].
nlohmann::json poseJson(const Eigen::Matrix4d& pose);

/// A pose of the unit frame (a GraspApproach's) moved to the input frame and units: the same
/// rotation (the normalisation does not rotate), the translation mapped back.
Eigen::Matrix4d poseToInput(const Analysis& analysis, const Eigen::Matrix4d& pose_unit);

}  // namespace dk
