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
  const double size =
      options.textSizePx > 0.0 ? options.textSizePx : std::max(12.0, std::round(0.04 * bgr.cols));
  TextStyle style;
  style.sizePx = size;
  style.face = options.face;
  style.color = options.textColor;
  style.hAlign = options.align;
  style.vAlign = VAlign::kMiddle;
  const TextExtent extent = text.measure(title, style);
  const int barHeight = extent.height() + toPixels(0.6 * size);
  cv::Mat out(bgr.rows + barHeight, bgr.cols, CV_8UC3, bgrScalar(options.background));
  bgr.copyTo(out(cv::Rect(0, barHeight, bgr.cols, bgr.rows)));
  const double pad = 0.5 * size;
  const double x = options.align == HAlign::kLeft    ? pad
                   : options.align == HAlign::kRight ? bgr.cols - pad
                                                     : 0.5 * bgr.cols;
  text.draw(out, title, cv::Point2d(x, 0.5 * barHeight), style);
  return out;
}

cv::Mat composeSheet(const std::vector<cv::Mat>& panels, TextRenderer& text,
                     const SheetOptions& options) {
  if (panels.empty()) throw std::invalid_argument("sheet: no panels");
  std::vector<cv::Mat> cells;
  int cellWidth = 0;
  int cellHeight = 0;
  for (const cv::Mat& panel : panels) {
    cells.push_back(toBgr(panel));
    cellWidth = std::max(cellWidth, cells.back().cols);
    cellHeight = std::max(cellHeight, cells.back().rows);
  }
  const int count = static_cast<int>(cells.size());
  const int columns = std::clamp(
      options.columns > 0 ? options.columns
                          : static_cast<int>(std::ceil(std::sqrt(static_cast<double>(count)))),
      1, count);
  const int rows = (count + columns - 1) / columns;
  const int gap = std::max(0, options.gapPx);
  const int margin = std::max(0, options.marginPx);
  const int gridWidth = columns * cellWidth + (columns - 1) * gap;
  const int gridHeight = rows * cellHeight + (rows - 1) * gap;

  const double titleSize = options.titleSizePx > 0.0
                               ? options.titleSizePx
                               : std::max(16.0, std::round(0.025 * gridWidth));
  const double headerSize = options.headerSizePx > 0.0
                                ? options.headerSizePx
                                : std::max(12.0, std::round(0.6 * titleSize));
  TextStyle titleStyle;
  titleStyle.sizePx = titleSize;
  titleStyle.face = FontFace::kBold;
  titleStyle.color = options.textColor;
  titleStyle.vAlign = VAlign::kTop;
  TextStyle lineStyle = titleStyle;
  lineStyle.sizePx = headerSize;
  lineStyle.face = FontFace::kRegular;

  int headerHeight = 0;
  int headerWidth = 0;
  if (!options.title.empty()) {
    const TextExtent extent = text.measure(options.title, titleStyle);
    headerHeight += extent.height() + toPixels(0.3 * titleSize);
    headerWidth = std::max(headerWidth, extent.width);
  }
  std::vector<TextExtent> lineExtents;
  for (const std::string& line : options.headerLines) {
    lineExtents.push_back(text.measure(line, lineStyle));
    headerHeight += lineExtents.back().height() + toPixels(0.2 * headerSize);
    headerWidth = std::max(headerWidth, lineExtents.back().width);
  }
  if (headerHeight > 0) headerHeight += toPixels(0.5 * headerSize);

  const int width = 2 * margin + std::max(gridWidth, headerWidth);
  const int height = 2 * margin + headerHeight + gridHeight;
  cv::Mat sheet(height, width, CV_8UC3, bgrScalar(options.background));

  double y = margin;
  if (!options.title.empty()) {
    const cv::Rect box = text.draw(sheet, options.title, cv::Point2d(margin, y), titleStyle);
    y += box.height + 0.3 * titleSize;
  }
  for (size_t i = 0; i < options.headerLines.size(); ++i) {
    text.draw(sheet, options.headerLines[i], cv::Point2d(margin, y), lineStyle);
    y += lineExtents[i].height() + 0.2 * headerSize;
  }

  const int gridLeft = margin + (width - 2 * margin - gridWidth) / 2;
  const int gridTop = margin + headerHeight;
  for (int i = 0; i < count; ++i) {
    const cv::Mat& cell = cells[static_cast<size_t>(i)];
    const int column = i % columns;
    const int row = i / columns;
    const int x = gridLeft + column * (cellWidth + gap) + (cellWidth - cell.cols) / 2;
    const int top = gridTop + row * (cellHeight + gap) + (cellHeight - cell.rows) / 2;
    cell.copyTo(sheet(cv::Rect(x, top, cell.cols, cell.rows)));
  }
  return sheet;
}

cv::Mat renderTable(const Table& table, TextRenderer& text, const TableOptions& options) {
  size_t columnCount = table.header.size();
  for (const auto& row : table.rows) columnCount = std::max(columnCount, row.size());
  if (columnCount == 0) throw std::invalid_argument("table: no header and no rows");
  const double size = options.textSizePx;
  const int padding = toPixels(options.paddingPx > 0.0 ? options.paddingPx : 0.45 * size);

  TextStyle headerStyle;
  headerStyle.sizePx = size;
  headerStyle.face = options.headerFace;
  headerStyle.color = options.textColor;
  headerStyle.vAlign = VAlign::kMiddle;
  TextStyle bodyStyle = headerStyle;
  bodyStyle.face = options.bodyFace;

  auto cellText = [](const std::vector<std::string>& row, size_t column) -> std::string_view {
    return column < row.size() ? std::string_view(row[column]) : std::string_view();
  };
  std::vector<int> columnWidth(columnCount, 0);
  for (size_t c = 0; c < columnCount; ++c) {
    columnWidth[c] = text.measure(cellText(table.header, c), headerStyle).width;
    for (const auto& row : table.rows) {
      columnWidth[c] = std::max(columnWidth[c], text.measure(cellText(row, c), bodyStyle).width);
    }
  }
  const TextExtent lineExtent = text.measure("Ag", bodyStyle);
  const int rowHeight = lineExtent.height() + 2 * padding;
  const bool hasHeader = !table.header.empty();
  const int rowCount = static_cast<int>(table.rows.size()) + (hasHeader ? 1 : 0);
  int width = 0;
  for (int w : columnWidth) width += w + 2 * padding;
  cv::Mat image(rowCount * rowHeight + 1, width, CV_8UC3, bgrScalar(options.background));

  auto drawRow = [&](const std::vector<std::string>& row, int index, const TextStyle& style) {
    int x = 0;
    const double yMiddle = index * rowHeight + 0.5 * rowHeight;
    for (size_t c = 0; c < columnCount; ++c) {
      const HAlign align = c < table.align.size() ? table.align[c] : HAlign::kLeft;
      TextStyle cellStyle = style;
      cellStyle.hAlign = align;
      const double left = x + padding;
      const double anchorX = align == HAlign::kLeft    ? left
                             : align == HAlign::kRight ? left + columnWidth[c]
                                                       : left + 0.5 * columnWidth[c];
      text.draw(image, cellText(row, c), cv::Point2d(anchorX, yMiddle), cellStyle);
      x += columnWidth[c] + 2 * padding;
    }
  };
  int index = 0;
  if (hasHeader) {
    image(cv::Rect(0, 0, width, rowHeight)).setTo(bgrScalar(options.headerBackground));
    drawRow(table.header, index++, headerStyle);
    cv::line(image, {0, rowHeight}, {width - 1, rowHeight}, bgrScalar(options.rule), 1);
  }
  for (size_t r = 0; r < table.rows.size(); ++r, ++index) {
    if (r % 2 == 1) {
      image(cv::Rect(0, index * rowHeight + (hasHeader ? 1 : 0), width,
                     rowHeight - (hasHeader ? 1 : 0)))
          .setTo(bgrScalar(options.stripe));
    }
    drawRow(table.rows[r], index, bodyStyle);
  }
  cv::line(image, {0, image.rows - 1}, {width - 1, image.rows - 1}, bgrScalar(options.rule), 1);
  return image;
}

}  // namespace dk::render
