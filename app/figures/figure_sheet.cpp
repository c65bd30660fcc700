#include "app/figures/figure_sheet.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <opencv2/imgproc.hpp>
#include <regex>
#include <set>

#include "app/figures/figure_cameras.h"
#include "app/figures/figure_text.h"
#include "app/figures/fit_truth.h"
#include "app/figures/object_display.h"
#include "app/figures/overview_sheet.h"
#include "app/figures/sheet_panels.h"
#include "app/files/output_files.h"
#include "core/util/errors.h"
#include "render/image/color_bar.h"
#include "render/image/figure_layout.h"
#include "render/image/image_io.h"

namespace dk {

namespace {

using Clock = std::chrono::steady_clock;
using render::Rgb;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

cv::Scalar bgr(const Rgb& c) {
  auto byte = [](float v) { return std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f); };
  return cv::Scalar(byte(c[2]), byte(c[1]), byte(c[0]));
}

const Rgb kText(0.1f, 0.1f, 0.1f);
const Rgb kWarningText(0.75f, 0.3f, 0.0f);

// Splits `text` at spaces into lines no wider than `width` pixels (a word longer than that
// gets a line of its own).
std::vector<std::string> wrap(render::TextRenderer& text, const std::string& line,
                              const render::TextStyle& style, int width) {
  std::vector<std::string> lines;
  std::string current;
  size_t start = 0;
  while (start <= line.size()) {
    size_t end = line.find(' ', start);
    if (end == std::string::npos) end = line.size();
    const std::string word = line.substr(start, end - start);
    const std::string candidate = current.empty() ? word : current + " " + word;
    if (!current.empty() && text.measure(candidate, style).width > width) {
      lines.push_back(current);
      current = word;
    } else {
      current = candidate;
    }
    start = end + 1;
  }
  if (!current.empty() || lines.empty()) lines.push_back(current);
  return lines;
}

// Text on a light box, centred on `anchor`, unless the box would overlap one in `placed`.
void drawLabel(cv::Mat& image, render::TextRenderer& text, const std::string& label,
               const cv::Point2d& anchor, const Rgb& color, double size,
               std::vector<cv::Rect>& placed) {
  render::TextStyle style;
  style.size_px = size;
  style.color = color;
  style.h_align = render::HAlign::kCenter;
  style.v_align = render::VAlign::kMiddle;
  const render::TextExtent extent = text.measure(label, style);
  const int pad = static_cast<int>(std::lround(0.25 * size));
  const cv::Rect box(static_cast<int>(std::lround(anchor.x - 0.5 * extent.width)) - pad,
                     static_cast<int>(std::lround(anchor.y - 0.5 * extent.height())) - pad,
                     extent.width + 2 * pad, extent.height() + 2 * pad);
  for (const cv::Rect& other : placed)
    if ((box & other).area() > 0) return;
  placed.push_back(box);
  cv::rectangle(image, box, cv::Scalar(250, 250, 250), cv::FILLED);
  cv::rectangle(image, box, cv::Scalar(170, 170, 170), 1);
  text.draw(image, label, anchor, style);
}

// A panel's table in `area` of `canvas`: as large as the area allows, up to twice the notes'
// size `text_px`, a third of the way down.
void drawTable(cv::Mat& canvas, const render::Table& source, const cv::Rect& area, double text_px,
               int pad, render::TextRenderer& text) {
  render::TableOptions table_options;
  table_options.text_size_px = text_px;
  table_options.body_face = render::FontFace::kMono;
  cv::Mat table = render::renderTable(source, text, table_options);
  const double fit =
      std::min({2.0, 0.94 * area.width / table.cols, 0.8 * area.height / table.rows});
  if (std::abs(fit - 1.0) > 0.02) {
    table_options.text_size_px = std::max(6.0, std::floor(text_px * fit));
    table = render::renderTable(source, text, table_options);
    if (table.cols > area.width - 2 * pad || table.rows > area.height - 2 * pad) {
      const double shrink =
          std::min((area.width - 2.0 * pad) / table.cols, (area.height - 2.0 * pad) / table.rows);
      cv::resize(table, table, cv::Size(), shrink, shrink, cv::INTER_AREA);
    }
  }
  const int x = area.x + (area.width - table.cols) / 2;
  const int y = area.y + std::max(pad, (area.height - table.rows) / 3);
  table.copyTo(canvas(cv::Rect(x, y, table.cols, table.rows)));
}

}  // namespace

void validate(const FigureOptions& o) {
  if (o.panel_size < 128 || o.panel_size > 8192)
    throw OptionError("figures.panel_size",
                      "must be in [128, 8192] pixels, got " + std::to_string(o.panel_size));
  if (o.candidates < 0 || o.candidates > 999)
    throw OptionError("figures.candidates",
                      "must be in [0, 999], got " + std::to_string(o.candidates));
  if (o.max_sheet_width < 512)
    throw OptionError("figures.max_sheet_width", "must be at least 512 pixels");
}

FigureRenderer::FigureRenderer()
    : context_(std::make_unique<render::GlContext>(render::GlContext::create())),
      renderer_(std::make_unique<render::Renderer>(*context_)),
      text_(std::make_unique<render::TextRenderer>()) {}

FigureRenderer::FigureRenderer(FigureRenderer&&) noexcept = default;
// Member-wise assignment would destroy the old context before the old renderer that uses it.
FigureRenderer& FigureRenderer::operator=(FigureRenderer&& other) noexcept {
  if (this != &other) {
    renderer_.reset();
    context_ = std::move(other.context_);
    renderer_ = std::move(other.renderer_);
    text_ = std::move(other.text_);
  }
  return *this;
}

FigureRenderer::~FigureRenderer() = default;  // members die in reverse: renderer before context

render::TextRenderer& FigureRenderer::text() { return *text_; }

const render::RenderTimings& FigureRenderer::lastRenderTimings() const {
  return renderer_->lastTimings();
}

std::string FigureRenderer::description() const { return context_->description(); }

cv::Mat FigureRenderer::renderView(const PanelView& view, int w, int h, double text_px) {
  render::TextRenderer& text = *text_;
  if (!(text_px > 0)) text_px = std::max(10.0, std::round(std::min(w, h) / 50.0));
  const int pad = std::max(4, static_cast<int>(std::lround(0.7 * text_px)));
  render::TextStyle style;
  style.size_px = text_px;
  style.v_align = render::VAlign::kTop;
  const render::Camera camera = fitCamera(view.camera, view.fit_points, w, h);
  cv::Mat image = renderer_->render(view.scene, camera, w, h);
  for (const SceneMarker& m : view.markers) {
    const int marker = std::max(3, static_cast<int>(std::lround(0.011 * m.scale * std::min(w, h))));
    const render::ScreenPoint s = camera.project(m.p_unit, w, h);
    if (s.depth <= 0) continue;
    // Fixed-point centre (4 fractional bits) so that the disc sits where the point falls.
    const cv::Point centre(static_cast<int>(std::lround(16 * s.pixel.x())),
                           static_cast<int>(std::lround(16 * s.pixel.y())));
    cv::circle(image, centre, 16 * (marker + 1), cv::Scalar(40, 40, 40), cv::FILLED, cv::LINE_AA,
               4);
    cv::circle(image, centre, 16 * marker, bgr(m.color), cv::FILLED, cv::LINE_AA, 4);
  }
  std::vector<cv::Rect> placed;  // a label that would overlap an earlier one is left out
  for (const SceneLabel& label : view.labels) {
    const render::ScreenPoint s = camera.project(label.p_unit, w, h);
    if (s.depth <= 0) continue;
    drawLabel(image, text, label.text, cv::Point2d(s.pixel.x(), s.pixel.y()), label.color,
              0.9 * text_px, placed);
  }
  if (!view.caption.empty()) {
    render::TextStyle caption = style;
    caption.size_px = 0.9 * text_px;
    caption.color = Rgb(0.3f, 0.3f, 0.3f);
    const int margin = pad / 3;
    // A caption wider than its view breaks into lines, and only a word wider than the view
    // is set smaller: nothing is cut off.
    const int room = w - pad - 2 * margin;
    std::string lines;
    for (const std::string& line : wrap(text, view.caption, caption, room))
      lines += (lines.empty() ? "" : "\n") + line;
    render::TextExtent extent = text.measure(lines, caption);
    if (extent.width > room && room > 0) {
      caption.size_px *= static_cast<double>(room) / extent.width;
      extent = text.measure(lines, caption);
    }
    cv::Mat box = image(cv::Rect(0, 0, std::min(w, extent.width + pad + 2 * margin),
                                 std::min(h, extent.height() + pad + 2 * margin)));
    cv::addWeighted(box, 0.25, cv::Mat(box.size(), box.type(), cv::Scalar(255, 255, 255)), 0.75,
                    0.0, box);
    text.draw(image, lines, cv::Point2d(pad / 2 + margin, pad / 2 + margin), caption);
  }
  return image;
}

cv::Mat FigureRenderer::renderPanel(const Panel& panel, int size, double text_px) {
  render::TextRenderer& text = *text_;
  cv::Mat canvas(size, size, CV_8UC3, cv::Scalar(255, 255, 255));
  if (!(text_px > 0)) text_px = std::max(10.0, std::round(size / 50.0));
  const int pad = std::max(4, static_cast<int>(std::lround(0.014 * size)));
  render::TextStyle style;
  style.size_px = text_px;
  style.color = kText;
  style.v_align = render::VAlign::kTop;
  const int line_height = text.measure("Ag", style).line_advance;

  // The block under the views: legend swatches flowing in rows, then notes and warnings.
  struct Placed {
    const LegendEntry* entry;
    int x, row;
  };
  std::vector<Placed> legend;
  int rows = 0;
  {
    int x = pad;
    const int swatch = static_cast<int>(text_px);
    for (const LegendEntry& e : panel.legend) {
      const int w = swatch + pad / 2 + text.measure(e.text, style).width + 2 * pad;
      if (x > pad && x + w > size - pad) {
        x = pad;
        ++rows;
      }
      legend.push_back({&e, x, rows});
      x += w;
    }
    if (!legend.empty()) ++rows;
  }
  std::vector<std::pair<std::string, Rgb>> lines;
  for (const std::string& note : panel.notes)
    for (const std::string& l : wrap(text, note, style, size - 2 * pad))
      lines.push_back({l, kText});
  for (const std::string& warning : panel.warnings)
    for (const std::string& l : wrap(text, warning, style, size - 2 * pad))
      lines.push_back({l, kWarningText});
  // Views keep one frame in every panel (one camera per object, fitted to the same image
  // size): the colour bar's column stays free whether or not the panel has a bar, and the notes
  // get kNotesShare of the panel, no more and no less, so that 01's and 02's objects coincide
  // at every type size (the overview's large type made 02's notes push its view up). The column
  // has room for tick labels such as "0.100 (1.6 sp)" when the type is large for the panel.
  constexpr double kNotesShare = 0.28;
  const bool views = !panel.table && !panel.views.empty();
  const double notes_share = views ? kNotesShare : 0.38;
  const int max_lines =
      std::max(1, static_cast<int>((notes_share * size - 2 * pad) / line_height) - rows);
  if (static_cast<int>(lines.size()) > max_lines) {
    const size_t dropped = lines.size() - static_cast<size_t>(max_lines - 1);
    lines.resize(static_cast<size_t>(max_lines - 1));
    lines.push_back({"\u2026 and " + std::to_string(dropped) + " more lines", kText});
  }
  const int block = (rows + static_cast<int>(lines.size())) * line_height;
  const int bottom = block > 0 ? block + 2 * pad : 0;

  const int bar_width = panel.color_bar || views
                            ? static_cast<int>(std::lround(std::max(0.15 * size, 8.0 * text_px)))
                            : 0;
  const int reserved =
      views ? std::max(bottom, static_cast<int>(std::lround(kNotesShare * size))) : bottom;
  const cv::Rect area(0, 0, size - bar_width, size - reserved);

  if (panel.table) {
    drawTable(canvas, *panel.table, area, text_px, pad, text);
  } else if (!panel.views.empty()) {
    const int count = static_cast<int>(panel.views.size());
    for (int i = 0; i < count; ++i) {
      const int x0 = area.x + i * area.width / count;
      const int x1 = area.x + (i + 1) * area.width / count;
      const int w = std::max(16, x1 - x0), h = std::max(16, area.height);
      const PanelView& view = panel.views[static_cast<size_t>(i)];
      const cv::Mat image = renderView(view, w, h, text_px);
      image.copyTo(canvas(cv::Rect(x0, area.y, w, h)));
      if (i > 0)
        cv::line(canvas, {x0, area.y + pad}, {x0, area.y + h - pad}, cv::Scalar(215, 215, 215), 1);
    }
  }

  if (panel.color_bar) {
    render::ColorBarOptions bar = *panel.color_bar;
    bar.text_size_px = 0.85 * text_px;
    const int top = area.y + 3 * pad;
    const cv::Rect region(size - bar_width, top, bar_width - pad,
                          std::max(32, area.height - top - 3 * pad));
    render::drawColorBar(canvas, region, bar, text);
  }

  int y = area.y + area.height + pad;
  if (bottom > 0)
    cv::line(canvas, {pad, y - pad / 2}, {size - pad, y - pad / 2}, cv::Scalar(225, 225, 225), 1);
  for (const Placed& p : legend) {
    const int swatch = static_cast<int>(text_px);
    const int top = y + p.row * line_height + (line_height - swatch) / 2;
    cv::rectangle(canvas, cv::Rect(p.x, top, swatch, swatch), bgr(p.entry->color), cv::FILLED);
    cv::rectangle(canvas, cv::Rect(p.x, top, swatch, swatch), cv::Scalar(120, 120, 120), 1);
    text.draw(canvas, p.entry->text, cv::Point2d(p.x + swatch + pad / 2, y + p.row * line_height),
              style);
  }
  y += rows * line_height;
  for (const auto& [line, color] : lines) {
    render::TextStyle s = style;
    s.color = color;
    text.draw(canvas, line, cv::Point2d(pad, y), s);
    y += line_height;
  }

  render::TitleBarOptions title;
  title.text_size_px = std::max({12.0, std::round(size / 34.0), 1.2 * text_px});
  return render::addTitleBar(canvas, panel.title, text, title);
}

std::vector<std::string> sheetHeader(const Analysis& a, bool timings, const ObjectDisplay* d) {
  const FitQuality& q = a.model.fit.quality;
  const FitTruth truth = fitTruth(a, d);
  // The two distances that can be large: nodes off the surface (bridges) and surface off the
  // model (truncated parts, as 02-model paints them). The mean node distance is about 0: nodes
  // are projected onto S.
  char fit[200];
  std::snprintf(fit, sizeof fit,
                "fit: nodes \u2264 %.3g from the surface, surface \u2264 %.3g from the model "
                "(unit; %.3g input units)",
                q.max_distance, truth.truncation_unit,
                a.normalization.lengthToInput(std::max(q.max_distance, truth.truncation_unit)));
  std::vector<std::string> lines;
  std::string counts = std::to_string(a.mesh_input.vertexCount()) + " vertices \u00b7 " +
                       std::to_string(a.mesh_input.triangleCount()) + " triangles \u00b7 level " +
                       std::to_string(a.model.sphere.level) + " \u00b7 " +
                       std::to_string(a.model.nodeCount()) + " nodes \u00b7 " + fit + " \u00b7 " +
                       std::to_string(a.grasps.snr.kernels.size()) + " kernels";
  lines.push_back(counts);
  lines.push_back("fit: " + fitTruthText(truth));
  std::string best =
      a.grasps.search.top.empty()
          ? std::string("no grasp")
          : "best F = " + std::to_string(a.grasps.search.top.front().quality.quality).substr(0, 6) +
                " of " + std::to_string(a.grasps.search.top.size()) + " ranked";
  best += " \u00b7 " + std::to_string(a.warnings.size()) +
          (a.warnings.size() == 1 ? " warning" : " warnings");
  if (timings) {
    const auto total = a.timings_ms.find("total");
    char time[64];
    std::snprintf(time, sizeof time, " \u00b7 analysis %.2f s",
                  total != a.timings_ms.end() ? total->second / 1000.0 : 0.0);
    best += time;
  }
  lines.push_back(best);
  return lines;
}

cv::Mat composePanelSheet(const Analysis& a, const std::vector<cv::Mat>& panels,
                          const FigureOptions& options, render::TextRenderer& text,
                          const ObjectDisplay* display) {
  constexpr int kColumns = 4;
  render::SheetOptions layout;
  layout.columns = kColumns;
  layout.title = "dkgrasp \u00b7 " + fileName(a.mesh_path);
  layout.header_lines = sheetHeader(a, options.timings, display);
  int widest = 0;
  for (const cv::Mat& p : panels) widest = std::max(widest, p.cols);
  const int grid_limit =
      options.max_sheet_width - 2 * layout.margin_px - (kColumns - 1) * layout.gap_px;
  const int cell = std::min(widest, grid_limit / kColumns);
  std::vector<cv::Mat> cells;
  for (const cv::Mat& p : panels) {
    if (p.cols <= cell) {
      cells.push_back(p);
    } else {
      cv::Mat small;
      const int height = static_cast<int>(std::lround(static_cast<double>(p.rows) * cell / p.cols));
      // Area averaging where it matters; for a shrink by a few percent bilinear is as good
      // and several times faster.
      cv::resize(p, small, cv::Size(cell, height), 0, 0,
                 cell < p.cols / 2 ? cv::INTER_AREA : cv::INTER_LINEAR);
      cells.push_back(small);
    }
  }
  const int grid_width = kColumns * cell + (kColumns - 1) * layout.gap_px;
  layout.title_size_px = std::max(16.0, std::round(0.016 * grid_width));
  layout.header_size_px = std::max(12.0, std::round(0.65 * layout.title_size_px));
  return render::composeSheet(cells, text, layout);
}

SheetImages renderSheet(const Analysis& a, const FigureOptions& options, FigureRenderer& renderer) {
  validate(options);
  SheetImages images;
  auto start = Clock::now();
  const ObjectDisplay display = prepareObjectDisplay(a, options.axes);
  images.display_ms = msSince(start);

  start = Clock::now();
  // One panel at a time, so that only one scene is alive; the overview's are drawn a second
  // time at its size while their scene is at hand.
  const OverviewLayout overview;
  std::vector<cv::Mat> overview_panels;
  double overview_ms = 0;
  for (const std::function<Panel()>& build : sheetPanelBuilders(a, display)) {
    const auto panel_start = Clock::now();
    const Panel panel = build();
    images.panel_names.push_back(panel.name);
    images.panels.push_back(renderer.renderPanel(panel, options.panel_size));
    images.panel_ms.push_back(msSince(panel_start));
    if (inOverview(panel.name)) {
      const auto overview_start = Clock::now();
      overview_panels.push_back(
          renderer.renderPanel(panel, overviewCellSize(overview), overview.text_px));
      overview_ms += msSince(overview_start);
    }
  }
  images.panels_ms = msSince(start) - overview_ms;

  start = Clock::now();
  images.overview =
      composeOverview(a, overview_panels, options, renderer.text(), overview, &display);
  images.overview_ms = overview_ms + msSince(start);

  start = Clock::now();
  images.sheet = composePanelSheet(a, images.panels, options, renderer.text(), &display);
  images.sheet_ms = msSince(start);

  start = Clock::now();
  const int count = std::min(options.candidates, static_cast<int>(a.grasps.search.top.size()));
  for (int rank = 1; rank <= count; ++rank)
    images.candidates.push_back(
        renderer.renderPanel(candidatePanel(a, display, rank), options.panel_size));
  images.candidates_ms = msSince(start);
  return images;
}

std::vector<EncodedFile> encodeSheet(const SheetImages& images) {
  std::vector<EncodedFile> files;
  std::vector<const cv::Mat*> sources;
  for (size_t i = 0; i < images.panels.size(); ++i) {
    files.push_back({std::filesystem::path("panels") / (images.panel_names[i] + ".png"), {}});
    sources.push_back(&images.panels[i]);
  }
  for (size_t i = 0; i < images.candidates.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "rank-%02d.png", static_cast<int>(i) + 1);
    files.push_back({std::filesystem::path("candidates") / name, {}});
    sources.push_back(&images.candidates[i]);
  }
  if (!images.overview.empty()) {
    files.push_back({"overview.png", {}});
    sources.push_back(&images.overview);
  }
  files.push_back({"sheet.png", {}});
  sources.push_back(&images.sheet);
  // Encoding is independent per image (and the GL threads are idle now): in parallel, the
  // large sheet first so that the small ones fill in around it.
  std::vector<std::string> errors(files.size());
  const int count = static_cast<int>(files.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (int k = 0; k < count; ++k) {
    const size_t i = static_cast<size_t>(count - 1 - k);
    try {
      files[i].bytes = render::encodePng(*sources[i]);
    } catch (const std::exception& e) {
      errors[i] = files[i].relative.string() + ": " + e.what();
    }
  }
  for (const std::string& e : errors)
    if (!e.empty()) throw std::runtime_error(e);
  return files;
}

void writeSheetFiles(const std::vector<EncodedFile>& files, const std::filesystem::path& dir) {
  ensureDirectory(dir);
  std::set<std::filesystem::path> written;
  // sheet.png last: a reader who finds it finds everything.
  std::vector<const EncodedFile*> order;
  for (const EncodedFile& f : files) order.push_back(&f);
  std::stable_partition(order.begin(), order.end(),
                        [](const EncodedFile* f) { return f->relative != "sheet.png"; });
  for (const EncodedFile* f : order) {
    const std::filesystem::path path = dir / f->relative;
    ensureDirectory(path.parent_path());
    writeFileAtomically(
        path, std::string_view(reinterpret_cast<const char*>(f->bytes.data()), f->bytes.size()));
    written.insert(f->relative);
  }
  // Candidates of an earlier run with a larger K would otherwise pass for this run's.
  const std::filesystem::path candidates = dir / "candidates";
  std::error_code error;
  if (!std::filesystem::is_directory(candidates, error)) return;
  const std::regex rank_file("rank-[0-9]+\\.png");
  std::vector<std::filesystem::path> stale;
  for (const auto& entry : std::filesystem::directory_iterator(candidates, error)) {
    const std::string name = entry.path().filename().string();
    if (std::regex_match(name, rank_file) &&
        !written.count(std::filesystem::path("candidates") / name))
      stale.push_back(entry.path());
  }
  for (const auto& path : stale) std::filesystem::remove(path, error);
}

}  // namespace dk
