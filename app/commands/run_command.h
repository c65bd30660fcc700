// `dkgrasp run [MESH] [-o DIR]`: the whole job in one command (analyze + sheet), on the
// bundled sample when no mesh is given.
#pragma once

#include <filesystem>
#include <string>

#include "app/commands/command_line.h"

namespace dk {

/// The mesh `run` uses without MESH.
inline constexpr const char* kBundledSample = "ycb_006_mustard_bottle.obj";

/// The bundled sample `name`, looked for in <exe dir>/../../samples (build tree),
/// <exe dir>/../share/dkgrasp/samples (install), then DKGRASP_SAMPLES_DIR (the source tree).
/// Throws InputError naming every place looked in when none has it.
std::filesystem::path findBundledSample(const std::string& name);

/// Registers `run`.
void addRunCommand(CommandLine& cli);

}  // namespace dk
