// Checks of STL and OFF files before assimp reads them (PLY files: ply_file_check.h): assimp
// believes their headers and counts, and returns a wrong mesh or a vague message when they lie.
// Each check either throws an InputError that says what is wrong, or says how to read the file.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "core/io/mesh_loading.h"

namespace dk::mesh_io {

// What to hand to assimp: the file itself, or a repaired copy in memory.
struct AssimpInput {
  std::optional<std::string> memory;  // when set, read this instead of the file
  std::string hint;                   // format hint for reading from memory
  /// Set for a binary STL, with the facet count its header gives: read by readBinaryStl.
  std::optional<std::uint32_t> binary_stl_facets;
  bool ascii_stl = false;  ///< an ASCII STL: read by readAsciiStl
};

/// Tells binary from ASCII STL and checks a binary one's count against the file size; both are
/// read by our readers (readBinaryStl, readAsciiStl), not assimp. After a binary STL's last
/// facet, fewer than 50 bytes or up to 1 MiB of zeros are ignored with a warning in `report`;
/// more is refused (not an STL file).
AssimpInput checkStl(const std::string& path, std::uintmax_t size, const LoadOptions& options,
                     LoadReport& report);

/// Checks an OFF file and hands it on as a plain OFF without comments.
AssimpInput checkOff(const std::string& path, const LoadOptions& options);

}  // namespace dk::mesh_io
