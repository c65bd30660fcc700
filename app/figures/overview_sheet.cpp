#include "app/figures/overview_sheet.h"

#include <algorithm>
#include <cmath>

#include "app/figures/figure_text.h"
#include "render/image/figure_layout.h"

namespace dk {

const std::vector<std::string>& overviewPanelNames() {
  static const std::vector<std::string> names = {"01-input",          "02-model",
                                                 "05-kernel-regions", "09-safety-wavefronts",
                                                 "10-best-grasp",     "12-ranking"};
  return names;
}

double overviewSmallestTextPx(const OverviewLayout& layout) { return 0.85 * 0.85 * layout.text_px; }

bool inOverview(const std::string& name) {
  const auto& names = overviewPanelNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

int overviewCellSize(const OverviewLayout& layout) {
  const render::SheetOptions sheet;
  return (layout.width - 2 * sheet.margin_px - (layout.columns - 1) * sheet.gap_px) /
         layout.columns;
}

cv::Mat composeOverview(const Analysis& a, const std::vector<cv::Mat>& panels,
                        const FigureOptions& options, render::TextRenderer& text,
                        const OverviewLayout& layout, const ObjectDisplay* display) {
  render::SheetOptions sheet;
  sheet.columns = layout.columns;
  sheet.title = "dkgrasp \u00b7 " + fileName(a.mesh_path) + " \u00b7 overview";
  sheet.header_lines = sheetHeader(a, options.timings, display);
  sheet.title_size_px = std::round(1.3 * layout.text_px);
  sheet.header_size_px = layout.text_px;
  return render::composeSheet(panels, text, sheet);
}

}  // namespace dk
