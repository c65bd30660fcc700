// The turntable's budget (issue 5): 72 frames at 720^2 of the bundled mustard bottle, both
// encoders included, with the split writeTurntable measures (render, read-back, H.264, WebP:
// busy time of each stage; the encoders run beside the renderer, so they overlap) and the
// process's CPU time over the run, which a loaded machine inflates less than wall time. The
// analysis is done once, outside the timed loop.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cstdlib>
#include <filesystem>
#include <memory>

#include "app/figures/figure_sheet.h"
#include "app/figures/turntable.h"
#include "app/pipeline/analysis.h"

namespace {

const dk::Analysis& mustard() {
  static const std::unique_ptr<dk::Analysis> a = [] {
    dk::AnalysisOptions options;
    options.mesh_path = std::string(DKGRASP_SAMPLES) + "/ycb_006_mustard_bottle.obj";
    return std::make_unique<dk::Analysis>(dk::analyze(options));
  }();
  return *a;
}

dk::FigureRenderer& figureRenderer() {
  static dk::FigureRenderer renderer;
  return renderer;
}

double cpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
         1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

void BM_TurntableMustard(benchmark::State& state) {
  const dk::Analysis& analysis = mustard();
  dk::FigureRenderer& renderer = figureRenderer();
  dk::TurntableOptions options;
  options.frames = static_cast<int>(state.range(0));
  options.size = static_cast<int>(state.range(1));
  options.quiet = true;
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "dkgrasp_turntable_bench";
  dk::TurntableTimings sum;
  double cpu = 0;
  for (auto _ : state) {
    const double cpu_start = cpuSeconds();
    const dk::TurntableTimings t = dk::writeTurntable(analysis, options, renderer, dir);
    cpu += cpuSeconds() - cpu_start;
    state.SetIterationTime(t.total_ms / 1000.0);
    sum.render_ms += t.render_ms;
    sum.readback_ms += t.readback_ms;
    sum.h264_ms += t.h264_ms;
    sum.webp_ms += t.webp_ms;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["render_ms"] = sum.render_ms / n;
  state.counters["readback_ms"] = sum.readback_ms / n;
  state.counters["h264_ms"] = sum.h264_ms / n;
  state.counters["webp_ms"] = sum.webp_ms / n;
  state.counters["cpu_s"] = cpu / n;
  double load[1] = {0};
  if (getloadavg(load, 1) == 1) state.counters["load1"] = load[0];
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_TurntableMustard)
    ->Args({72, 720})
    ->UseManualTime()
    ->Iterations(1)
    ->Repetitions(3)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
