// Which gripper checks the grasps and in which units the mesh is (docs/gripper.md): the
// --gripper NAME|FILE|none and --units values, resolved.
#pragma once

#include <optional>
#include <string>

#include "core/grasp/parallel_gripper.h"

namespace dk {

/// The length unit of the input mesh. Grippers are described in metres.
enum class LengthUnits : int { kAuto = 0, kMetres, kCentimetres, kMillimetres, kInches };

/// "auto", "m", "cm", "mm", "in".
const char* unitsName(LengthUnits units);

/// Metres per unit (0 for kAuto).
double metresPer(LengthUnits units);

/// --units auto's guess from the bounding-box diagonal of the mesh in its own units: metres up
/// to kAutoMetresUpTo, else millimetres (YCB and ACRONYM meshes are in metres, CAD and STL in
/// millimetres; cm and in are never guessed).
LengthUnits guessUnits(double diagonal);
constexpr double kAutoMetresUpTo = 5.0;

/// The gripper `spec` names: nothing for "none", a built-in by name, else the JSON file at that
/// path (docs/gripper.md), validated. Throws OptionError("gripper", ...) when spec is neither a
/// built-in name nor an existing file, InputError naming the file when it cannot be used.
std::optional<ParallelGripper> resolveGripper(const std::string& spec);

/// A gripper from the text of a JSON description file called `name`. Throws InputError.
ParallelGripper parseGripperJson(const std::string& text, const std::string& name);

}  // namespace dk
