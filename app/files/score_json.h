// score.json: what `score` writes of the pairs it scored.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/pipeline/pair_scores.h"

namespace dk {

/// score.json (schema dkgrasp.score/1, docs/cli.md): the analysis's parameters and one
/// record per pair, points in the input frame.
nlohmann::json scoresToJson(const Analysis& analysis, const std::string& pairs_path,
                            const std::vector<PairScore>& scores);

}  // namespace dk
