#include "render/image/figure_layout.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "render/image/bgr_color.h"

namespace dk::render {

namespace {

int toPixels(double x) { return static_cast<int>(std::lround(x)); }

}  // namespace

cv::Mat toBgr(const cv::Mat& image) {
  if (image.empty() || image.depth() != CV_8U) {
    throw std::invalid_argument("layout: need a non-empty 8-bit image");
  }
  cv::Mat out;
  switch (image.channels()) {
    case 1:
      cv::cvtColor(image, out, cv::COLOR_GRAY2BGR);
      return out;
    case 3:
      return image;
    case 4:
      cv::cvtColor(image, out, cv::COLOR_BGRA2BGR);
      return out;
    default:
      throw std::invalid_argument("layout: need 1, 3 or 4 channels");
  }
}

cv::Mat addTitleBar(const cv::Mat& panel, std::string_view title, TextRenderer& text,
                    const TitleBarOptions& options) {
  const cv::Mat bgr = toBgr(panel);
  const double size = options.text_size_px > 0.0 ? options.text_size_px
                                                 : std::max(12.0, std::round(0.04 * bgr.cols));
  TextStyle style;
  style.size_px = size;
  style.face = options.face;
  style.color = options.text_color;
  style.h_align = options.align;
  style.v_align = VAlign::kMiddle;
  const TextExtent extent = text.measure(title, style);
  // The bar keeps the height of the full size, so that the panels of one sheet stay one size;
  // a title wider than its panel is set smaller in it rather than cut at both ends.
  const int bar_height = extent.height() + toPixels(0.6 * size);
  const double room = bgr.cols - size;
  if (extent.width > room && extent.width > 0) style.size_px = size * room / extent.width;
  cv::Mat out(bgr.rows + bar_height, bgr.cols, CV_8UC3, bgrScalar(options.background));
  bgr.copyTo(out(cv::Rect(0, bar_height, bgr.cols, bgr.rows)));
  const double pad = 0.5 * size;
  const double x = options.align == HAlign::kLeft    ? pad
                   : options.align == HAlign::kRight ? bgr.cols - pad
                                                     : 0.5 * bgr.cols;
  text.draw(out, title, cv::Point2d(x, 0.5 * bar_height), style);
  return out;
}

cv::Mat composeSheet(const std::vector<cv::Mat>& panels, TextRenderer& text,
                     const SheetOptions& options) {
  if (panels.empty()) throw std::invalid_argument("sheet: no panels");
  std::vector<cv::Mat> cells;
  int cell_width = 0;
  int cell_height = 0;
  for (const cv::Mat& panel : panels) {
    cells.push_back(toBgr(panel));
    cell_width = std::max(cell_width, cells.back().cols);
    cell_height = std::max(cell_height, cells.back().rows);
  }
  const int count = static_cast<int>(cells.size());
  const int columns = std::clamp(
      options.columns > 0 ? options.columns
                          : static_cast<int>(std::ceil(std::sqrt(static_cast<double>(count)))),
      1, count);
  const int rows = (count + columns - 1) / columns;
  const int gap = std::max(0, options.gap_px);
  const int margin = std::max(0, options.margin_px);
  const int grid_width = columns * cell_width + (columns - 1) * gap;
  const int grid_height = rows * cell_height + (rows - 1) * gap;

  const double title_size = options.title_size_px > 0.0
                                ? options.title_size_px
                                : std::max(16.0, std::round(0.025 * grid_width));
  const double header_size = options.header_size_px > 0.0
                                 ? options.header_size_px
                                 : std::max(12.0, std::round(0.6 * title_size));
  TextStyle title_style;
  title_style.size_px = title_size;
  title_style.face = FontFace::kBold;
  title_style.color = options.text_color;
  title_style.v_align = VAlign::kTop;
  TextStyle line_style = title_style;
  line_style.size_px = header_size;
  line_style.face = FontFace::kRegular;

  int header_height = 0;
  int header_width = 0;
  if (!options.title.empty()) {
    const TextExtent extent = text.measure(options.title, title_style);
    header_height += extent.height() + toPixels(0.3 * title_size);
    header_width = std::max(header_width, extent.width);
  }
  std::vector<TextExtent> line_extents;
  for (const std::string& line : options.header_lines) {
    line_extents.push_back(text.measure(line, line_style));
    header_height += line_extents.back().height() + toPixels(0.2 * header_size);
    header_width = std::max(header_width, line_extents.back().width);
  }
  if (header_height > 0) header_height += toPixels(0.5 * header_size);

  const int width = 2 * margin + std::max(grid_width, header_width);
  const int height = 2 * margin + header_height + grid_height;
  cv::Mat sheet(height, width, CV_8UC3, bgrScalar(options.background));

  double y = margin;
  if (!options.title.empty()) {
    const cv::Rect box = text.draw(sheet, options.title, cv::Point2d(margin, y), title_style);
    y += box.height + 0.3 * title_size;
  }
  for (size_t i = 0; i < options.header_lines.size(); ++i) {
    text.draw(sheet, options.header_lines[i], cv::Point2d(margin, y), line_style);
    y += line_extents[i].height() + 0.2 * header_size;
  }

  const int grid_left = margin + (width - 2 * margin - grid_width) / 2;
  const int grid_top = margin + header_height;
  for (int i = 0; i < count; ++i) {
    const cv::Mat& cell = cells[static_cast<size_t>(i)];
    const int column = i % columns;
    const int row = i / columns;
    const int x = grid_left + column * (cell_width + gap) + (cell_width - cell.cols) / 2;
    const int top = grid_top + row * (cell_height + gap) + (cell_height - cell.rows) / 2;
    cell.copyTo(sheet(cv::Rect(x, top, cell.cols, cell.rows)));
  }
  return sheet;
}

cv::Mat renderTable(const Table& table, TextRenderer& text, const TableOptions& options) {
  size_t column_count = table.header.size();
  for (const auto& row : table.rows) column_count = std::max(column_count, row.size());
  if (column_count == 0) throw std::invalid_argument("table: no header and no rows");
  const double size = options.text_size_px;
  const int padding = toPixels(options.padding_px > 0.0 ? options.padding_px : 0.45 * size);

  TextStyle header_style;
  header_style.size_px = size;
  header_style.face = options.header_face;
  header_style.color = options.text_color;
  header_style.v_align = VAlign::kMiddle;
  TextStyle body_style = header_style;
  body_style.face = options.body_face;

  auto cellText = [](const std::vector<std::string>& row, size_t column) -> std::string_view {
    return column < row.size() ? std::string_view(row[column]) : std::string_view();
  };
  std::vector<int> column_width(column_count, 0);
  for (size_t c = 0; c < column_count; ++c) {
    column_width[c] = text.measure(cellText(table.header, c), header_style).width;
    for (const auto& row : table.rows) {
      column_width[c] = std::max(column_width[c], text.measure(cellText(row, c), body_style).width);
    }
  }
  const TextExtent line_extent = text.measure("Ag", body_style);
  const int row_height = line_extent.height() + 2 * padding;
  const bool has_header = !table.header.empty();
  const int row_count = static_cast<int>(table.rows.size()) + (has_header ? 1 : 0);
  int width = 0;
  for (int w : column_width) width += w + 2 * padding;
  cv::Mat image(row_count * row_height + 1, width, CV_8UC3, bgrScalar(options.background));

  auto drawRow = [&](const std::vector<std::string>& row, int index, const TextStyle& style) {
    int x = 0;
    const double y_middle = index * row_height + 0.5 * row_height;
    for (size_t c = 0; c < column_count; ++c) {
      const HAlign align = c < table.align.size() ? table.align[c] : HAlign::kLeft;
      TextStyle cell_style = style;
      cell_style.h_align = align;
      const double left = x + padding;
      const double anchor_x = align == HAlign::kLeft    ? left
                              : align == HAlign::kRight ? left + column_width[c]
                                                        : left + 0.5 * column_width[c];
      text.draw(image, cellText(row, c), cv::Point2d(anchor_x, y_middle), cell_style);
      x += column_width[c] + 2 * padding;
    }
  };
  int index = 0;
  if (has_header) {
    image(cv::Rect(0, 0, width, row_height)).setTo(bgrScalar(options.header_background));
    drawRow(table.header, index++, header_style);
    cv::line(image, {0, row_height}, {width - 1, row_height}, bgrScalar(options.rule), 1);
  }
  for (size_t r = 0; r < table.rows.size(); ++r, ++index) {
    if (r % 2 == 1) {
      image(cv::Rect(0, index * row_height + (has_header ? 1 : 0), width,
                     row_height - (has_header ? 1 : 0)))
          .setTo(bgrScalar(options.stripe));
    }
    drawRow(table.rows[r], index, body_style);
  }
  cv::line(image, {0, image.rows - 1}, {width - 1, image.rows - 1}, bgrScalar(options.rule), 1);
  return image;
}

}  // namespace dk::render
