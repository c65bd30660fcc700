// Gripper poses from another planner, read from CSV or JSON (docs/gripper.md, `score --poses`).
#pragma once

#include <string>
#include <vector>

#include "app/pipeline/gripper_pose.h"

namespace dk {

/// Reads a poses file: JSON when the name ends in .json or the text starts with '{' or '['
/// ({"poses": [T, ...]}, {"poses": [{"pose": T}, ...]}, analysis.json's {"grasps": [{"pose":
/// T}, ...]} or a bare array; T is 4 lists of 4 numbers, row-major), else CSV whose header
/// names the columns T00,...,T33 (others, such as --export-poses' rank and quality, are
/// ignored). Throws InputError "FILE: line N: problem" (JSON: "pose N: problem") for a file
/// that cannot be read, a missing column, a non-number, or a pose that is not a rigid motion
/// (rotation orthonormal within 1e-4, det +1, last row 0 0 0 1).
std::vector<GripperPose> readGripperPoses(const std::string& path);

/// The same, from the text of a file called `name`.
std::vector<GripperPose> parseGripperPoses(const std::string& text, const std::string& name);

}  // namespace dk
