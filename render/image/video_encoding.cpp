#include "render/image/video_encoding.h"

#include <webp/demux.h>
#include <webp/encode.h>
#include <webp/mux.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <utility>

#include "render/image/video_module.h"

namespace dk::render {

namespace {

void checkFrame(const cv::Mat& bgr, int width, int height, const char* who) {
  if (bgr.type() != CV_8UC3 || bgr.cols != width || bgr.rows != height)
    throw std::invalid_argument(std::string(who) + ": frames must be CV_8UC3 " +
                                std::to_string(width) + "x" + std::to_string(height) + ", got " +
                                std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows) +
                                " type " + std::to_string(bgr.type()));
}

}  // namespace

VideoInfo probeVideo(const std::filesystem::path& path) {
  DkVideoHeader header{};
  char message[512] = "";
  if (videoModule().probe(path.string().c_str(), &header, message, sizeof message) != 0)
    throw std::runtime_error(message);
  VideoInfo info;
  info.fourcc = header.fourcc;
  info.frames = header.frames;
  info.width = header.width;
  info.height = header.height;
  info.fps = header.fps;
  return info;
}

// ---- H.264.

struct H264Writer::Impl {
  std::filesystem::path path;
  int width = 0, height = 0;
  int frames = 0;
  bool finished = false;
  void* writer = nullptr;  // the video module's; closed by finish() or the destructor

  ~Impl() {
    if (writer) videoModule().close(writer);
  }
};

H264Writer::H264Writer(const std::filesystem::path& path, int width, int height, double fps)
    : impl_(std::make_unique<Impl>()) {
  // yuv420p halves the chroma resolution, so OpenCV's FFmpeg writer drops an odd last row or
  // column silently; refuse instead.
  if (width < 2 || height < 2 || width % 2 != 0 || height % 2 != 0)
    throw std::invalid_argument("H.264 frames must have an even width and height >= 2, got " +
                                std::to_string(width) + "x" + std::to_string(height));
  if (!(fps > 0) || !std::isfinite(fps))
    throw std::invalid_argument("H.264: fps must be > 0, got " + std::to_string(fps));
  if (path.extension() != ".mp4")
    throw std::invalid_argument(path.string() + ": the H.264 file name must end in .mp4");
  impl_->path = path;
  impl_->width = width;
  impl_->height = height;
  char message[512] = "";
  impl_->writer =
      videoModule().open(path.string().c_str(), width, height, fps, message, sizeof message);
  if (!impl_->writer) throw std::runtime_error(message);
}

H264Writer::H264Writer(H264Writer&&) noexcept = default;
H264Writer& H264Writer::operator=(H264Writer&&) noexcept = default;
H264Writer::~H264Writer() = default;  // Impl closes the module's writer

void H264Writer::write(const cv::Mat& bgr) {
  if (impl_->finished) throw std::logic_error("H264Writer::write after finish");
  checkFrame(bgr, impl_->width, impl_->height, "H.264");
  videoModule().write(impl_->writer, bgr.ptr<unsigned char>(), bgr.step);
  ++impl_->frames;
}

void H264Writer::finish() {
  if (impl_->finished) return;
  impl_->finished = true;
  videoModule().close(impl_->writer);
  impl_->writer = nullptr;
  if (impl_->frames == 0) throw std::runtime_error(impl_->path.string() + ": no frames written");
  // VideoWriter reports no encoding error: read the file's header back to be sure it is what
  // was asked for.
  const VideoInfo info = probeVideo(impl_->path);
  if (info.fourcc != "avc1" || info.width != impl_->width || info.height != impl_->height ||
      info.frames != impl_->frames)
    throw std::runtime_error(impl_->path.string() + ": the encoder wrote " + info.fourcc + " " +
                             std::to_string(info.width) + "x" + std::to_string(info.height) + ", " +
                             std::to_string(info.frames) + " frames; expected avc1 " +
                             std::to_string(impl_->width) + "x" + std::to_string(impl_->height) +
                             ", " + std::to_string(impl_->frames) + " frames");
}

int H264Writer::frames() const { return impl_->frames; }

// ---- Animated WebP.

struct AnimatedWebpEncoder::Impl {
  WebPAnimEncoder* encoder = nullptr;
  WebPConfig config;
  WebPPicture picture;
  int width = 0, height = 0;
  int timestamp_ms = 0;
  int frames = 0;
  bool finished = false;

  ~Impl() {
    WebPPictureFree(&picture);
    if (encoder) WebPAnimEncoderDelete(encoder);
  }
};

AnimatedWebpEncoder::AnimatedWebpEncoder(int width, int height, const WebpOptions& options)
    : impl_(std::make_unique<Impl>()) {
  if (width < 1 || height < 1 || width > WEBP_MAX_DIMENSION || height > WEBP_MAX_DIMENSION)
    throw std::invalid_argument("WebP: size must be in [1, " + std::to_string(WEBP_MAX_DIMENSION) +
                                "], got " + std::to_string(width) + "x" + std::to_string(height));
  if (!(options.quality >= 0 && options.quality <= 100) || options.method < 0 ||
      options.method > 6 || options.loop_count < 0)
    throw std::invalid_argument("WebP: quality must be in [0, 100], method in [0, 6]");
  impl_->width = width;
  impl_->height = height;
  if (!WebPConfigInit(&impl_->config) || !WebPPictureInit(&impl_->picture))
    throw std::runtime_error("WebP: libwebp version mismatch");
  impl_->config.quality = options.quality;
  impl_->config.method = options.method;
  impl_->config.lossless = options.lossless ? 1 : 0;
  // One thread: a second one saves no CPU time and the frames are already encoded beside the
  // renderer on their own thread.
  impl_->config.thread_level = 0;
  if (!WebPValidateConfig(&impl_->config)) throw std::invalid_argument("WebP: invalid options");
  impl_->picture.width = width;
  impl_->picture.height = height;
  impl_->picture.use_argb = 1;
  if (!WebPPictureAlloc(&impl_->picture)) throw std::runtime_error("WebP: out of memory");

  WebPAnimEncoderOptions anim;
  if (!WebPAnimEncoderOptionsInit(&anim))
    throw std::runtime_error("WebP: libwebp version mismatch");
  anim.anim_params.loop_count = options.loop_count;
  anim.anim_params.bgcolor = 0xffffffffu;  // white, as the frames' background
  // Sub-frames, no key frames (libwebp's default): each frame encodes only the rectangle that
  // changed, which leaves out the still caption bar and background. On a 72-frame 720^2
  // turntable that is both half the CPU time of all-key-frames and 20% smaller (method 2).
  anim.allow_mixed = 0;
  impl_->encoder = WebPAnimEncoderNew(width, height, &anim);
  if (!impl_->encoder) throw std::runtime_error("WebP: cannot create the animation encoder");
}

AnimatedWebpEncoder::AnimatedWebpEncoder(AnimatedWebpEncoder&&) noexcept = default;
AnimatedWebpEncoder& AnimatedWebpEncoder::operator=(AnimatedWebpEncoder&&) noexcept = default;
AnimatedWebpEncoder::~AnimatedWebpEncoder() = default;

void AnimatedWebpEncoder::add(const cv::Mat& bgr, int duration_ms) {
  Impl& m = *impl_;
  if (m.finished) throw std::logic_error("AnimatedWebpEncoder::add after finish");
  checkFrame(bgr, m.width, m.height, "WebP");
  if (duration_ms < 1) throw std::invalid_argument("WebP: frame duration must be >= 1 ms");
  // Rows into the picture's ARGB buffer (opaque), reused from frame to frame.
  cv::Mat argb(m.height, m.width, CV_8UC4, m.picture.argb,
               static_cast<size_t>(m.picture.argb_stride) * 4);
  cv::cvtColor(bgr, argb, cv::COLOR_BGR2BGRA);  // little-endian 0xAARRGGBB is B, G, R, A bytes
  if (!WebPAnimEncoderAdd(m.encoder, &m.picture, m.timestamp_ms, &m.config))
    throw std::runtime_error(std::string("WebP: encoding frame ") + std::to_string(m.frames) +
                             " failed: " + WebPAnimEncoderGetError(m.encoder));
  m.timestamp_ms += duration_ms;
  ++m.frames;
}

std::vector<unsigned char> AnimatedWebpEncoder::finish() {
  Impl& m = *impl_;
  if (m.finished) throw std::logic_error("AnimatedWebpEncoder::finish twice");
  m.finished = true;
  if (m.frames == 0) throw std::runtime_error("WebP: no frames");
  WebPData data;
  WebPDataInit(&data);
  if (!WebPAnimEncoderAdd(m.encoder, nullptr, m.timestamp_ms, nullptr) ||
      !WebPAnimEncoderAssemble(m.encoder, &data)) {
    WebPDataClear(&data);
    throw std::runtime_error(std::string("WebP: assembling the animation failed: ") +
                             WebPAnimEncoderGetError(m.encoder));
  }
  std::vector<unsigned char> bytes(data.bytes, data.bytes + data.size);
  WebPDataClear(&data);
  return bytes;
}

DecodedAnimation decodeAnimatedWebp(std::span<const unsigned char> bytes) {
  WebPData data{bytes.data(), bytes.size()};
  WebPAnimDecoderOptions options;
  if (!WebPAnimDecoderOptionsInit(&options)) throw std::runtime_error("WebP: version mismatch");
  options.color_mode = MODE_BGRA;
  options.use_threads = 0;
  WebPAnimDecoder* decoder = WebPAnimDecoderNew(&data, &options);
  if (!decoder) throw std::runtime_error("WebP: not a valid WebP file");
  DecodedAnimation out;
  WebPAnimInfo info;
  if (!WebPAnimDecoderGetInfo(decoder, &info)) {
    WebPAnimDecoderDelete(decoder);
    throw std::runtime_error("WebP: cannot read the animation's header");
  }
  out.width = static_cast<int>(info.canvas_width);
  out.height = static_cast<int>(info.canvas_height);
  out.loop_count = static_cast<int>(info.loop_count);
  while (WebPAnimDecoderHasMoreFrames(decoder)) {
    uint8_t* rgba = nullptr;
    int timestamp = 0;
    if (!WebPAnimDecoderGetNext(decoder, &rgba, &timestamp)) {
      WebPAnimDecoderDelete(decoder);
      throw std::runtime_error("WebP: frame " + std::to_string(out.frames.size()) +
                               " cannot be decoded");
    }
    const cv::Mat bgra(out.height, out.width, CV_8UC4, rgba);
    cv::Mat bgr;
    cv::cvtColor(bgra, bgr, cv::COLOR_BGRA2BGR);
    out.frames.push_back(std::move(bgr));
    out.timestamps_ms.push_back(timestamp);
  }
  WebPAnimDecoderDelete(decoder);
  return out;
}

}  // namespace dk::render
