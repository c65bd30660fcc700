// `dkgrasp score MESH --pairs FILE [-o DIR]`: features, F and ε of contact pairs from another
// planner, written to DIR/score.json.
#pragma once

#include <filesystem>
#include <string>

#include "app/commands/command_line.h"
#include "app/pipeline/analysis.h"
#include "app/pipeline/gripper_pose.h"

namespace dk {

/// What `score` reads and where it writes.
struct ScoreCommandOptions {
  AnalysisOptions analysis;       ///< the pipeline's options
  std::string pairs_path;         ///< CSV or JSON pairs file (app/files/contact_pairs_file.h)
  std::string poses_path;         ///< or gripper poses (app/files/poses_file.h); one of the two
  PoseConvention convention = PoseConvention::kDkgrasp;  ///< how the poses' frame sits
  std::filesystem::path out_dir;  ///< empty: defaultOutputDir(mesh)
};

/// Validates the options, reads the pairs file (before any analysis, so that a bad file
/// costs nothing), analyses the mesh, scores every pair and writes DIR/score.json atomically.
/// Prints its path. Throws OptionError, InputError (mesh or pairs file) or OutputError.
int runScore(const ScoreCommandOptions& options);

/// Registers `score`.
void addScoreCommand(CommandLine& cli);

}  // namespace dk
