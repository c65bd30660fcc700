// The check of PLY files before assimp reads them: assimp's PLY reader believes the header's
// element counts and returns a wrong mesh when they lie, so the data is walked against them.
#pragma once

#include <cstdint>
#include <string>

#include "core/io/mesh_file_checks.h"

namespace dk::mesh_io {

/// Walks the data of the PLY file `path` of `size` bytes against its header's counts and types;
/// throws an InputError that says what is wrong. Hands the file itself to assimp.
AssimpInput checkPly(const std::string& path, std::uintmax_t size, const LoadOptions& options);

}  // namespace dk::mesh_io
