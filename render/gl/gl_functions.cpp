#include "render/gl/gl_functions.h"

#include <cstdio>
#include <stdexcept>
#include <string>

namespace dk::render {

GlFunctions loadGlFunctions(GlProcLoader loader, void* user_data) {
  GlFunctions gl;
  // Casting through void* is how every GL loader works: GetProcAddress returns an untyped
  // pointer, and POSIX guarantees object and function pointers convert losslessly.
#define DK_RENDER_GL_LOAD(type, name)                                                     \
  gl.name = reinterpret_cast<type>(loader("gl" #name, user_data));                        \
  if (gl.name == nullptr) {                                                               \
    throw std::runtime_error("GL entry point gl" #name " is not provided by the driver"); \
  }
  DK_RENDER_GL_FUNCTIONS(DK_RENDER_GL_LOAD)
#undef DK_RENDER_GL_LOAD
  return gl;
}

void checkGlError(const GlFunctions& gl, std::string_view what) {
  const GLenum error = gl.GetError();
  if (error == GL_NO_ERROR) return;
  // Drain the queue so the next check reports its own errors, not this one's leftovers.
  while (gl.GetError() != GL_NO_ERROR) {
  }
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", error);
  throw std::runtime_error("GL error " + std::string(code) + " in " + std::string(what));
}

}  // namespace dk::render
