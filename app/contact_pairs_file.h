// Contact pairs from another planner, read from CSV or JSON (docs/cli.md, `score`).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace dk {

/// One pair of finger contacts, input frame and units.
struct ContactPair {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Vector3d q = Eigen::Vector3d::Zero();
  int line = 0;  ///< 1-based line of the file where the pair starts
};

/// Reads a pairs file: JSON when the name ends in .json or the first non-blank character is
/// '{' or '[' ({"pairs": [{"p": [x, y, z], "q": [x, y, z]}, ...]} or the bare array; other
/// keys are ignored), else CSV with the header px,py,pz,qx,qy,qz and six numbers per line
/// (blank lines skipped). Throws InputError "FILE: line N: problem" for a missing or
/// unreadable file, a wrong header, a malformed line, or a number that is not finite.
std::vector<ContactPair> readContactPairs(const std::string& path);

/// The same, from the text of a file called `name` (for messages).
std::vector<ContactPair> parseContactPairs(const std::string& text, const std::string& name);

}  // namespace dk
