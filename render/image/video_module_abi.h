// The C interface of the H.264 module (render/image/video_module/): OpenCV's VideoWriter and
// VideoCapture, loaded only when a video is written or probed. Linking OpenCV's videoio (and
// the FFmpeg, GStreamer and GDAL libraries behind it) into the binary costs 0.14 s at every
// process start, which is more than an analysis of a small mesh takes.
#pragma once

#include <cstddef>

extern "C" {

/// A container header as the module reads it.
struct DkVideoHeader {
  char fourcc[5];  ///< codec tag, NUL-terminated
  int frames;
  int width;
  int height;
  double fps;
};

/// The functions the module exports, by these names. Each failing call writes a one-line
/// message (NUL-terminated, cut to `message_size`) into `message`.
using DkH264Open = void* (*)(const char* path, int width, int height, double fps, char* message,
                             size_t message_size);  ///< a writer, or null
using DkH264Write = void (*)(void* writer, const unsigned char* bgr, size_t row_bytes);
using DkH264Close = void (*)(void* writer);  ///< flushes, closes and frees the writer
using DkVideoProbe = int (*)(const char* path, DkVideoHeader* header, char* message,
                             size_t message_size);  ///< 0 when read

}  // extern "C"
