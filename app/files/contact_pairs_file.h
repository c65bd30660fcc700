// Contact pairs from another planner, read from CSV or JSON (docs/cli.md, `score`).
#pragma once

#include <string>
#include <vector>

#include "app/pipeline/contact_pair.h"

namespace dk {

/// Reads a pairs file: JSON when the name ends in .json or the first non-blank character is
/// '{' or '[' ({"pairs": [{"p": [x, y, z], "q": [x, y, z]}, ...]} or the bare array; other
/// keys are ignored), else CSV with the header px,py,pz,qx,qy,qz and six numbers per line
/// (blank lines skipped). Throws InputError "FILE: line N: problem" for a missing or
/// unreadable file, a wrong header, a malformed line, or a number that is not finite.
std::vector<ContactPair> readContactPairs(const std::string& path);

/// The same, from the text of a file called `name` (for messages).
std::vector<ContactPair> parseContactPairs(const std::string& text, const std::string& name);

}  // namespace dk
