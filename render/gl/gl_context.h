// An off-screen OpenGL context (OSMesa or EGL surfaceless) behind a move-only RAII handle.
#pragma once

#include <memory>
#include <string>
#include <string_view>

namespace dk::render {

struct GlFunctions;

/// Which library provides the context.
enum class Backend {
  kAuto,    ///< DKGRASP_GL=osmesa|egl if set, else OSMesa, then EGL surfaceless
  kOsMesa,  ///< Mesa's off-screen library (core profile); gone from Mesa 25.1
  kEgl,     ///< EGL on EGL_PLATFORM_SURFACELESS_MESA, configless and surfaceless
};

/// "auto", "osmesa" or "egl".
std::string_view backendName(Backend backend);

/// Parses "auto", "osmesa" or "egl" (as in DKGRASP_GL); throws std::invalid_argument otherwise.
Backend parseBackend(std::string_view name);

/// True when support for `backend` was compiled in (OSMesa is optional at build time).
bool isBackendBuilt(Backend backend);

/// Raises glibc's mmap and trim thresholds (32 MiB, 256 MiB): with the defaults llvmpipe's
/// per-frame allocations go to mmap/munmap and rendering is ~4x slower. Idempotent.
void tuneMallocForLlvmpipe();

/// An OpenGL >= 3.3 core-profile context that draws only into framebuffer objects.
/// Move-only; the context is destroyed with the last owner. Not thread-safe: use it from the
/// thread that created it.
class GlContext {
 public:
  /// Creates a context; kAuto tries OSMesa then EGL. Calls tuneMallocForLlvmpipe(). Throws
  /// std::runtime_error naming every backend tried and why it failed.
  static GlContext create(Backend backend = Backend::kAuto);

  GlContext(GlContext&& other) noexcept;
  GlContext& operator=(GlContext&& other) noexcept;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;
  ~GlContext();

  /// Makes this context current on the calling thread; throws std::runtime_error on failure.
  void makeCurrent() const;

  /// The backend that was actually used (never kAuto).
  Backend backend() const;
  /// GL_VENDOR, e.g. "Mesa/X.org".
  const std::string& vendor() const;
  /// GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  const std::string& renderer() const;
  /// GL_VERSION, e.g. "4.5 (Core Profile) Mesa 22.3.6".
  const std::string& version() const;
  /// One line: backend, vendor, renderer and version.
  std::string description() const;

  /// The entry points of this context (internal to render/; see render/gl/gl_functions.h).
  const GlFunctions& gl() const;

 private:
  struct Impl;
  explicit GlContext(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace dk::render
