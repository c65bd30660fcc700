// `dkgrasp analyze MESH [-o DIR] [--level L] [--per-node]`: analysis.json and model.ply.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>

#include "app/pipeline/analysis.h"

namespace dk {

/// What `analyze` writes and where.
struct AnalyzeCommandOptions {
  AnalysisOptions analysis;       ///< the pipeline's options
  std::filesystem::path out_dir;  ///< empty: defaultOutputDir(mesh)
  bool per_node = false;          ///< add per-node arrays to analysis.json
};

/// Registers the options shared by every command that analyses a mesh (level, limits, ...).
void addAnalysisFlags(CLI::App& command, AnalysisOptions& options);

/// Registers `analyze` on `app`; `run` is set to the command's action.
void addAnalyzeCommand(CLI::App& app, std::function<int()>& run);

}  // namespace dk
