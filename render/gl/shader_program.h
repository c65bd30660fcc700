// Compiling and linking the embedded shaders into GL programs.
#pragma once

#include <string_view>
#include <vector>

namespace dk::render {

class GlContext;

/// The two shader files that make one program.
struct ProgramSources {
  std::string_view name;            ///< what the renderer calls the program
  std::string_view vertex_shader;   ///< embedded file name, e.g. "mesh.vert"
  std::string_view fragment_shader;  ///< embedded file name, e.g. "lit.frag"
};

/// Every program the renderer links; each embedded shader file appears in at least one.
const std::vector<ProgramSources>& programSources();

/// Compiles one embedded shader file on its own (stage from its extension) and discards it;
/// throws std::runtime_error with the compiler log. `context` must be current.
void compileShaderFile(const GlContext& context, std::string_view name);

/// A linked GL program. Move-only; deletes the program on destruction, so the context that
/// made it must be current then.
class ShaderProgram {
 public:
  /// Compiles and links two embedded files; throws std::runtime_error with the GL log.
  ShaderProgram(const GlContext& context, const ProgramSources& sources);
  ShaderProgram(ShaderProgram&& other) noexcept;
  ShaderProgram& operator=(ShaderProgram&& other) noexcept;
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;
  ~ShaderProgram();

  /// The GL program name.
  unsigned int id() const { return id_; }
  /// Location of a uniform; throws std::runtime_error if the program has no such active uniform.
  int uniform(const char* name) const;

 private:
  const GlContext* context_ = nullptr;
  unsigned int id_ = 0;
};

}  // namespace dk::render
