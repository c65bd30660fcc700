// `dkgrasp score MESH --pairs FILE [-o DIR]`: features, F and ε of contact pairs from another
// planner, written to DIR/score.json.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <string>

#include "app/pipeline/analysis.h"

namespace dk {

/// What `score` reads and where it writes.
struct ScoreCommandOptions {
  AnalysisOptions analysis;       ///< the pipeline's options
  std::string pairs_path;         ///< CSV or JSON pairs file (app/files/contact_pairs_file.h)
  std::filesystem::path out_dir;  ///< empty: defaultOutputDir(mesh)
};

/// Validates the options, reads the pairs file (before any analysis, so that a bad file
/// costs nothing), analyses the mesh, scores every pair and writes DIR/score.json atomically.
/// Prints its path. Throws UsageError, InputError (mesh or pairs file) or OutputError.
int runScore(const ScoreCommandOptions& options);

/// Registers `score` on `app`; `run` is set to the command's action.
void addScoreCommand(CLI::App& app, std::function<int()>& run);

}  // namespace dk
