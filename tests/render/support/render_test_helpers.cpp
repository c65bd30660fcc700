#include "tests/render/support/render_test_helpers.h"

#include <cstdlib>
#include <map>
#include <memory>
#include <opencv2/imgcodecs.hpp>

#include "render/scene/glyph_geometry.h"

namespace dk::render::testing {

GlContext& sharedContext(Backend backend) {
  // Never destroyed: tearing GL down during static destruction races the drivers' own exit
  // handlers.
  static auto* contexts = new std::map<Backend, std::unique_ptr<GlContext>>();
  auto& slot = (*contexts)[backend];
  if (!slot) slot = std::make_unique<GlContext>(GlContext::create(backend));
  return *slot;
}

std::vector<Backend> builtBackends() {
  std::vector<Backend> backends;
  if (isBackendBuilt(Backend::kOsMesa)) backends.push_back(Backend::kOsMesa);
  backends.push_back(Backend::kEgl);
  return backends;
}

cv::Mat foregroundMask(const cv::Mat& bgr, const cv::Vec3b& background, int tolerance) {
  cv::Mat mask(bgr.rows, bgr.cols, CV_8UC1, cv::Scalar(0));
  for (int y = 0; y < bgr.rows; ++y) {
    for (int x = 0; x < bgr.cols; ++x) {
      const cv::Vec3b& p = bgr.at<cv::Vec3b>(y, x);
      for (int k = 0; k < 3; ++k) {
        if (std::abs(p[k] - background[k]) > tolerance) {
          mask.at<unsigned char>(y, x) = 255;
          break;
        }
      }
    }
  }
  return mask;
}

cv::Point2d maskCentroid(const cv::Mat& mask) {
  double sx = 0.0;
  double sy = 0.0;
  double n = 0.0;
  for (int y = 0; y < mask.rows; ++y) {
    for (int x = 0; x < mask.cols; ++x) {
      if (mask.at<unsigned char>(y, x) == 0) continue;
      sx += x + 0.5;
      sy += y + 0.5;
      n += 1.0;
    }
  }
  return n > 0.0 ? cv::Point2d(sx / n, sy / n) : cv::Point2d(-1.0, -1.0);
}

double maskFraction(const cv::Mat& mask) {
  return static_cast<double>(cv::countNonZero(mask)) / (static_cast<double>(mask.total()));
}

double luma(const cv::Vec3b& bgr) { return 0.114 * bgr[0] + 0.587 * bgr[1] + 0.299 * bgr[2]; }

void saveForInspection(const std::string& name, const cv::Mat& image) {
  const char* directory = std::getenv("DKGRASP_RENDER_TEST_OUTPUT");
  if (directory == nullptr || *directory == '\0') return;
  cv::imwrite(std::string(directory) + "/" + name + ".png", image);
}

Scene unitSphereScene(const Rgb& color) {
  Scene scene;
  Mesh sphere = unitSphereMesh(4);
  sphere.color = color;
  scene.meshes.push_back(sphere);
  return scene;
}

}  // namespace dk::render::testing
