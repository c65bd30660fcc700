#include "render/image/video_module.h"

#include <dlfcn.h>

#include <cstdlib>
#include <mutex>
#include <stdexcept>
#include <string>

namespace dk::render {

namespace {

std::string modulePath() {
  const char* chosen = std::getenv("DKGRASP_VIDEO_MODULE");
  return chosen && *chosen ? chosen : DKGRASP_VIDEO_MODULE_PATH;
}

template <typename Function>
Function symbol(void* handle, const char* name, const std::string& path) {
  void* address = ::dlsym(handle, name);
  if (!address) throw std::runtime_error(path + ": the video module lacks " + name);
  return reinterpret_cast<Function>(address);
}

}  // namespace

const VideoModule& videoModule() {
  static std::once_flag once;
  static VideoModule module;
  static std::string failure;
  std::call_once(once, [] {
    const std::string path = modulePath();
    // Never closed: OpenCV's FFmpeg backend keeps threads and static state of its own.
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* reason = ::dlerror();
      failure = path + ": cannot load the video module: " + (reason ? reason : "unknown reason");
      return;
    }
    try {
      module.open = symbol<DkH264Open>(handle, "dk_h264_open", path);
      module.write = symbol<DkH264Write>(handle, "dk_h264_write", path);
      module.close = symbol<DkH264Close>(handle, "dk_h264_close", path);
      module.probe = symbol<DkVideoProbe>(handle, "dk_video_probe", path);
    } catch (const std::exception& e) {
      failure = e.what();
      module = {};
    }
  });
  if (!failure.empty()) throw std::runtime_error(failure);
  return module;
}

}  // namespace dk::render
