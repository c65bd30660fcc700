// score.json: what `score` writes of the pairs it scored.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/pipeline/pair_scores.h"
#include "app/pipeline/pose_scores.h"

namespace dk {

/// score.json (schema dkgrasp.score/1, docs/cli.md): the analysis's parameters and one
/// record per pair, points in the input frame.
nlohmann::json scoresToJson(const Analysis& analysis, const std::string& pairs_path,
                            const std::vector<PairScore>& scores);

/// score.json for `score --poses` (schema dkgrasp.score/1 with "poses" instead of "pairs",
/// docs/gripper.md): per pose the closing's contacts, F, ε, collision and rejection.
nlohmann::json poseScoresToJson(const Analysis& analysis, const std::string& poses_path,
                                const std::string& convention,
                                const std::vector<PoseScore>& scores);

}  // namespace dk
