// The Wavefront OBJ reader. OBJ is read here rather than by assimp: assimp keeps one vertex per
// face corner and a few vectors per face, touching some 15 times the file's size in fresh
// memory (150 ms of page faults for a 70k-triangle scan in a fresh process, six times its
// parse), and it cannot say which line is wrong. This reader keeps the file's own vertex list
// and reports line numbers.
#pragma once

#include <string>
#include <utility>

#include "core/io/mesh_file_reading.h"
#include "core/io/mesh_loading.h"

namespace dk::mesh_io {

/// The OBJ file as a mesh with its own vertex list (polygons triangulated), and its counts.
/// Warnings go to `report`. Throws InputError naming the file and the line.
std::pair<TriangleMesh, SceneCounts> readObj(const std::string& path, const LoadOptions& options,
                                             LoadReport& report);

}  // namespace dk::mesh_io
