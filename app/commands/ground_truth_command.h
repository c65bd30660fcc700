// `dkgrasp ground-truth MESH [-o FILE]`: ε-optimal contact pairs on the input mesh, the ground
// truth of `eval` (docs/eval.md), as JSON {"pairs": [{"p", "q", "epsilon"}]} in input coordinates.
#pragma once

#include <string>

#include "app/commands/command_line.h"
#include "core/io/mesh_loading.h"
#include "core/quality/epsilon_ground_truth.h"

namespace dk {

/// What `ground-truth` reads and writes.
struct GroundTruthCommandOptions {
  std::string mesh_path;      ///< the object
  std::string out_path;       ///< the JSON; empty: dkgrasp-out/<mesh stem>/ground_truth.json
  LoadOptions load;           ///< loading and cleaning, as for analyze
  GroundTruthOptions search;  ///< samples, pairs kept, separation, ε's contact model
};

/// Loads, cleans and normalises the mesh as `analyze` does, searches, and writes the JSON
/// (atomically). Prints its path and, on stderr, what the search cost.
int runGroundTruth(const GroundTruthCommandOptions& options);

/// Registers `ground-truth`.
void addGroundTruthCommand(CommandLine& cli);

}  // namespace dk
