// Frame sequences as video files: H.264 in MP4 through OpenCV's VideoWriter (FFmpeg, in a
// module loaded on first use: video_module.h), animated WebP through libwebp's
// WebPAnimEncoder, and the decoders that check them.
#pragma once

#include <filesystem>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <span>
#include <string>
#include <vector>

namespace dk::render {

/// What a video file holds, read from its container (no frame is decoded).
struct VideoInfo {
  std::string fourcc;  ///< codec tag, e.g. "avc1" for H.264
  int frames = 0;      ///< frame count the container declares
  int width = 0;       ///< pixels
  int height = 0;      ///< pixels
  double fps = 0.0;    ///< frames per second
};

/// Reads `path`'s container header through OpenCV's FFmpeg backend. Throws std::runtime_error
/// if OpenCV cannot open it.
VideoInfo probeVideo(const std::filesystem::path& path);

/// Writes BGR frames as H.264 (fourcc avc1, yuv420p: plays in browsers) into an MP4 file.
/// Streams: frames are encoded as they come, not kept. Move-only; one thread at a time.
class H264Writer {
 public:
  /// Opens `path` (its extension must be .mp4: FFmpeg picks the container from it) for
  /// width x height frames at `fps`. Throws std::invalid_argument for an odd or non-positive
  /// size (OpenCV would crop an odd one without a word) or fps <= 0, std::runtime_error when
  /// OpenCV cannot encode H.264 into the file.
  H264Writer(const std::filesystem::path& path, int width, int height, double fps);
  H264Writer(H264Writer&&) noexcept;
  H264Writer& operator=(H264Writer&&) noexcept;
  ~H264Writer();

  /// Encodes one CV_8UC3 BGR frame of the writer's size; throws std::invalid_argument for
  /// another type or size, std::logic_error after finish().
  void write(const cv::Mat& bgr);
  /// Flushes the encoder and closes the file, then checks it (probeVideo): codec avc1, the
  /// size and the number of frames written. Throws std::runtime_error if it is not so or no
  /// frame was written; the file is left for the caller to remove.
  void finish();
  /// Frames written so far.
  int frames() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// How an animated WebP is encoded.
struct WebpOptions {
  float quality = 80.0f;  ///< lossy quality 0..100
  int method = 2;         ///< speed/size trade-off 0 (fast) .. 6 (small)
  bool lossless = false;  ///< lossless frames instead of lossy
  int loop_count = 0;     ///< 0 loops forever
};

/// Encodes BGR frames into an animated WebP in memory (WebPAnimEncoder, libwebpmux).
/// Deterministic: the same frames and options give the same bytes. Move-only.
class AnimatedWebpEncoder {
 public:
  /// Throws std::invalid_argument for a non-positive size or options out of range,
  /// std::runtime_error if libwebp cannot make the encoder.
  AnimatedWebpEncoder(int width, int height, const WebpOptions& options = {});
  AnimatedWebpEncoder(AnimatedWebpEncoder&&) noexcept;
  AnimatedWebpEncoder& operator=(AnimatedWebpEncoder&&) noexcept;
  ~AnimatedWebpEncoder();

  /// Adds a CV_8UC3 BGR frame of the encoder's size shown for `duration_ms` (> 0). Throws
  /// std::invalid_argument for a wrong frame, std::runtime_error when libwebp fails,
  /// std::logic_error after finish().
  void add(const cv::Mat& bgr, int duration_ms);
  /// The whole file's bytes. Throws std::runtime_error without frames or when libwebp fails.
  std::vector<unsigned char> finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// An animated WebP decoded to full frames.
struct DecodedAnimation {
  int width = 0;                   ///< canvas pixels
  int height = 0;                  ///< canvas pixels
  int loop_count = 0;              ///< 0 loops forever
  std::vector<cv::Mat> frames;     ///< CV_8UC3 BGR, each the whole canvas
  std::vector<int> timestamps_ms;  ///< end time of each frame
};

/// Decodes an (animated or still) WebP with WebPAnimDecoder. Throws std::runtime_error for
/// bytes that are not a valid WebP.
DecodedAnimation decodeAnimatedWebp(std::span<const unsigned char> bytes);

}  // namespace dk::render
