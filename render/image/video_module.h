// Loads the H.264 module (render/image/video_module/) on first use, so that a process that
// writes no video never loads OpenCV's videoio (see video_module_abi.h).
#pragma once

#include "render/image/video_module_abi.h"

namespace dk::render {

/// The module's functions.
struct VideoModule {
  DkH264Open open = nullptr;
  DkH264Write write = nullptr;
  DkH264Close close = nullptr;
  DkVideoProbe probe = nullptr;
};

/// The module, loaded once per process from the path the build gives (or DKGRASP_VIDEO_MODULE
/// when set) and kept for the life of the process. Thread-safe. Throws std::runtime_error
/// naming the file and dlerror's reason when it cannot be loaded.
const VideoModule& videoModule();

}  // namespace dk::render
