// The binary STL reader. Binary STL is read here rather than by assimp, which keeps every
// facet's normal and three corners in fresh memory (about 500 MB for two million facets, twice
// the time): corners at bit-identical positions are merged while reading, as cleanMesh's exact
// pass would merge them (float to double is exact and one-to-one), so only the distinct
// positions are kept.
#pragma once

#include <cstdint>
#include <string>
#include <utility>

#include "core/io/mesh_file_reading.h"

namespace dk::mesh_io {

/// The `facets` facets of the binary STL `path` (its header checked by checkStl), corners at
/// identical positions merged while reading; `merged_corners` says how many.
std::pair<TriangleMesh, SceneCounts> readBinaryStl(const std::string& path, std::uint32_t facets,
                                                   long& merged_corners);

}  // namespace dk::mesh_io
