// Putting images together: a title bar over a panel, panels in a grid under a header, and
// tables of text.
#pragma once

#include <opencv2/core/mat.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "render/image/text.h"
#include "render/scene/scene.h"

namespace dk::render {

/// Looks of a panel's title bar.
struct TitleBarOptions {
  double text_size_px = 0.0;            ///< 0 scales with the panel: 4% of its width, >= 12 px
  FontFace face = FontFace::kBold;      ///< typeface
  Rgb text_color{0.1f, 0.1f, 0.1f};     ///< RGB in [0, 1]
  Rgb background{0.92f, 0.92f, 0.92f};  ///< bar colour, RGB in [0, 1]
  HAlign align = HAlign::kCenter;       ///< where the title sits on the bar
};

/// A copy of `panel` (8-bit, 1, 3 or 4 channels) with a bar holding `title` on top; the result
/// is CV_8UC3, as wide as the panel. Throws std::invalid_argument for an empty panel.
cv::Mat addTitleBar(const cv::Mat& panel, std::string_view title, TextRenderer& text,
                    const TitleBarOptions& options = {});

/// Layout of a sheet of panels.
struct SheetOptions {
  int columns = 0;                       ///< panels per row; 0 picks ceil(sqrt(count))
  std::string title;                     ///< first header line, bold; empty for none
  std::vector<std::string> header_lines;  ///< further header lines, regular weight
  int gap_px = 12;                        ///< space between cells
  int margin_px = 24;                     ///< space around everything
  double title_size_px = 0.0;        ///< 0 scales with the sheet: 2.5% of the grid width, >= 16 px
  double header_size_px = 0.0;       ///< 0 picks 60% of the title size, >= 12 px
  Rgb background{1.0f, 1.0f, 1.0f};  ///< RGB in [0, 1]
  Rgb text_color{0.1f, 0.1f, 0.1f};  ///< RGB in [0, 1]
};

/// Panels (8-bit, 1, 3 or 4 channels, any sizes) in a row-major grid of equal cells, each centred
/// in its cell, under a left-aligned header block. CV_8UC3. Throws std::invalid_argument for no
/// panels or an empty one.
cv::Mat composeSheet(const std::vector<cv::Mat>& panels, TextRenderer& text,
                     const SheetOptions& options = {});

/// Rows of text cells under a header row.
struct Table {
  std::vector<std::string> header;             ///< column titles
  std::vector<std::vector<std::string>> rows;  ///< cells; short rows are padded with blanks
  std::vector<HAlign> align;                   ///< per column; missing entries are kLeft
};

/// Looks of a rendered table.
struct TableOptions {
  double text_size_px = 16.0;  ///< body text size
  double padding_px = 0.0;     ///< space inside a cell around its text; 0 picks 45% of the size
  FontFace header_face = FontFace::kBold;     ///< header typeface
  FontFace body_face = FontFace::kRegular;    ///< body typeface (kMono lines digits up)
  Rgb text_color{0.1f, 0.1f, 0.1f};           ///< RGB in [0, 1]
  Rgb background{1.0f, 1.0f, 1.0f};           ///< RGB in [0, 1]
  Rgb header_background{0.88f, 0.88f, 0.88f};  ///< RGB in [0, 1]
  Rgb stripe{0.955f, 0.955f, 0.955f};         ///< every other body row, RGB in [0, 1]
  Rgb rule{0.55f, 0.55f, 0.55f};              ///< line under the header, RGB in [0, 1]
};

/// The table as a CV_8UC3 image just large enough for its text. Throws std::invalid_argument if
/// it has neither header nor rows.
cv::Mat renderTable(const Table& table, TextRenderer& text, const TableOptions& options = {});

/// `image` as CV_8UC3 BGR (grey replicated, alpha dropped); throws std::invalid_argument for
/// anything that is not 8-bit with 1, 3 or 4 channels.
cv::Mat toBgr(const cv::Mat& image);

}  // namespace dk::render
