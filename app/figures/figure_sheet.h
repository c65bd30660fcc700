// Panels, the sheet and the grasp candidates as images, drawn with one GL context, renderer and
// text renderer for them all; then encoded and written.
#pragma once

#include <filesystem>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "app/figures/object_display.h"
#include "app/figures/panel.h"
#include "app/figures/view_axes.h"
#include "app/pipeline/analysis.h"
#include "render/gl/gl_context.h"
#include "render/gl/renderer.h"
#include "render/image/text.h"

namespace dk {

/// How the figures are drawn. Validated by validate() before any work.
struct FigureOptions {
  int panel_size = 1024;       ///< pixels: every panel draws on panel_size x panel_size (+ title)
  int candidates = 10;         ///< candidate images for the top K grasps (fewer if fewer exist)
  ViewAxes axes;               ///< the object's up and front for the named views
  bool timings = true;         ///< times in the sheet header; off makes sheet.png reproducible
  int max_sheet_width = 4096;  ///< panels are downscaled in the sheet to keep it this narrow
};

/// Throws OptionError naming the first option out of range.
void validate(const FigureOptions& options);

/// What an object's sheet is made from (`sheet`, `run`, `report`, `batch`).
struct SheetOptions {
  AnalysisOptions analysis;   ///< the pipeline's options
  FigureOptions figures;      ///< panel size, candidates, timings in the header
  std::string up_axis = "z";  ///< the object's up axis for the views: x, y, z, -x, -y, -z
  bool per_node = false;      ///< add per-node arrays to analysis.json
};

/// Draws panels. Owns the GL context, the renderer and the fonts, made once and reused for
/// every panel and candidate. Not thread-safe; move-only.
class FigureRenderer {
 public:
  /// Creates the context (render::Backend::kAuto), the renderer and the text renderer. Throws
  /// std::runtime_error when no GL context can be made or a font is missing.
  FigureRenderer();
  FigureRenderer(FigureRenderer&&) noexcept;
  FigureRenderer& operator=(FigureRenderer&&) noexcept;
  ~FigureRenderer();

  /// One view as its panel shows it: the scene (camera fitted), markers, labels and caption;
  /// width x height, BGR. `text_px` 0 scales the text with the image.
  cv::Mat renderView(const PanelView& view, int width, int height, double text_px = 0);
  /// The whole panel: views (or its table), labels, colour bar, legend and notes on a
  /// size x size canvas under a title bar (so the image is `size` wide and a little taller).
  /// `text_px` is the notes' size; 0 scales it with the panel (size / 50, >= 10 px).
  cv::Mat renderPanel(const Panel& panel, int size, double text_px = 0);
  /// The text renderer, for composing sheets.
  render::TextRenderer& text();
  /// The phases of the last scene drawn (renderView, renderPanel's last view).
  const render::RenderTimings& lastRenderTimings() const;
  /// The GL context's one-line description.
  std::string description() const;

 private:
  std::unique_ptr<render::GlContext> context_;
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<render::TextRenderer> text_;
};

/// Every image of the sheet command, in memory.
struct SheetImages {
  std::vector<std::string> panel_names;  ///< "01-input", ... (file stems)
  std::vector<cv::Mat> panels;           ///< at full size
  cv::Mat sheet;                         ///< the panels, downscaled, under the header
  cv::Mat overview;                      ///< six panels at screen size (overview_sheet.h)
  std::vector<cv::Mat> candidates;       ///< ranks 1, 2, ...
  double display_ms = 0;                 ///< preparing the object for display
  std::vector<double> panel_ms;          ///< drawing each panel (building its scene included)
  double panels_ms = 0;                  ///< drawing the twelve panels
  double sheet_ms = 0;                   ///< composing the sheet
  double overview_ms = 0;                ///< drawing the overview's panels and composing it
  double candidates_ms = 0;              ///< drawing the candidates
};

/// The sheet's header: object, vertices, level, nodes, fit error, kernels, best F and (with
/// `timings`) the analysis time.
/// With `display`, the truncation is measured as 02-model paints it (fitTruth).
std::vector<std::string> sheetHeader(const Analysis& analysis, bool timings,
                                     const ObjectDisplay* display = nullptr);

/// Composes drawn panels into the sheet: four columns, panels downscaled (area averaging) so
/// that the sheet is at most options.max_sheet_width wide.
cv::Mat composePanelSheet(const Analysis& analysis, const std::vector<cv::Mat>& panels,
                          const FigureOptions& options, render::TextRenderer& text,
                          const ObjectDisplay* display = nullptr);

/// Draws the twelve panels, the sheet, the overview and the candidates of `analysis`.
SheetImages renderSheet(const Analysis& analysis, const FigureOptions& options,
                        FigureRenderer& renderer);

/// One output file: its path relative to the output folder and its bytes.
struct EncodedFile {
  std::filesystem::path relative;
  std::vector<unsigned char> bytes;
};

/// PNG bytes of every image: panels/NN-name.png, candidates/rank-NN.png, overview.png, then
/// sheet.png.
std::vector<EncodedFile> encodeSheet(const SheetImages& images);

/// Writes the files under `dir` (each atomically; sheet.png last, so that its presence means
/// all are there) and removes candidates/rank-NN.png files of an earlier run beyond this one's.
/// Throws OutputError naming a file that cannot be written.
void writeSheetFiles(const std::vector<EncodedFile>& files, const std::filesystem::path& dir);

}  // namespace dk
