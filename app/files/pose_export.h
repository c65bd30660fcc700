// --export-poses FILE: strategy 1's ranked grasps as gripper poses (docs/gripper.md).
#pragma once

#include <string>

#include "app/pipeline/analysis.h"

namespace dk {

/// CSV with the header rank,quality,epsilon,opening,T00,...,T33: one line per grasp of
/// strategy 1 with a pose (input frame and units; T row-major; epsilon empty where not
/// computed). Numbers with 17 significant digits.
std::string posesCsv(const Analysis& analysis);

}  // namespace dk
