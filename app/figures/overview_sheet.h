// The overview: the six panels that tell most about an object, re-drawn at screen size (the
// whole image at most 1920 px wide) with type that reads at 100 % zoom, under the sheet's header.
#pragma once

#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "app/figures/figure_sheet.h"
#include "app/pipeline/analysis.h"
#include "render/image/text.h"

namespace dk {

/// The overview's panels, by file stem: the input, the fit's truth, the kernel regions, the
/// best grasp's safety, the best grasp and the ranking (on a no-grasp object the last three
/// say why there is none).
const std::vector<std::string>& overviewPanelNames();

/// How the overview is laid out.
struct OverviewLayout {
  int width = 1920;       ///< the image's width, pixels
  int columns = 3;        ///< panels per row
  double text_px = 20.0;  ///< the panels' notes; captions 0.9, colour-bar ticks 0.72 of it
};

/// The smallest type the overview draws: colour-bar ticks, 0.85 · 0.85 of the notes' size.
double overviewSmallestTextPx(const OverviewLayout& layout);

/// Whether the panel named `name` is one of the overview's.
bool inOverview(const std::string& name);

/// The width of one overview panel: the width less the margins and gaps, over the columns.
int overviewCellSize(const OverviewLayout& layout);

/// The overview: `panels` (overviewPanelNames(), each drawn at overviewCellSize with the
/// layout's text size) in rows of `layout.columns` under the sheet's header (sheetHeader,
/// `options.timings`, the truncation measured on `display` when given).
cv::Mat composeOverview(const Analysis& analysis, const std::vector<cv::Mat>& panels,
                        const FigureOptions& options, render::TextRenderer& text,
                        const OverviewLayout& layout = {}, const ObjectDisplay* display = nullptr);

}  // namespace dk
