#include "app/commands/turntable_command.h"

#include <cstdio>
#include <iostream>
#include <memory>

#include "app/commands/analyze_command.h"
#include "app/files/analysis_files.h"
#include "app/files/output_files.h"

namespace dk {

int runTurntable(const TurntableCommandOptions& options) {
  // Every option is checked before the analysis starts, so bad usage writes nothing.
  validate(options.analysis);
  validate(options.turntable);
  const std::filesystem::path dir =
      options.out_dir.empty() ? defaultOutputDir(options.analysis.mesh_path) : options.out_dir;
  const Analysis analysis = analyze(options.analysis);
  FigureRenderer renderer;
  const TurntableTimings t = writeTurntable(analysis, options.turntable, renderer, dir);
  printWarnings(analysis);
  if (options.timings) {
    char line[256];
    std::snprintf(line, sizeof line,
                  "turntable: %d frames %dx%d: render %.0f ms, read-back %.0f ms, H.264 %.0f ms, "
                  "WebP %.0f ms (encoders beside the renderer); total %.0f ms wall",
                  t.frames, options.turntable.size, options.turntable.size, t.render_ms,
                  t.readback_ms, t.h264_ms, t.webp_ms, t.total_ms);
    std::cerr << line << "\n";
  }
  std::cout << (dir / "turntable.mp4").string() << "\n";
  return 0;
}

void addTurntableCommand(CommandLine& cli) {
  auto options = std::make_shared<TurntableCommandOptions>();
  TurntableOptions& t = options->turntable;
  CLI::App* command = cli.addCommand(
      "turntable",
      "Analyse a mesh and orbit the camera once around it: DIR/turntable.mp4 (H.264) and "
      "DIR/turntable.webp (animated WebP)",
      [options] { return runTurntable(*options); });
  addMeshArgument(cli, command, options->analysis.mesh_path)->required();
  addOutputFolder(command, options->out_dir);
  cli.option(command, "turntable.frames", "--frames", t.frames, "frames per orbit, 4..3600")
      ->capture_default_str();
  cli.option(command, "turntable.size", "--size", t.size,
             "frame width and height in pixels, even, 128..4096")
      ->capture_default_str();
  cli.option(command, "turntable.layers", "--layers", t.layers,
             "what to show, comma-separated: kernels, cc:J (J = 1..10), fit, grasp, safety "
             "(default: kernels,grasp)")
      ->delimiter(',');
  cli.option(command, "turntable.fps", "--fps", t.fps, "playback rate, 1..120")
      ->capture_default_str();
  cli.option(command, "turntable.elevation_degrees", "--elevation", t.elevation_degrees,
             "camera height above the horizon in degrees, -80..80")
      ->capture_default_str();
  cli.option(command, "turntable.up_axis", "--up", t.up_axis,
             "the object's up axis (the orbit's): x, y, z, -x, -y, -z")
      ->capture_default_str();
  cli.option(command, "turntable.webp_quality", "--webp-quality", t.webp_quality,
             "lossy WebP quality, 1..100")
      ->capture_default_str();
  command->add_flag("--quiet,-q", t.quiet, "no progress line on stderr (none when not a terminal)");
  command->add_flag("--timings", options->timings,
                    "print the time split on stderr: render, read-back, H.264, WebP");
  addAnalysisFlags(cli, command, options->analysis);
}

}  // namespace dk
