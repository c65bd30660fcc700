// The GLSL files of shaders/, embedded into the library at build time (cmake/EmbedFiles.cmake).
#pragma once

#include <string_view>
#include <vector>

namespace dk::render {

/// The text of the embedded shader file `name` (e.g. "mesh.vert"); throws std::invalid_argument
/// for a name that is not embedded.
std::string_view shaderSource(std::string_view name);

/// The names of all embedded shader files, sorted.
std::vector<std::string_view> shaderNames();

}  // namespace dk::render
