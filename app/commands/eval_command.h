// `dkgrasp eval DATASET [-o DIR]`: the paper's precision/recall protocol over a dataset with
// ground-truth contact pairs, a sweep of a, b, c, DIR/eval.json and DIR/pr_curves.png.
#pragma once

#include <filesystem>
#include <string>

#include "app/commands/command_line.h"
#include "app/pipeline/grasp_evaluation.h"

namespace dk {

/// What `eval` reads and writes.
struct EvalCommandOptions {
  std::string dataset;            ///< manifest, or a folder holding dataset.json
  std::filesystem::path out_dir;  ///< empty: dkgrasp-out/eval
  EvalOptions eval;               ///< the analysis, the protocol and the sweep
};

/// Reads and checks the whole dataset, evaluates, draws and encodes the plot, and only then
/// writes DIR/eval.json and DIR/pr_curves.png (each atomically). Prints the JSON's path.
int runEval(const EvalCommandOptions& options);

/// Registers `eval`.
void addEvalCommand(CommandLine& cli);

}  // namespace dk
