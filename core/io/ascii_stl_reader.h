// The ASCII STL reader. ASCII STL is read here rather than by assimp, which skips any word it
// does not know (a misspelt keyword, a binary byte), drops a facet's fourth vertex with only a
// log message, and holds every corner and normal in fresh memory. This reader follows the
// grammar, names the line of what is wrong, and keeps only the distinct corners, as the binary
// reader does.
#pragma once

#include <string>
#include <utility>

#include "core/io/mesh_file_reading.h"
#include "core/io/mesh_loading.h"

namespace dk::mesh_io {

/// The solids of the ASCII STL `path` merged into one mesh, corners at identical positions
/// merged while reading (`merged_corners` says how many); facets beyond the triangle limit are
/// counted, not stored. Keywords are matched in any case. A file that ends without its last
/// `endsolid` is read with a warning in `report`. Throws InputError naming the line for
/// anything else the grammar does not allow, a facet of other than three vertices included.
std::pair<TriangleMesh, SceneCounts> readAsciiStl(const std::string& path,
                                                  const LoadOptions& options, LoadReport& report,
                                                  long& merged_corners);

}  // namespace dk::mesh_io
