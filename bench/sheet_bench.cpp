// Figures for the sheet: one panel at 1024^2 against a bare mesh of the same size drawn the same
// way, PNG encoding of a panel, and the whole sheet (and the candidates) for the 70k-triangle
// Stanford bunny. The analysis is done once, outside the timed loops, and reported on its own.
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>

#include "app/figures/figure_sheet.h"
#include "app/figures/object_display.h"
#include "app/figures/panel.h"
#include "app/figures/sheet_panels.h"
#include "app/figures/view_axes.h"
#include "app/pipeline/analysis.h"
#include "render/image/image_io.h"

namespace {

struct Bunny {
  dk::Analysis analysis;
  double analysis_ms = 0;
  dk::ObjectDisplay display;
  double display_ms = 0;
};

const Bunny& bunny() {
  static const std::unique_ptr<Bunny> b = [] {
    auto out = std::make_unique<Bunny>();
    dk::AnalysisOptions options;
    options.mesh_path = std::string(DKGRASP_TEST_DATA) + "/stanford_bunny_open.obj";
    auto start = std::chrono::steady_clock::now();
    out->analysis = dk::analyze(options);
    out->analysis_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    start = std::chrono::steady_clock::now();
    out->display = dk::prepareObjectDisplay(out->analysis, dk::viewAxesFor("y", "figures.up_axis"));
    out->display_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return out;
  }();
  return *b;
}

dk::FigureRenderer& figureRenderer() {
  static dk::FigureRenderer renderer;
  return renderer;
}

dk::FigureOptions bunnyOptions(int candidates) {
  dk::FigureOptions options;
  options.axes = dk::viewAxesFor("y", "figures.up_axis");
  options.candidates = candidates;
  return options;
}

// The analysis itself, once: the figure the sheet's time is quoted without.
void BM_AnalysisBunny(benchmark::State& state) {
  const Bunny& b = bunny();
  for (auto _ : state) state.SetIterationTime(b.analysis_ms / 1000.0);
  state.counters["triangles"] = b.analysis.mesh_input.triangleCount();
  state.counters["display_ms"] = b.display_ms;
}
BENCHMARK(BM_AnalysisBunny)->UseManualTime()->Iterations(1)->Unit(benchmark::kMillisecond);

// Preparing the object for display: subdivision, crease split, TR's values carried over.
void BM_PrepareDisplayBunny(benchmark::State& state) {
  const Bunny& b = bunny();
  for (auto _ : state) {
    dk::ObjectDisplay d =
        dk::prepareObjectDisplay(b.analysis, dk::viewAxesFor("y", "figures.up_axis"));
    benchmark::DoNotOptimize(d.face_node.data());
  }
  state.counters["display_triangles"] = static_cast<double>(b.display.mesh.triangles.rows());
}
BENCHMARK(BM_PrepareDisplayBunny)->Unit(benchmark::kMillisecond);

// One panel (cone curvature: scene built, rendered, colour bar, notes, title) at 1024^2.
void BM_PanelConeCurvature1024(benchmark::State& state) {
  const Bunny& b = bunny();
  dk::FigureRenderer& renderer = figureRenderer();
  renderer.renderPanel(dk::coneCurvaturePanel(b.analysis, b.display, 2), 1024);  // warm-up
  for (auto _ : state) {
    cv::Mat image = renderer.renderPanel(dk::coneCurvaturePanel(b.analysis, b.display, 2), 1024);
    benchmark::DoNotOptimize(image.data);
  }
}
BENCHMARK(BM_PanelConeCurvature1024)->Unit(benchmark::kMillisecond);

// The same mesh bare (one colour, no glyph, no text), same camera, the full 1024^2 image.
void BM_BareMesh1024(benchmark::State& state) {
  const Bunny& b = bunny();
  dk::FigureRenderer& renderer = figureRenderer();
  const dk::Panel panel = dk::coneCurvaturePanel(b.analysis, b.display, 2);
  dk::PanelView view;
  view.scene.meshes.push_back(b.display.mesh);
  view.camera = panel.views.front().camera;
  view.fit_points = b.display.fit_points;
  renderer.renderView(view, 1024, 1024);  // warm-up
  for (auto _ : state) {
    cv::Mat image = renderer.renderView(view, 1024, 1024);
    benchmark::DoNotOptimize(image.data);
  }
  state.counters["triangles"] = static_cast<double>(b.display.mesh.triangles.rows());
}
BENCHMARK(BM_BareMesh1024)->Unit(benchmark::kMillisecond);

void BM_PngEncodePanel1024(benchmark::State& state) {
  const Bunny& b = bunny();
  const cv::Mat image =
      figureRenderer().renderPanel(dk::coneCurvaturePanel(b.analysis, b.display, 2), 1024);
  size_t bytes = 0;
  for (auto _ : state) {
    const std::vector<unsigned char> png = dk::render::encodePng(image);
    bytes = png.size();
    benchmark::DoNotOptimize(png.data());
  }
  state.counters["KiB"] = static_cast<double>(bytes) / 1024.0;
}
BENCHMARK(BM_PngEncodePanel1024)->Unit(benchmark::kMillisecond);

// Everything `sheet` does after the analysis, without the candidates: display, twelve panels
// at 1024^2, the 4096-wide sheet, the 1920-wide overview, and the PNG bytes of all of them
// (files not written).
void BM_SheetBunny(benchmark::State& state) {
  const Bunny& b = bunny();
  dk::FigureRenderer& renderer = figureRenderer();
  double display = 0, panels = 0, sheet = 0, overview = 0, encode = 0;
  for (auto _ : state) {
    const dk::SheetImages images = dk::renderSheet(b.analysis, bunnyOptions(0), renderer);
    const auto start = std::chrono::steady_clock::now();
    const std::vector<dk::EncodedFile> files = dk::encodeSheet(images);
    encode +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    display += images.display_ms;
    panels += images.panels_ms;
    sheet += images.sheet_ms;
    overview += images.overview_ms;
    benchmark::DoNotOptimize(files.data());
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["display_ms"] = display / n;
  state.counters["panels_ms"] = panels / n;
  state.counters["compose_ms"] = sheet / n;
  state.counters["overview_ms"] = overview / n;
  state.counters["encode_ms"] = encode / n;
  state.counters["analysis_ms"] = b.analysis_ms;
  const dk::SheetImages images = dk::renderSheet(b.analysis, bunnyOptions(0), renderer);
  for (size_t i = 0; i < images.panel_names.size(); ++i)
    state.counters[images.panel_names[i].substr(0, 2)] = images.panel_ms[i];
}
BENCHMARK(BM_SheetBunny)->Iterations(3)->Unit(benchmark::kMillisecond);

// The ten candidate images at 1024^2, encoded.
void BM_CandidatesBunny10(benchmark::State& state) {
  const Bunny& b = bunny();
  dk::FigureRenderer& renderer = figureRenderer();
  for (auto _ : state) {
    for (int rank = 1; rank <= 10 && rank <= static_cast<int>(b.analysis.grasps.search.top.size());
         ++rank) {
      const cv::Mat image =
          renderer.renderPanel(dk::candidatePanel(b.analysis, b.display, rank), 1024);
      const std::vector<unsigned char> png = dk::render::encodePng(image);
      benchmark::DoNotOptimize(png.data());
    }
  }
}
BENCHMARK(BM_CandidatesBunny10)->Iterations(3)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
