// Figures for the render layer: context start-up, a 1024x1024 render of a ~100k-triangle mesh
// with and without multisampling, the read-back, and PNG encoding at several zlib levels.
#include <benchmark/benchmark.h>
#include <time.h>

#include <cmath>
#include <opencv2/core.hpp>

#include "render/gl/gl_context.h"
#include "render/gl/renderer.h"
#include "render/image/image_io.h"
#include "render/scene/camera.h"
#include "render/scene/colormaps.h"
#include "render/scene/scene.h"

namespace {

using dk::render::Backend;

// CPU time of the whole process, llvmpipe's rasteriser threads included, milliseconds: on a
// shared machine it says what a render costs even when wall time says how busy the others are.
double processCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

// A bumpy torus, 224 x 224 quads = 100,352 triangles, coloured per vertex: a stand-in for a
// scanned object with a scalar field on it.
dk::render::Scene bumpyTorus() {
  constexpr int kRings = 224;
  constexpr int kSides = 224;
  constexpr double kPi = 3.14159265358979323846;
  dk::render::Mesh mesh;
  mesh.vertices.resize(kRings * kSides, 3);
  mesh.triangles.resize(2 * kRings * kSides, 3);
  Eigen::VectorXd field(kRings * kSides);
  for (int i = 0; i < kRings; ++i) {
    for (int j = 0; j < kSides; ++j) {
      const double u = 2.0 * kPi * i / kRings;
      const double v = 2.0 * kPi * j / kSides;
      const double bump = 0.04 * std::sin(7.0 * u) * std::cos(5.0 * v);
      const double r = 0.35 + bump;
      const int k = i * kSides + j;
      mesh.vertices.row(k) << (1.0 + r * std::cos(v)) * std::cos(u),
          (1.0 + r * std::cos(v)) * std::sin(u), r * std::sin(v);
      field[k] = bump;
      const int a = k;
      const int b = i * kSides + (j + 1) % kSides;
      const int c = ((i + 1) % kRings) * kSides + (j + 1) % kSides;
      const int d = ((i + 1) % kRings) * kSides + j;
      mesh.triangles.row(2 * k) << a, d, c;
      mesh.triangles.row(2 * k + 1) << a, c, b;
    }
  }
  mesh.vertex_colors =
      dk::render::mapScalars(dk::render::Colormap::kViridis, field, dk::render::rangeOf(field));
  dk::render::Scene scene;
  scene.meshes.push_back(std::move(mesh));
  return scene;
}

void BM_ContextCreate(benchmark::State& state) {
  const Backend backend = static_cast<Backend>(state.range(0));
  if (!dk::render::isBackendBuilt(backend)) {
    state.SkipWithError("backend not built");
    return;
  }
  for (auto _ : state) {
    dk::render::GlContext context = dk::render::GlContext::create(backend);
    benchmark::DoNotOptimize(&context);
  }
  state.SetLabel(std::string(dk::render::backendName(backend)));
}
BENCHMARK(BM_ContextCreate)
    ->Arg(static_cast<int>(Backend::kOsMesa))
    ->Arg(static_cast<int>(Backend::kEgl))
    ->Unit(benchmark::kMillisecond);

// range(0): samples per pixel; range(1): backend.
void BM_Render1024(benchmark::State& state) {
  const Backend backend = static_cast<Backend>(state.range(1));
  if (!dk::render::isBackendBuilt(backend)) {
    state.SkipWithError("backend not built");
    return;
  }
  dk::render::GlContext context = dk::render::GlContext::create(backend);
  dk::render::RendererOptions options;
  options.samples = static_cast<int>(state.range(0));
  dk::render::Renderer renderer(context, options);
  const dk::render::Scene scene = bumpyTorus();
  const dk::render::Camera camera = dk::render::Camera::framing(scene).orbit(10, 10);
  renderer.render(scene, camera, 1024, 1024);  // warm-up: shader variants, first allocation
  double prepare = 0.0;
  double draw = 0.0;
  double readback = 0.0;
  const double cpuStart = processCpuMs();
  for (auto _ : state) {
    cv::Mat image = renderer.render(scene, camera, 1024, 1024);
    benchmark::DoNotOptimize(image.data);
    prepare += renderer.lastTimings().prepare_ms;
    draw += renderer.lastTimings().draw_ms;
    readback += renderer.lastTimings().readback_ms;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["process_cpu_ms"] = (processCpuMs() - cpuStart) / n;
  state.counters["prepare_ms"] = prepare / n;
  state.counters["draw_ms"] = draw / n;
  state.counters["readback_ms"] = readback / n;
  state.counters["triangles"] = static_cast<double>(scene.meshes[0].triangles.rows());
  state.SetLabel(context.description());
}
BENCHMARK(BM_Render1024)
    ->Args({1, static_cast<int>(Backend::kOsMesa)})
    ->Args({4, static_cast<int>(Backend::kOsMesa)})
    ->Args({1, static_cast<int>(Backend::kEgl)})
    ->Args({4, static_cast<int>(Backend::kEgl)})
    ->Unit(benchmark::kMillisecond);

// glReadPixels of the resolved 1024x1024 image alone, timed inside the renderer.
void BM_ReadPixels1024(benchmark::State& state) {
  dk::render::GlContext context = dk::render::GlContext::create();
  dk::render::Renderer renderer(context);
  const dk::render::Scene scene = bumpyTorus();
  const dk::render::Camera camera = dk::render::Camera::framing(scene);
  for (auto _ : state) {
    cv::Mat image = renderer.render(scene, camera, 1024, 1024);
    benchmark::DoNotOptimize(image.data);
    state.SetIterationTime(renderer.lastTimings().readback_ms / 1000.0);
  }
}
BENCHMARK(BM_ReadPixels1024)->UseManualTime()->Unit(benchmark::kMillisecond);

// range(0): PngMode, on a rendered 1024x1024 figure.
void BM_EncodePng1024(benchmark::State& state) {
  static const cv::Mat image = [] {
    dk::render::GlContext context = dk::render::GlContext::create();
    dk::render::Renderer renderer(context);
    const dk::render::Scene scene = bumpyTorus();
    return renderer.render(scene, dk::render::Camera::framing(scene).orbit(10, 10), 1024, 1024);
  }();
  const auto mode = static_cast<dk::render::PngMode>(state.range(0));
  size_t bytes = 0;
  for (auto _ : state) {
    const std::vector<unsigned char> png = dk::render::encodePng(image, mode);
    bytes = png.size();
    benchmark::DoNotOptimize(png.data());
  }
  state.counters["kib"] = static_cast<double>(bytes) / 1024.0;
  state.SetLabel(mode == dk::render::PngMode::kFast ? "fast" : "compact");
}
BENCHMARK(BM_EncodePng1024)
    ->Arg(static_cast<int>(dk::render::PngMode::kFast))
    ->Arg(static_cast<int>(dk::render::PngMode::kCompact))
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
