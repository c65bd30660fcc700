#include "render/gl/gl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <malloc.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <utility>
#include <vector>

#include "render/gl/gl_functions.h"

#if DKGRASP_HAVE_OSMESA
#include <GL/osmesa.h>
#endif

namespace dk::render {

namespace {

// The string GL returns is static and owned by the driver; NULL here is the classic symptom of
// calling through a dispatch table that has no current context (libGL linked before OSMesa).
std::string glString(const GlFunctions& gl, GLenum name) {
  const GLubyte* value = gl.GetString(name);
  if (value == nullptr) {
    throw std::runtime_error("glGetString returned NULL: the context is not current");
  }
  return reinterpret_cast<const char*>(value);
}

bool hasExtension(const char* list, std::string_view name) {
  if (list == nullptr) return false;
  std::string_view rest(list);
  while (!rest.empty()) {
    const size_t end = rest.find(' ');
    if (rest.substr(0, end) == name) return true;
    if (end == std::string_view::npos) break;
    rest.remove_prefix(end + 1);
  }
  return false;
}

void* eglLoader(const char* name, void*) {
  return reinterpret_cast<void*>(eglGetProcAddress(name));
}

#if DKGRASP_HAVE_OSMESA
void* osMesaLoader(const char* name, void*) {
  return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
}
#endif

std::string eglErrorText(const char* what) {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", static_cast<unsigned>(eglGetError()));
  return std::string(what) + " failed (EGL error " + code + ")";
}

}  // namespace

struct GlContext::Impl {
  Backend backend = Backend::kAuto;
  GlFunctions gl;
  std::string vendor;
  std::string renderer;
  std::string version;

  // EGL: the display is a process-wide singleton per platform, shared by every context made on
  // it, so it is initialised but never terminated (eglTerminate would kill the others).
  EGLDisplay egl_display = EGL_NO_DISPLAY;
  EGLContext egl_context = EGL_NO_CONTEXT;

#if DKGRASP_HAVE_OSMESA
  OSMesaContext os_mesa_context = nullptr;
  // OSMesa insists on a colour buffer to make a context current; all drawing goes to FBOs.
  std::array<unsigned char, 4> os_mesa_buffer{};
#endif

  Impl() = default;
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  ~Impl() {
    if (egl_context != EGL_NO_CONTEXT) {
      if (eglGetCurrentContext() == egl_context) {
        eglMakeCurrent(egl_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      }
      eglDestroyContext(egl_display, egl_context);
    }
#if DKGRASP_HAVE_OSMESA
    if (os_mesa_context != nullptr) OSMesaDestroyContext(os_mesa_context);
#endif
  }

  void makeCurrent() {
    if (backend == Backend::kEgl) {
      // OSMesa and Mesa's EGL share one dispatch (libglapi), so another context may have taken
      // it while EGL still believes this one is current; rebinding from scratch is the only way
      // to be sure the calls that follow land here.
      if (eglGetCurrentContext() == egl_context) {
        eglMakeCurrent(egl_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      }
      if (!eglMakeCurrent(egl_display, EGL_NO_SURFACE, EGL_NO_SURFACE, egl_context)) {
        throw std::runtime_error(eglErrorText("eglMakeCurrent"));
      }
      return;
    }
#if DKGRASP_HAVE_OSMESA
    if (!OSMesaMakeCurrent(os_mesa_context, os_mesa_buffer.data(), GL_UNSIGNED_BYTE, 1, 1)) {
      throw std::runtime_error("OSMesaMakeCurrent failed");
    }
#endif
  }

  static std::unique_ptr<Impl> createBackend(Backend backend);
  static std::unique_ptr<Impl> createOsMesa(std::unique_ptr<Impl> impl);
  static std::unique_ptr<Impl> createEgl(std::unique_ptr<Impl> impl);

  void queryStrings() {
    vendor = glString(gl, GL_VENDOR);
    renderer = glString(gl, GL_RENDERER);
    version = glString(gl, GL_VERSION);
    GLint major = 0;
    GLint minor = 0;
    gl.GetIntegerv(GL_MAJOR_VERSION, &major);
    gl.GetIntegerv(GL_MINOR_VERSION, &minor);
    if (major * 10 + minor < 33) {
      throw std::runtime_error("OpenGL 3.3 core is required, got " + version);
    }
  }
};

#if DKGRASP_HAVE_OSMESA
std::unique_ptr<GlContext::Impl> GlContext::Impl::createOsMesa(std::unique_ptr<Impl> impl) {
  // Core profile, no depth/stencil/accum in the window buffer: our FBOs carry their own.
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            0,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_ACCUM_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  impl->os_mesa_context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (impl->os_mesa_context == nullptr) {
    throw std::runtime_error("OSMesaCreateContextAttribs (core profile 3.3) failed");
  }
  impl->backend = Backend::kOsMesa;
  impl->makeCurrent();
  impl->gl = loadGlFunctions(osMesaLoader, nullptr);
  impl->queryStrings();
  return impl;
}
#endif

std::unique_ptr<GlContext::Impl> GlContext::Impl::createEgl(std::unique_ptr<Impl> impl) {
  const char* client_extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!hasExtension(client_extensions, "EGL_MESA_platform_surfaceless")) {
    throw std::runtime_error("EGL_MESA_platform_surfaceless is not supported");
  }
  auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (getPlatformDisplay == nullptr) {
    throw std::runtime_error("eglGetPlatformDisplayEXT is not available");
  }
  impl->egl_display =
      getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (impl->egl_display == EGL_NO_DISPLAY) {
    throw std::runtime_error(eglErrorText("eglGetPlatformDisplayEXT(surfaceless)"));
  }
  EGLint major = 0;
  EGLint minor = 0;
  if (!eglInitialize(impl->egl_display, &major, &minor)) {
    throw std::runtime_error(eglErrorText("eglInitialize"));
  }
  const char* extensions = eglQueryString(impl->egl_display, EGL_EXTENSIONS);
  if (!hasExtension(extensions, "EGL_KHR_surfaceless_context")) {
    throw std::runtime_error("EGL_KHR_surfaceless_context is not supported");
  }
  if (!eglBindAPI(EGL_OPENGL_API)) throw std::runtime_error(eglErrorText("eglBindAPI"));

  // Configless when possible: no surface is ever made, so no config is needed.
  EGLConfig config = EGL_NO_CONFIG_KHR;
  if (!hasExtension(extensions, "EGL_KHR_no_config_context") &&
      !hasExtension(extensions, "EGL_MESA_configless_context")) {
    const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLint count = 0;
    if (!eglChooseConfig(impl->egl_display, config_attributes, &config, 1, &count) || count < 1) {
      throw std::runtime_error(eglErrorText("eglChooseConfig"));
    }
  }
  const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                       3,
                                       EGL_CONTEXT_MINOR_VERSION,
                                       3,
                                       EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                       EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                       EGL_NONE};
  impl->egl_context =
      eglCreateContext(impl->egl_display, config, EGL_NO_CONTEXT, context_attributes);
  if (impl->egl_context == EGL_NO_CONTEXT) {
    throw std::runtime_error(eglErrorText("eglCreateContext (core profile 3.3)"));
  }
  impl->backend = Backend::kEgl;
  impl->makeCurrent();
  impl->gl = loadGlFunctions(eglLoader, nullptr);
  impl->queryStrings();
  return impl;
}

std::unique_ptr<GlContext::Impl> GlContext::Impl::createBackend(Backend backend) {
  auto impl = std::make_unique<Impl>();
  if (backend == Backend::kEgl) return createEgl(std::move(impl));
#if DKGRASP_HAVE_OSMESA
  return createOsMesa(std::move(impl));
#else
  throw std::runtime_error("this build has no OSMesa support");
#endif
}

std::string_view backendName(Backend backend) {
  switch (backend) {
    case Backend::kAuto:
      return "auto";
    case Backend::kOsMesa:
      return "osmesa";
    case Backend::kEgl:
      return "egl";
  }
  return "unknown";
}

Backend parseBackend(std::string_view name) {
  for (Backend backend : {Backend::kAuto, Backend::kOsMesa, Backend::kEgl}) {
    if (name == backendName(backend)) return backend;
  }
  throw std::invalid_argument("unknown GL backend '" + std::string(name) +
                              "' (expected auto, osmesa or egl)");
}

bool isBackendBuilt(Backend backend) {
#if DKGRASP_HAVE_OSMESA
  return true;
#else
  return backend != Backend::kOsMesa;
#endif
}

void tuneMallocForLlvmpipe() {
  // llvmpipe allocates and frees multi-megabyte bins every frame; above the default 128 KiB
  // mmap threshold each one is a fresh mmap plus page faults, and trimming returns the heap
  // top to the kernel only to fault it in again. 32 MiB is glibc's maximum mmap threshold.
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 256 * 1024 * 1024);
}

GlContext GlContext::create(Backend backend) {
  tuneMallocForLlvmpipe();
  if (backend == Backend::kAuto) {
    if (const char* env = std::getenv("DKGRASP_GL"); env != nullptr && *env != '\0') {
      try {
        backend = parseBackend(env);
      } catch (const std::invalid_argument& error) {
        throw std::runtime_error(std::string("DKGRASP_GL: ") + error.what());
      }
    }
  }
  std::vector<Backend> candidates;
  if (backend == Backend::kAuto) {
    if (isBackendBuilt(Backend::kOsMesa)) candidates.push_back(Backend::kOsMesa);
    candidates.push_back(Backend::kEgl);
  } else {
    candidates.push_back(backend);
  }
  std::string failures;
  for (Backend candidate : candidates) {
    try {
      return GlContext(Impl::createBackend(candidate));
    } catch (const std::exception& error) {
      failures += (failures.empty() ? "" : "; ") + std::string(backendName(candidate)) + ": " +
                  error.what();
    }
  }
  throw std::runtime_error("no OpenGL context could be created (" + failures + ")");
}

GlContext::GlContext(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
GlContext::GlContext(GlContext&& other) noexcept = default;
GlContext& GlContext::operator=(GlContext&& other) noexcept = default;
GlContext::~GlContext() = default;

void GlContext::makeCurrent() const { impl_->makeCurrent(); }
Backend GlContext::backend() const { return impl_->backend; }
const std::string& GlContext::vendor() const { return impl_->vendor; }
const std::string& GlContext::renderer() const { return impl_->renderer; }
const std::string& GlContext::version() const { return impl_->version; }
const GlFunctions& GlContext::gl() const { return impl_->gl; }

std::string GlContext::description() const {
  return std::string(backendName(impl_->backend)) + ": " + impl_->vendor + " | " + impl_->renderer +
         " | " + impl_->version;
}

}  // namespace dk::render
