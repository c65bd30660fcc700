// Writing images as PNG, in memory or to a file that appears only once complete.
#pragma once

#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

namespace dk::render {

/// Speed against size. Measured on a 1024x1024 render (bench/render_bench.cpp, 2 cores,
/// llvmpipe machine): kFast 21 ms / 512 KiB, kCompact 42 ms / 425 KiB; zlib's own default (level
/// 6, every filter) takes 230 ms for 396 KiB.
enum class PngMode {
  kFast,     ///< one cheap row filter (Sub), zlib level 1, run-length strategy: the default
  kCompact,  ///< libpng's adaptive row filters, run-length strategy: ~17% smaller, 2x the time
};

/// PNG bytes of an 8-bit image with 1, 3 (BGR) or 4 (BGRA) channels. Throws
/// std::invalid_argument for another image type, std::runtime_error if encoding fails.
std::vector<unsigned char> encodePng(const cv::Mat& image, PngMode mode = PngMode::kFast);

/// Writes `image` as a PNG at `path`: encoded in memory, written to a temporary file in the
/// same directory, then renamed over `path`, so a reader never sees a partial file. Throws
/// std::runtime_error naming the path on any failure, leaving no temporary file behind.
void writePng(const std::string& path, const cv::Mat& image, PngMode mode = PngMode::kFast);

}  // namespace dk::render
