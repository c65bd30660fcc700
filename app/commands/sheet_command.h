// `dkgrasp sheet MESH [-o DIR] [--size PX] [--level L] [--candidates K]`: the analysis, its
// figures (DIR/sheet.png, DIR/panels/NN-name.png, DIR/candidates/rank-NN.png) and analysis.json.
#pragma once

#include <filesystem>
#include <string>

#include "app/commands/command_line.h"
#include "app/figures/figure_sheet.h"
#include "app/pipeline/analysis.h"

namespace dk {

/// What `sheet` (and `run`) draw and where.
struct SheetCommandOptions {
  SheetOptions sheet;             ///< the analysis and its figures
  std::filesystem::path out_dir;  ///< empty: defaultOutputDir(mesh)
  std::string export_poses;       ///< --export-poses: the ranked poses as CSV (empty: none)
};

/// Registers -o (into `out_dir`), --size, --candidates, --up, --no-timings, --per-node and the
/// analysis flags on `command`.
void addSheetFlags(CommandLine& cli, CLI::App* command, SheetOptions& options,
                   std::filesystem::path& out_dir);

/// Validates everything, analyses the mesh, draws and encodes every image in memory, and only
/// then writes DIR/analysis.json, DIR/model.ply and the images (each atomically), so a failure
/// leaves no partial output. Prints the sheet's path. Throws OptionError, InputError,
/// OutputError, or std::runtime_error when no GL context can be made.
int runSheet(const SheetCommandOptions& options);

/// Registers `sheet`.
void addSheetCommand(CommandLine& cli);

}  // namespace dk
