// A turntable: the camera orbits the still object once (the light rides with the camera) and
// the frames become DIR/turntable.mp4 (H.264) and DIR/turntable.webp (animated WebP).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/figures/figure_sheet.h"
#include "app/pipeline/analysis.h"

namespace dk {

/// What a turntable shows and how. Validated by validate() before any work.
struct TurntableOptions {
  int frames = 72;  ///< frames per 360° orbit, 4..3600
  int size = 720;   ///< frame width and height in pixels: even (H.264), 128..4096
  /// Layer names (docs/cli.md): kernels, cc:J, fit (at most one of these colours the object),
  /// grasp, safety. Empty: {"kernels", "grasp"}.
  std::vector<std::string> layers;
  bool quiet = false;             ///< no progress line on stderr, even when it is a terminal
  double fps = 24.0;              ///< playback rate of both files, 1..120
  double elevation_degrees = 20;  ///< the camera's height above the object's horizon, -80..80
  std::string up_axis = "z";      ///< the object's up (the orbit's axis): x, y, z, -x, -y, -z
  int webp_quality = 80;          ///< lossy WebP quality 1..100
};

/// Throws OptionError naming the first option out of range (an odd --size included: frames are
/// not rounded, so that the files have the size asked for) or a layer name not understood.
void validate(const TurntableOptions& options);

/// Busy time of each stage, milliseconds, summed over the frames. The encoders run on their
/// own threads beside the renderer, so total_ms (wall) is less than the sum.
struct TurntableTimings {
  double render_ms = 0;    ///< building the frames' scenes, drawing, labels and caption bar
  double readback_ms = 0;  ///< glReadPixels and the RGBA -> BGR conversion
  double h264_ms = 0;      ///< OpenCV's VideoWriter, flush and header check included
  double webp_ms = 0;      ///< WebPAnimEncoder, assembling the file included
  double total_ms = 0;     ///< wall time of writeTurntable, writing the files included
  int frames = 0;          ///< frames rendered
};

/// Renders the orbit of `analysis`'s object with `renderer` (its GL context reused) and writes
/// DIR/turntable.mp4 and DIR/turntable.webp, each under a temporary name renamed when
/// complete (the WebP first, the MP4 last); a failure leaves no partial file, no temporary,
/// and not DIR if this call created it. Throws OptionError for bad options (validate) or a layer
/// the analysis lacks (cc:J beyond the computed orders), OutputError naming a file that cannot be
/// written or an H.264 encoder that is missing, std::runtime_error when rendering fails.
TurntableTimings writeTurntable(const Analysis& analysis, const TurntableOptions& options,
                                FigureRenderer& renderer, const std::filesystem::path& dir);

}  // namespace dk
