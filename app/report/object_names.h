// Folder names for the objects of a report or batch: distinct, safe in any file system and URL.
#pragma once

#include <string>
#include <vector>

namespace dk {

/// One folder name per mesh path, in the same order. A name is the file's stem with every byte
/// outside [A-Za-z0-9_-] replaced by '_' (at most 80 bytes; "mesh" when nothing is left), so
/// it never equals a page (index.html) nor needs escaping. Names are claimed in list order,
/// compared without case (case-insensitive file systems): the first "duck" gets `duck`, the
/// next ones `duck-2`, `duck-3`, ... The same list always gives the same names.
std::vector<std::string> objectFolderNames(const std::vector<std::string>& mesh_paths);

}  // namespace dk
