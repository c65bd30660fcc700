// What the mesh readers share (obj_reader, binary_stl_reader, mesh_file_checks and the assimp
// path in mesh_loading): the limits, the file counts and a few text helpers. Internal to the
// loader; the rest of core sees only mesh_loading.h.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "core/io/mesh_loading.h"
#include "core/util/errors.h"

namespace dk::mesh_io {

inline constexpr std::size_t kBinaryStlHeader = 84;  // 80-byte comment + uint32 triangle count
inline constexpr std::size_t kBinaryStlFacet = 50;   // normal, 3 vertices (float32) + uint16

/// What a reader found in the file, before cleaning.
struct SceneCounts {
  long vertices = 0;
  long faces = 0;
  long polygons = 0;
  long points_and_lines = 0;
  long triangles = 0;  // after triangulation
  long meshes = 0;     // mesh instances merged
};

std::string lowerCase(std::string s);

/// "1 vertex", "2 vertices".
std::string plural(long n, const char* one, const char* many);

/// Quoted file content must not smuggle control bytes (or a NUL that ends what()) into a
/// message: the first max_length characters, others than printable ASCII as '?'.
std::string printable(const std::string& text, std::size_t max_length = 20);

/// Blanks within a line of a text format.
bool isLineSpace(char c);

/// Bytes no text file holds (NUL and the other C0 controls but TAB, LF, VT, FF, CR, and DEL).
bool isBinaryByte(unsigned char c);

/// A coordinate written as a decimal number (a leading '+' allowed, "nan" and "inf" too);
/// out-of-range values become +-Inf or 0 as strtod makes them. nullopt for anything else.
std::optional<double> parseCoordinate(std::string_view word);

/// The next blank-separated word of `line`, which loses it and what came before.
std::string_view nextWord(std::string_view& line);

/// A mesh of T triangles uses at most 3T vertices: more than that in a file are unused ones, so
/// the triangle limit bounds the memory a file's vertex list may take too.
long vertexLimit(const LoadOptions& options);

InputError tooManyVertices(const std::string& path, long long vertices, const LoadOptions& options);

/// The file's bytes, at most max_bytes of them. Throws InputError on a read error.
std::string readFile(const std::string& path, std::size_t max_bytes = SIZE_MAX);

}  // namespace dk::mesh_io
