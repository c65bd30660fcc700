// `dkgrasp eval DATASET [-o DIR]`: the paper's precision/recall protocol over a dataset with
// ground-truth contact pairs, a sweep of a, b, c, DIR/eval.json and DIR/pr_curves.png.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "app/pipeline/grasp_evaluation.h"

namespace dk {

/// What `eval` reads and writes.
struct EvalCommandOptions {
  std::string dataset;            ///< manifest, or a folder holding dataset.json
  std::filesystem::path out_dir;  ///< empty: dkgrasp-out/eval
  EvalOptions eval;               ///< the analysis, the protocol and the sweep
};

/// eval.json (schema dkgrasp.eval/1, docs/eval.md): every field is deterministic.
nlohmann::json evalToJson(const EvalResult& result, const EvalOptions& options);

/// Reads and checks the whole dataset, evaluates, draws and encodes the plot, and only then
/// writes DIR/eval.json and DIR/pr_curves.png (each atomically). Prints the JSON's path.
int runEval(const EvalCommandOptions& options);

/// Registers `eval` on `app`; `run` is set to the command's action.
void addEvalCommand(CLI::App& app, std::function<int()>& run);

}  // namespace dk
