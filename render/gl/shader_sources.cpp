#include "render/gl/shader_sources.h"

#include <cstddef>
#include <stdexcept>
#include <string>

// Defined in the source that cmake/EmbedFiles.cmake generates from shaders/.
namespace dk::embedded {
extern const std::size_t kShadersCount;
extern const std::string_view kShadersNames[];
extern const std::string_view kShadersContents[];
}  // namespace dk::embedded

namespace dk::render {

std::string_view shaderSource(std::string_view name) {
  for (std::size_t i = 0; i < embedded::kShadersCount; ++i) {
    if (embedded::kShadersNames[i] == name) return embedded::kShadersContents[i];
  }
  throw std::invalid_argument("no embedded shader named '" + std::string(name) + "'");
}

std::vector<std::string_view> shaderNames() {
  return std::vector<std::string_view>(embedded::kShadersNames,
                                       embedded::kShadersNames + embedded::kShadersCount);
}

}  // namespace dk::render
