// Our colours (sRGB floats in [0, 1], RGB order) as OpenCV wants them: 8-bit BGR.
#pragma once

#include <opencv2/core.hpp>

#include "render/scene/scene.h"

namespace dk::render {

/// `rgb` clamped to [0, 1] and rounded to 8-bit BGR, for OpenCV's drawing calls.
cv::Scalar bgrScalar(const Rgb& rgb);

/// The same as one pixel value.
cv::Vec3b bgrPixel(const Rgb& rgb);

}  // namespace dk::render
