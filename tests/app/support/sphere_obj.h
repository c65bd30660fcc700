// A latitude-longitude unit sphere (a mesh unrelated to TI's grid) written as an OBJ file, for
// the tests that need a smooth object through the real loader.
#pragma once

#include <filesystem>
#include <string>

namespace dk::test {

/// Writes the sphere with `rings` latitude bands and `segments` longitudes (outward faces) to
/// a per-process file named after `stem` in the temporary folder; returns its path.
std::filesystem::path writeUvSphereObj(const std::string& stem, int rings, int segments);

}  // namespace dk::test
