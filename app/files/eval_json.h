// eval.json: what `eval` writes of an evaluation (schema dkgrasp.eval/1, docs/eval.md).
#pragma once

#include <nlohmann/json.hpp>

#include "app/pipeline/grasp_evaluation.h"

namespace dk {

/// eval.json: every field is deterministic.
nlohmann::json evalToJson(const EvalResult& result, const EvalOptions& options);

}  // namespace dk
