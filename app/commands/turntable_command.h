// `dkgrasp turntable MESH [-o DIR] [--frames N] [--size PX] [--layers LIST]`: the analysis, then
// the camera's orbit around the object as DIR/turntable.mp4 (H.264) and DIR/turntable.webp.
#pragma once

#include <filesystem>

#include "app/commands/command_line.h"
#include "app/figures/turntable.h"
#include "app/pipeline/analysis.h"

namespace dk {

/// What `turntable` draws and where.
struct TurntableCommandOptions {
  AnalysisOptions analysis;       ///< the pipeline's options
  std::filesystem::path out_dir;  ///< empty: defaultOutputDir(mesh)
  TurntableOptions turntable;     ///< frames, size, layers, ...
  bool timings = false;           ///< print the time split (render, read-back, H.264, WebP)
};

/// Validates everything, analyses the mesh and writes the two files (writeTurntable). Prints
/// the MP4's path on stdout, warnings and (with --timings) the time split on stderr. Throws
/// OptionError, InputError, OutputError, or std::runtime_error when no GL context can be made.
int runTurntable(const TurntableCommandOptions& options);

/// Registers `turntable`.
void addTurntableCommand(CommandLine& cli);

}  // namespace dk
