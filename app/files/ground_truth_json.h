// ground_truth.json: what `ground-truth` writes (docs/eval.md).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "core/mesh/normalization.h"
#include "core/quality/epsilon_ground_truth.h"

namespace dk {

/// The JSON that `score` and `eval` read (app/files/contact_pairs_file.h ignores the other keys),
/// with each pair's ε (points in the input frame of `mesh_path`) and how the file was made. No
/// times and no folders: the same mesh and options give the same bytes wherever they run.
nlohmann::json groundTruthToJson(const GroundTruthSearch& search, const GroundTruthOptions& options,
                                 const Normalization& normalization, const std::string& mesh_path);

}  // namespace dk
