// The H.264 module: OpenCV's FFmpeg backend behind the C interface of video_module_abi.h.
// Built as a loadable module so that only the processes that write video load videoio.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <opencv2/videoio.hpp>
#include <string>

#include "render/image/video_module_abi.h"

namespace {

void say(char* message, size_t size, const std::string& text) {
  if (size > 0) std::snprintf(message, size, "%s", text.c_str());
}

std::string fourccText(int code) {
  std::string s;
  for (int i = 0; i < 4; ++i) {
    const char c = static_cast<char>((code >> (8 * i)) & 0xff);
    s += c >= 0x20 && c < 0x7f ? c : '?';
  }
  return s;
}

struct Writer {
  cv::VideoWriter writer;
  int width = 0, height = 0;
};

}  // namespace

extern "C" {

__attribute__((visibility("default"))) void* dk_h264_open(const char* path, int width, int height,
                                                          double fps, char* message,
                                                          size_t message_size) {
  try {
    auto* w = new Writer;
    w->width = width;
    w->height = height;
    // The FFmpeg backend by name: another backend (GStreamer, if OpenCV had one) could pick
    // another container or codec for the same fourcc.
    const int fourcc = cv::VideoWriter::fourcc('a', 'v', 'c', '1');
    if (!w->writer.open(path, cv::CAP_FFMPEG, fourcc, fps, cv::Size(width, height), true)) {
      delete w;
      say(message, message_size,
          std::string(path) +
              ": OpenCV's VideoWriter cannot encode H.264 (fourcc avc1) here; it needs "
              "OpenCV's FFmpeg backend with an H.264 encoder (libx264)");
      return nullptr;
    }
    return w;
  } catch (const std::exception& e) {
    say(message, message_size, std::string(path) + ": " + e.what());
    return nullptr;
  }
}

__attribute__((visibility("default"))) void dk_h264_write(void* writer, const unsigned char* bgr,
                                                          size_t row_bytes) {
  auto* w = static_cast<Writer*>(writer);
  const cv::Mat frame(w->height, w->width, CV_8UC3, const_cast<unsigned char*>(bgr), row_bytes);
  w->writer.write(frame);
}

__attribute__((visibility("default"))) void dk_h264_close(void* writer) {
  auto* w = static_cast<Writer*>(writer);
  w->writer.release();
  delete w;
}

__attribute__((visibility("default"))) int dk_video_probe(const char* path, DkVideoHeader* header,
                                                          char* message, size_t message_size) {
  try {
    cv::VideoCapture capture(path, cv::CAP_FFMPEG);
    if (!capture.isOpened()) {
      say(message, message_size, std::string(path) + ": OpenCV cannot open it");
      return 1;
    }
    const std::string fourcc = fourccText(static_cast<int>(capture.get(cv::CAP_PROP_FOURCC)));
    std::memcpy(header->fourcc, fourcc.c_str(), 5);
    header->frames = static_cast<int>(std::lround(capture.get(cv::CAP_PROP_FRAME_COUNT)));
    header->width = static_cast<int>(capture.get(cv::CAP_PROP_FRAME_WIDTH));
    header->height = static_cast<int>(capture.get(cv::CAP_PROP_FRAME_HEIGHT));
    header->fps = capture.get(cv::CAP_PROP_FPS);
    return 0;
  } catch (const std::exception& e) {
    say(message, message_size, std::string(path) + ": " + e.what());
    return 1;
  }
}

}  // extern "C"
