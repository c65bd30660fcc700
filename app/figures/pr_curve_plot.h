// The precision-recall curves of the a, b, c sweep as a plot (the paper's Fig. 10b).
#pragma once

#include <opencv2/core/mat.hpp>

#include "app/pipeline/grasp_evaluation.h"
#include "render/image/line_plot.h"

namespace dk {

/// The plot of `result`: one curve per parameter (recall on x, precision on y, both [0, 1]),
/// the best setting and the paper's ringed. CV_8UC3 of `size`.
render::LinePlot drawPrCurves(const EvalResult& result, const EvalOptions& options,
                              render::TextRenderer& text, const cv::Size& size = {1200, 900});

}  // namespace dk
