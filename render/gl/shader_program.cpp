#include "render/gl/shader_program.h"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "render/gl/gl_context.h"
#include "render/gl/gl_functions.h"
#include "render/gl/shader_sources.h"

namespace dk::render {

namespace {

GLenum stageOf(std::string_view name) {
  auto endsWith = [&](std::string_view suffix) {
    return name.size() >= suffix.size() && name.substr(name.size() - suffix.size()) == suffix;
  };
  if (endsWith(".vert")) return GL_VERTEX_SHADER;
  if (endsWith(".frag")) return GL_FRAGMENT_SHADER;
  throw std::invalid_argument("shader '" + std::string(name) + "' is neither .vert nor .frag");
}

// The info log of a shader or a program whose `status` (compile or link) is not GL_TRUE, read
// with its pair of GL entry points; nothing when the status is GL_TRUE.
template <typename GetIv, typename GetInfoLog>
std::optional<std::string> failureLog(GLuint object, GLenum status, GetIv get_iv,
                                      GetInfoLog get_info_log) {
  GLint ok = GL_FALSE;
  get_iv(object, status, &ok);
  if (ok == GL_TRUE) return std::nullopt;
  GLint length = 0;
  get_iv(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<size_t>(std::max(length, 1)), '\0');
  get_info_log(object, length, nullptr, log.data());
  return log;
}

// Returns the shader name; the caller owns it. Throws with the log on a compile error.
GLuint compile(const GlFunctions& gl, std::string_view name) {
  const std::string_view source = shaderSource(name);
  const GLuint shader = gl.CreateShader(stageOf(name));
  const GLchar* text = source.data();
  const GLint length = static_cast<GLint>(source.size());
  gl.ShaderSource(shader, 1, &text, &length);
  gl.CompileShader(shader);
  if (const auto log = failureLog(shader, GL_COMPILE_STATUS, gl.GetShaderiv, gl.GetShaderInfoLog)) {
    gl.DeleteShader(shader);
    throw std::runtime_error("shader " + std::string(name) + " does not compile: " + *log);
  }
  return shader;
}

}  // namespace

const std::vector<ProgramSources>& programSources() {
  static const std::vector<ProgramSources> programs = {
      {"mesh", "mesh.vert", "lit.frag"},
      {"glyph", "glyph.vert", "lit.frag"},
      {"screen", "screen.vert", "flat.frag"},
  };
  return programs;
}

void compileShaderFile(const GlContext& context, std::string_view name) {
  const GlFunctions& gl = context.gl();
  gl.DeleteShader(compile(gl, name));
}

ShaderProgram::ShaderProgram(const GlContext& context, const ProgramSources& sources)
    : context_(&context) {
  const GlFunctions& gl = context.gl();
  const GLuint vertex = compile(gl, sources.vertex_shader);
  GLuint fragment = 0;
  try {
    fragment = compile(gl, sources.fragment_shader);
  } catch (...) {
    gl.DeleteShader(vertex);
    throw;
  }
  id_ = gl.CreateProgram();
  gl.AttachShader(id_, vertex);
  gl.AttachShader(id_, fragment);
  gl.LinkProgram(id_);
  // Once linked the shader objects are no longer needed; detaching lets GL free them now.
  gl.DetachShader(id_, vertex);
  gl.DetachShader(id_, fragment);
  gl.DeleteShader(vertex);
  gl.DeleteShader(fragment);
  if (const auto log = failureLog(id_, GL_LINK_STATUS, gl.GetProgramiv, gl.GetProgramInfoLog)) {
    gl.DeleteProgram(id_);
    id_ = 0;
    throw std::runtime_error("program " + std::string(sources.name) + " (" +
                             std::string(sources.vertex_shader) + " + " +
                             std::string(sources.fragment_shader) + ") does not link: " + *log);
  }
}

ShaderProgram::ShaderProgram(ShaderProgram&& other) noexcept
    : context_(other.context_), id_(std::exchange(other.id_, 0)) {}

ShaderProgram& ShaderProgram::operator=(ShaderProgram&& other) noexcept {
  if (this != &other) {
    if (id_ != 0) context_->gl().DeleteProgram(id_);
    context_ = other.context_;
    id_ = std::exchange(other.id_, 0);
  }
  return *this;
}

ShaderProgram::~ShaderProgram() {
  if (id_ != 0) context_->gl().DeleteProgram(id_);
}

int ShaderProgram::uniform(const char* name) const {
  const GLint location = context_->gl().GetUniformLocation(id_, name);
  if (location < 0) {
    throw std::runtime_error("shader program has no active uniform " + std::string(name));
  }
  return location;
}

}  // namespace dk::render
