// Shared pieces of the render tests: contexts, pixel statistics, and where pictures go.
#pragma once

#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "render/gl/gl_context.h"
#include "render/scene/scene.h"

namespace dk::render::testing {

/// A context of `backend` shared by all tests of the process (made on first use).
GlContext& sharedContext(Backend backend);

/// The backends this build has (EGL always; OSMesa when compiled in).
std::vector<Backend> builtBackends();

/// Mask (CV_8UC1, 255 = set) of pixels differing from `background` (BGR) by more than
/// `tolerance` in any channel.
cv::Mat foregroundMask(const cv::Mat& bgr, const cv::Vec3b& background = {255, 255, 255},
                       int tolerance = 8);

/// Centroid of the set pixels of a mask, in pixel-centre coordinates (x + 0.5, y + 0.5).
cv::Point2d maskCentroid(const cv::Mat& mask);

/// Fraction of the pixels of a mask that are set.
double maskFraction(const cv::Mat& mask);

/// Rec. 601 luma of one BGR pixel, 0..255.
double luma(const cv::Vec3b& bgr);

/// Writes `image` to $DKGRASP_RENDER_TEST_OUTPUT/<name>.png when that variable is set, so a
/// person can look at what the tests rendered.
void saveForInspection(const std::string& name, const cv::Mat& image);

/// A scene holding one unit sphere (icosphere) at the origin.
Scene unitSphereScene(const Rgb& color = Rgb(0.8f, 0.8f, 0.8f));

}  // namespace dk::render::testing
