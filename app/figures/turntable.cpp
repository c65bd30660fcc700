#include "app/figures/turntable.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "app/figures/figure_cameras.h"
#include "app/figures/turntable_layers.h"
#include "app/files/output_files.h"
#include "app/jobs/encoder_thread.h"
#include "app/jobs/terminal_progress.h"
#include "core/util/errors.h"
#include "core/util/stopwatch.h"
#include "render/image/video_encoding.h"

namespace dk {

namespace {

using Vec3 = Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;

// ---- The orbit.

// The unit direction from the object's centre to the eye of frame i: azimuth about the up axis
// from the iso corner (front + right), at a fixed elevation; the last frame is one step short
// of the first, so that the loop has no repeated frame.
Vec3 eyeDirection(const ViewAxes& axes, double elevation_degrees, int frame, int frames) {
  const Vec3 up = axes.up.normalized();
  const Vec3 front = (axes.front - axes.front.dot(up) * up).normalized();
  const Vec3 right = up.cross(front);
  const double azimuth = (45.0 + 360.0 * frame / frames) * kPi / 180.0;
  const double elevation = elevation_degrees * kPi / 180.0;
  return std::cos(elevation) * (std::cos(azimuth) * front + std::sin(azimuth) * right) +
         std::sin(elevation) * up;
}

// Eye distance from `center` at which every point fits a width x height image seen along
// `direction` (eye towards centre) with `padding` of each side to spare, the eye outside every
// point; the centre stays in the middle of the image (unlike fitCamera, which re-centres), so
// the object does not wander as it turns.
double orbitDistance(const Vec3& center, const Vec3& direction, const Vec3& up,
                     const render::Points& points, int width, int height, double padding) {
  const double distance = fittingDistance(center, direction, up, points, width, height, padding);
  double nearest = 0;
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const Vec3 r = points.row(i).transpose() - center;
    nearest = std::max(nearest, -r.dot(direction));
  }
  return std::max(distance, 1.2 * nearest + 1e-6);
}

// One camera per frame, all at the same distance: the largest any frame needs.
std::vector<render::Camera> orbitCameras(const ObjectDisplay& display,
                                         const render::Points& fit_points,
                                         const TurntableOptions& o, int width, int height) {
  const ViewAxes& axes = display.axes;
  const Vec3 center = display.frame.center;
  std::vector<Vec3> directions;
  double distance = 0;
  for (int i = 0; i < o.frames; ++i) {
    const Vec3 direction = -eyeDirection(axes, o.elevation_degrees, i, o.frames);
    render::Camera probe(center, display.frame.radius);
    probe.lookAlong(direction, axes.up);
    distance = std::max(distance, orbitDistance(center, probe.direction(), probe.up(), fit_points,
                                                width, height, 0.04));
    directions.push_back(direction);
  }
  const render::Camera base(center, display.frame.radius);
  const double radius = radiusForDistance(distance, width, height, base.margin());
  std::vector<render::Camera> cameras;
  for (const Vec3& direction : directions) {
    render::Camera camera(center, radius > 0 ? radius : display.frame.radius);
    camera.lookAlong(direction, axes.up);
    cameras.push_back(camera);
  }
  return cameras;
}

// ---- The caption bar.

// Text size of the caption bar: 15 px at 720.
double captionTextPx(int size) { return std::max(9.0, std::round(size / 48.0)); }

// A title line and one line per layer, rounded up to an even height for neatness.
int captionBarHeight(int size, size_t detail_lines) {
  const double text_px = captionTextPx(size);
  const int rows = 1 + static_cast<int>(std::max<size_t>(1, detail_lines));
  const int height = static_cast<int>(std::lround((1.35 * rows + 0.9) * text_px));
  return height + height % 2;
}

// Title and details on the left, the colour bar on the right, on a pale strip under the view.
// Lines too long for the strip shrink, all details alike (down to 7 px; beyond, clipped).
cv::Mat drawCaptionBar(const TurntableScene& scene, int width, int height, double text_px,
                       render::TextRenderer& text) {
  cv::Mat bar(height, width, CV_8UC3, cv::Scalar(246, 246, 246));
  cv::line(bar, {0, 0}, {width - 1, 0}, cv::Scalar(205, 205, 205), 1);
  const int pad = std::max(3, static_cast<int>(std::lround(0.45 * text_px)));
  const bool color_bar = !scene.color_bars.empty();
  const int bar_width = color_bar ? static_cast<int>(std::lround(0.25 * width)) : 0;
  const int text_width = width - 2 * pad - (color_bar ? bar_width + 2 * pad : 0);
  render::TextStyle title;
  title.size_px = text_px;
  title.face = render::FontFace::kBold;
  title.color = Eigen::Vector3f(0.1f, 0.1f, 0.1f);
  title.v_align = render::VAlign::kTop;
  render::TextStyle details = title;
  details.face = render::FontFace::kRegular;
  details.size_px = 0.9 * text_px;
  details.color = Eigen::Vector3f(0.25f, 0.25f, 0.25f);
  const auto shrink = [&](render::TextStyle& style, const std::string& line) {
    const int measured = text.measure(line, style).width;
    if (measured > text_width)
      style.size_px = std::max(7.0, std::floor(style.size_px * text_width / measured));
  };
  shrink(title, scene.title);
  for (const std::string& line : scene.details) shrink(details, line);
  double y = pad;
  text.draw(bar, scene.title, cv::Point2d(pad, y), title);
  for (const std::string& line : scene.details) {
    y += 1.35 * text_px;
    text.draw(bar, line, cv::Point2d(pad, y), details);
  }
  if (color_bar) {
    render::ColorBarOptions options = scene.color_bars.front();
    options.orientation = render::Orientation::kHorizontal;
    options.text_size_px = std::max(7.0, std::min(0.85 * text_px, (height - 2.0 * pad) / 4.4));
    options.target_ticks = 3;  // a narrow strip: few labels, none overlapping
    render::drawColorBar(bar, cv::Rect(width - bar_width - pad, pad, bar_width, height - 2 * pad),
                         options, text);
  }
  return bar;
}

// WebP stores whole milliseconds: frame i ends at round((i + 1) * 1000 / fps), so the loop
// keeps the rate without drift.
int frameDurationMs(int frame, double fps) {
  const auto end = [&](int i) { return static_cast<int>(std::lround(i * 1000.0 / fps)); };
  return std::max(1, end(frame + 1) - end(frame));
}

}  // namespace

void validate(const TurntableOptions& o) {
  if (o.frames < 4 || o.frames > 3600)
    throw OptionError("turntable.frames", "must be in [4, 3600], got " + std::to_string(o.frames));
  if (o.size < 128 || o.size > 4096)
    throw OptionError("turntable.size",
                      "must be in [128, 4096] pixels, got " + std::to_string(o.size));
  if (o.size % 2 != 0)
    throw OptionError("turntable.size", "must be even (H.264 needs even frame sizes; " +
                                            std::to_string(o.size) + " is not rounded), got " +
                                            std::to_string(o.size));
  if (!(o.fps >= 1 && o.fps <= 120))
    throw OptionError("turntable.fps", "must be in [1, 120], got " + std::to_string(o.fps));
  if (!(o.elevation_degrees >= -80 && o.elevation_degrees <= 80))
    throw OptionError("turntable.elevation_degrees",
                      "must be in [-80, 80] degrees, got " + std::to_string(o.elevation_degrees));
  if (o.webp_quality < 1 || o.webp_quality > 100)
    throw OptionError("turntable.webp_quality",
                      "must be in [1, 100], got " + std::to_string(o.webp_quality));
  viewAxesFor(o.up_axis, "turntable.up_axis");
  parseTurntableLayers(o.layers);
}

TurntableTimings writeTurntable(const Analysis& analysis, const TurntableOptions& o,
                                FigureRenderer& renderer, const std::filesystem::path& dir) {
  const Stopwatch total;
  validate(o);
  TurntableTimings timings;
  const std::vector<TurntableLayer> layers = parseTurntableLayers(o.layers);

  Stopwatch stage;
  const ObjectDisplay display =
      prepareObjectDisplay(analysis, viewAxesFor(o.up_axis, "turntable.up_axis"));
  const TurntableScene scene = buildTurntableScene(analysis, display, layers);
  const int bar_height = captionBarHeight(o.size, scene.details.size());
  const int view_height = o.size - bar_height;
  const cv::Mat caption =
      drawCaptionBar(scene, o.size, bar_height, captionTextPx(o.size), renderer.text());
  const std::vector<render::Camera> cameras =
      orbitCameras(display, scene.fit_points, o, o.size, view_height);
  timings.render_ms += stage.ms();

  std::error_code exists_error;
  const bool made_dir = !std::filesystem::exists(dir, exists_error);
  ensureDirectory(dir);
  // On failure: the temporary goes, and so does DIR if this call made it and it is empty.
  const auto clean_up = [&](const std::filesystem::path& tmp) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    if (made_dir && std::filesystem::is_empty(dir, ignored)) std::filesystem::remove(dir, ignored);
  };
  const std::filesystem::path mp4 = dir / "turntable.mp4";
  const std::filesystem::path webp = dir / "turntable.webp";
  // FFmpeg picks the container from the extension, so the temporary name keeps ".mp4".
  const std::filesystem::path mp4_tmp =
      dir / (".turntable.tmp-" + std::to_string(::getpid()) + ".mp4");
  std::vector<unsigned char> webp_bytes;
  try {
    // An encoder's failure names the file it was writing, by its final name.
    const std::string tmp_prefix = mp4_tmp.string() + ": ";
    const auto naming = [&](const std::filesystem::path& path, auto&& step) {
      try {
        step();
      } catch (const std::runtime_error& e) {
        std::string problem = e.what();
        if (problem.rfind(tmp_prefix, 0) == 0) problem.erase(0, tmp_prefix.size());
        throw OutputError(path.string() + ": " + problem);
      }
    };
    std::optional<render::H264Writer> h264;
    naming(mp4, [&] { h264.emplace(mp4_tmp, o.size, o.size, o.fps); });
    render::WebpOptions webp_options;
    webp_options.quality = static_cast<float>(o.webp_quality);
    render::AnimatedWebpEncoder webp_encoder(o.size, o.size, webp_options);

    int webp_frame = 0;
    EncoderThread h264_thread(
        "dkgrasp-h264", [&](const cv::Mat& frame) { naming(mp4, [&] { h264->write(frame); }); },
        [&] { naming(mp4, [&] { h264->finish(); }); });
    EncoderThread webp_thread(
        "dkgrasp-webp",
        [&](const cv::Mat& frame) {
          naming(webp, [&] { webp_encoder.add(frame, frameDurationMs(webp_frame++, o.fps)); });
        },
        [&] { naming(webp, [&] { webp_bytes = webp_encoder.finish(); }); });

    ProgressLine progress(std::cerr, !o.quiet && stderrIsTerminal(), "turntable", o.frames);
    PanelView view;
    view.scene = scene.scene;
    for (int i = 0; i < o.frames; ++i) {
      stage = Stopwatch();
      view.camera = cameras[static_cast<size_t>(i)];
      view.labels = labelsFacing(scene.labels, view.camera);
      cv::Mat frame(o.size, o.size, CV_8UC3);
      renderer.renderView(view, o.size, view_height).copyTo(frame.rowRange(0, view_height));
      caption.copyTo(frame.rowRange(view_height, o.size));
      const double readback = renderer.lastRenderTimings().readback_ms;
      timings.readback_ms += readback;
      timings.render_ms += stage.ms() - readback;
      // A push fails only after its encoder failed; join() below rethrows the error.
      if (!h264_thread.push(frame) || !webp_thread.push(frame)) break;
      ++timings.frames;
      progress.update(i + 1);
    }
    timings.h264_ms = h264_thread.join();
    timings.webp_ms = webp_thread.join();
    progress.finish();
    h264.reset();
  } catch (...) {
    clean_up(mp4_tmp);
    throw;
  }

  // Both files complete: the WebP (written atomically) first, then the MP4 renamed into place,
  // so that turntable.mp4 present means both are.
  try {
    writeFileAtomically(webp, std::string_view(reinterpret_cast<const char*>(webp_bytes.data()),
                                               webp_bytes.size()));
  } catch (...) {
    clean_up(mp4_tmp);
    throw;
  }
  std::error_code error;
  std::filesystem::rename(mp4_tmp, mp4, error);
  if (error) {
    std::error_code ignored;
    std::filesystem::remove(webp, ignored);
    clean_up(mp4_tmp);
    throw OutputError(mp4.string() + ": cannot rename into place: " + error.message());
  }
  timings.total_ms = total.ms();
  return timings;
}

}  // namespace dk
