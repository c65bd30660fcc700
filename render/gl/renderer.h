// Draws a Scene through a Camera into an image, off screen, anti-aliased and deterministic.
#pragma once

#include <memory>
#include <opencv2/core/mat.hpp>

#include "render/scene/camera.h"
#include "render/scene/scene.h"

namespace dk::render {

class GlContext;

/// Settings fixed for the life of a Renderer, except the background (setBackground).
struct RendererOptions {
  Rgb background{1.0f, 1.0f, 1.0f};  ///< image background, RGB in [0, 1]
  /// Multisample anti-aliasing samples per pixel, pinned so that output does not vary with
  /// the driver's choice; 1 turns anti-aliasing off. Must not exceed GL_MAX_SAMPLES.
  int samples = 4;
};

/// Wall-clock time of the phases of the last render, milliseconds.
struct RenderTimings {
  double prepare_ms = 0.0;   ///< flattening the scene and uploading it
  double draw_ms = 0.0;      ///< drawing and the multisample resolve, until the GPU is idle
  double readback_ms = 0.0;  ///< glReadPixels into the image
};

/// Renders scenes with one GL context. Reusable across any number of scenes and image sizes:
/// GL objects are made once and resized, never leaked. Keeps a reference to the context, which
/// must stay where it is (not moved from) and outlive the renderer. One thread at a time.
class Renderer {
 public:
  /// Compiles the shaders and makes the buffers. Throws std::runtime_error if a shader fails
  /// or std::invalid_argument if options.samples is not in [1, GL_MAX_SAMPLES].
  explicit Renderer(GlContext& context, const RendererOptions& options = {});
  Renderer(Renderer&& other) noexcept;
  Renderer& operator=(Renderer&& other) noexcept;
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;
  ~Renderer();

  /// Renders `scene` seen by `camera` as a width x height CV_8UC3 BGR image. Throws
  /// std::invalid_argument for a malformed scene or a size outside [1, max renderbuffer size],
  /// std::runtime_error on a GL failure.
  cv::Mat render(const Scene& scene, const Camera& camera, int width, int height);

  /// Changes the background of later renders (RGB in [0, 1]).
  void setBackground(const Rgb& rgb);
  /// The options in force.
  const RendererOptions& options() const;
  /// Timings of the last render.
  const RenderTimings& lastTimings() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dk::render
