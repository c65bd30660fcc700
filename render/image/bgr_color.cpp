#include "render/image/bgr_color.h"

#include <algorithm>
#include <cmath>

namespace dk::render {

namespace {

unsigned char byte(float c) {
  return static_cast<unsigned char>(std::lround(std::clamp(c, 0.0f, 1.0f) * 255.0f));
}

}  // namespace

cv::Scalar bgrScalar(const Rgb& rgb) {
  return cv::Scalar(byte(rgb[2]), byte(rgb[1]), byte(rgb[0]));
}

cv::Vec3b bgrPixel(const Rgb& rgb) { return {byte(rgb[2]), byte(rgb[1]), byte(rgb[0])}; }

}  // namespace dk::render
