// `dkgrasp analyze MESH [-o DIR] [--level L] [--per-node]`: analysis.json and model.ply.
#pragma once

#include <filesystem>
#include <string>

#include "app/commands/command_line.h"
#include "app/pipeline/analysis.h"

namespace dk {

/// What `analyze` writes and where.
struct AnalyzeCommandOptions {
  AnalysisOptions analysis;       ///< the pipeline's options
  std::filesystem::path out_dir;  ///< empty: defaultOutputDir(mesh)
  bool per_node = false;          ///< add per-node arrays to analysis.json
  std::string export_poses;       ///< --export-poses: the ranked poses as CSV (empty: none)
};

/// Registers --export-poses FILE on `command`.
void addExportPosesFlag(CLI::App* command, std::string& path);

/// Refuses --export-poses without a gripper (UsageError), before any work.
void checkExportPoses(const std::string& path, const AnalysisOptions& options);

/// Writes the poses CSV (pose_export.h) atomically when `path` is set.
void writeExportedPoses(const std::string& path, const Analysis& analysis);

/// Registers on `command` the flags shared by every command that analyses a mesh (level,
/// limits, F's parameters, the gripper, ε), each bound to the field it sets.
void addAnalysisFlags(CommandLine& cli, CLI::App* command, AnalysisOptions& options);

/// Registers `analyze`.
void addAnalyzeCommand(CommandLine& cli);

}  // namespace dk
