// 02-model tells the fit's truth: S coloured by its distance to TR (a truncated finger lights
// up, a sphere stays uniform), every bridging node in sight, and the same framing as 01-input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>

#include "app/figures/figure_cameras.h"
#include "app/figures/figure_sheet.h"
#include "app/figures/figure_style.h"
#include "app/figures/fit_truth.h"
#include "app/figures/object_display.h"
#include "app/figures/overview_sheet.h"
#include "app/figures/sheet_panels.h"
#include "app/figures/view_axes.h"
#include "app/pipeline/analysis.h"
#include "render/scene/colormaps.h"
#include "tests/app/support/finger_obj.h"
#include "tests/app/support/sphere_obj.h"

namespace dk {
namespace {

constexpr int kSize = 256;

FigureRenderer& figureRenderer() {
  static FigureRenderer renderer;
  return renderer;
}

struct Case {
  Analysis analysis;
  ObjectDisplay display;
};

Case analyzed(const std::string& path, int level) {
  AnalysisOptions o;
  o.mesh_path = path;
  o.model.level = level;
  Case c{analyze(o), {}};
  c.display = prepareObjectDisplay(c.analysis, ViewAxes{});
  return c;
}

// A unit sphere with a finger of radius 0.08 and length 1.2: TR at level 3 stops at its root.
const Case& finger() {
  static const Case c =
      analyzed(test::writeFingeredSphereObj("dkgrasp_model_panel_finger", 0.08, 1.2).string(), 3);
  return c;
}

const Case& sphere() {
  static const Case c =
      analyzed(test::writeUvSphereObj("dkgrasp_model_panel_sphere", 48, 96).string(), 3);
  return c;
}

// A torus: TR (genus 0) spans its hole with bridging nodes.
const Case& torus() {
  static const Case c = analyzed(std::string(DKGRASP_TEST_DATA) + "/torus.stl", 3);
  return c;
}

bool isBackground(const cv::Vec3b& p) { return p[0] >= 245 && p[1] >= 245 && p[2] >= 245; }

// The viridis parameter t in [0, 1] whose colour is nearest to the pixel's chromaticity (colour
// without the shading's brightness), or -1 for a pixel too grey to tell (wires, highlights).
double viridisParameter(const cv::Vec3b& bgr) {
  const double r = bgr[2], g = bgr[1], b = bgr[0];
  const double hi = std::max({r, g, b}), lo = std::min({r, g, b});
  if (hi <= 0 || (hi - lo) / hi < 0.35) return -1;
  const double sum = r + g + b;
  double best_t = -1, best = 1e9;
  for (int i = 0; i <= 100; ++i) {
    const double t = i / 100.0;
    const render::Rgb c = render::mapScalar(render::Colormap::kViridis, t, {0.0, 1.0});
    const double s = c.sum();
    const double d = std::hypot(c[0] / s - r / sum, c[1] / s - g / sum);
    if (d < best) {
      best = d;
      best_t = t;
    }
  }
  return best_t;
}

// The fraction of the display vertices with `select(distance / farthest)` that face the eye
// whose pixel reads as viridis t >= `t_min` (t < `t_max`).
double fractionInRange(const Case& c, const cv::Mat& image, const PanelView& view, double lo_rel,
                       double hi_rel, double t_min, double t_max) {
  const ObjectDisplay& d = c.display;
  const render::Camera camera = fitCamera(view.camera, view.fit_points, image.cols, image.rows);
  const double farthest = d.vertex_model_distance.maxCoeff();
  long seen = 0, in_range = 0;
  for (Eigen::Index v = 0; v < d.mesh.vertices.rows(); ++v) {
    const double rel = d.vertex_model_distance[v] / farthest;
    if (rel < lo_rel || rel > hi_rel) continue;
    const Eigen::Vector3d p = d.mesh.vertices.row(v).transpose().cast<double>();
    const Eigen::Vector3d n = d.mesh.vertex_normals.row(v).transpose().cast<double>();
    if (n.dot((camera.eye(image.cols, image.rows) - p).normalized()) < 0.5) continue;
    const render::ScreenPoint s = camera.project(p, image.cols, image.rows);
    const int x = static_cast<int>(s.pixel.x()), y = static_cast<int>(s.pixel.y());
    if (x < 0 || y < 0 || x >= image.cols || y >= image.rows) continue;
    const double t = viridisParameter(image.at<cv::Vec3b>(y, x));
    if (t < 0) continue;
    ++seen;
    in_range += t >= t_min && t < t_max;
  }
  return seen > 0 ? static_cast<double>(in_range) / seen : 0.0;
}

// Pixels of the object that read as the upper third of viridis.
double upperRangeFraction(const cv::Mat& image) {
  long object = 0, upper = 0;
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) {
      const cv::Vec3b p = image.at<cv::Vec3b>(y, x);
      if (isBackground(p)) continue;
      ++object;
      upper += viridisParameter(p) >= 0.67;
    }
  return object > 0 ? static_cast<double>(upper) / object : 0.0;
}

cv::Rect silhouette(const cv::Mat& image) {
  int x0 = image.cols, y0 = image.rows, x1 = -1, y1 = -1;
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x)
      if (!isBackground(image.at<cv::Vec3b>(y, x))) {
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
        y0 = std::min(y0, y);
        y1 = std::max(y1, y);
      }
  return x1 < 0 ? cv::Rect() : cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1);
}

TEST(ModelPanel, TruncatedFingerLightsUpInTheMapsUpperRange) {
  const Case& c = finger();
  ASSERT_GT(fitTruth(c.analysis).truncation_spacings, 2.0) << "the case must be truncated";
  const Panel panel = modelPanel(c.analysis, c.display);
  ASSERT_EQ(panel.views.size(), 1u);
  const cv::Mat image = figureRenderer().renderView(panel.views.front(), kSize, kSize);
  // The finger's far half (S at >= 80% of the largest distance) in the upper range, the ball
  // (S within 10% of it) in the lower third.
  const double tip = fractionInRange(c, image, panel.views.front(), 0.8, 1.0, 0.67, 1.01);
  const double ball = fractionInRange(c, image, panel.views.front(), 0.0, 0.1, 0.0, 0.34);
  RecordProperty("tip_upper", std::to_string(tip));
  RecordProperty("ball_lower", std::to_string(ball));
  EXPECT_GT(tip, 0.7);
  EXPECT_GT(ball, 0.9);
  // The header says it in words.
  EXPECT_NE(fitTruthText(fitTruth(c.analysis)).find("truncated: part of S is"), std::string::npos);
}

TEST(ModelPanel, SphereIsUniformlyAtTheLowEnd) {
  const Case& c = sphere();
  const Panel panel = modelPanel(c.analysis, c.display);
  const cv::Mat image = figureRenderer().renderView(panel.views.front(), kSize, kSize);
  const double upper = upperRangeFraction(image);
  RecordProperty("upper_fraction", std::to_string(upper));
  EXPECT_LT(upper, 0.002);
  EXPECT_NE(fitTruthText(fitTruth(c.analysis)).find("not truncated"), std::string::npos);
  // The same measure sees the finger: it can fail.
  const Panel fingered = modelPanel(finger().analysis, finger().display);
  EXPECT_GT(upperRangeFraction(figureRenderer().renderView(fingered.views.front(), kSize, kSize)),
            0.008);
}

TEST(ModelPanel, EveryBridgingNodeIsMarkedInItsOwnColour) {
  const Case& c = torus();
  const int bridging = c.analysis.model.fit.quality.bridging_nodes;
  ASSERT_GT(bridging, 10) << "TR spans the torus's hole";
  const Panel panel = modelPanel(c.analysis, c.display);
  const PanelView& view = panel.views.front();
  int marked = 0;
  for (const SceneMarker& m : view.markers) marked += m.color == bridgingColor();
  EXPECT_EQ(marked, bridging);
  // Every marker lands inside the image (markers are drawn over whatever hides the node).
  const render::Camera camera = fitCamera(view.camera, view.fit_points, kSize, kSize);
  for (const SceneMarker& m : view.markers) {
    const render::ScreenPoint s = camera.project(m.p_unit, kSize, kSize);
    EXPECT_GT(s.depth, 0);
    EXPECT_TRUE(s.pixel.x() >= 0 && s.pixel.x() < kSize && s.pixel.y() >= 0 && s.pixel.y() < kSize);
  }
  // The bridging colour is a hue viridis never takes, and it shows.
  const cv::Mat image = figureRenderer().renderView(view, kSize, kSize);
  long bridge_pixels = 0;
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) {
      const cv::Vec3b p = image.at<cv::Vec3b>(y, x);
      bridge_pixels += p[2] > 200 && p[1] < 120 && p[0] < 60;
    }
  EXPECT_GT(bridge_pixels, 200);
  EXPECT_NE(fitTruthText(fitTruth(c.analysis)).find("nodes bridge gaps"), std::string::npos);
}

// One camera per object: the input and the model are framed alike, and fill their frame.
TEST(ModelPanel, FramedAsTheInputPanel) {
  for (const Case* c : {&finger(), &torus(), &sphere()}) {
    const cv::Mat input = figureRenderer().renderView(
        inputPanel(c->analysis, c->display).views.front(), kSize, kSize);
    const cv::Mat model = figureRenderer().renderView(
        modelPanel(c->analysis, c->display).views.front(), kSize, kSize);
    const cv::Rect a = silhouette(input), b = silhouette(model);
    const double tolerance = 0.02 * kSize;
    EXPECT_LE(std::abs(a.x - b.x), tolerance) << c->analysis.mesh_path;
    EXPECT_LE(std::abs(a.y - b.y), tolerance) << c->analysis.mesh_path;
    EXPECT_LE(std::abs(a.br().x - b.br().x), tolerance) << c->analysis.mesh_path;
    EXPECT_LE(std::abs(a.br().y - b.br().y), tolerance) << c->analysis.mesh_path;
    EXPECT_GE(std::max(a.width, a.height), 0.6 * kSize) << c->analysis.mesh_path;
    // The same in the panels as the sheet draws them (512 px, its type) and as the overview
    // does (a third of 1920 px, its 20 px type): views of one size whatever the colour bar and
    // the notes (02 has a bar and more notes than 01).
    const OverviewLayout overview;
    for (const auto& [size, text_px] :
         {std::pair(512, 0.0), std::pair(overview.width / overview.columns, overview.text_px)}) {
      const cv::Mat input_panel =
          figureRenderer().renderPanel(inputPanel(c->analysis, c->display), size, text_px);
      const cv::Mat model_panel =
          figureRenderer().renderPanel(modelPanel(c->analysis, c->display), size, text_px);
      const int title = input_panel.rows - size;
      ASSERT_EQ(model_panel.rows - size, title);
      // The views' region: under the title, left of the bar's column (wider for large type;
      // its title's anti-aliasing reaches a pixel or two left of it), above the notes.
      const int bar = static_cast<int>(std::lround(std::max(0.15 * size, 8.0 * text_px)));
      const cv::Rect views(0, title, size - bar - 4, static_cast<int>(0.72 * size));
      const cv::Rect pa = silhouette(input_panel(views)), pb = silhouette(model_panel(views));
      const double panel_tolerance = 0.02 * size;
      const std::string what = c->analysis.mesh_path + " at " + std::to_string(size) + " px";
      EXPECT_LE(std::abs(pa.x - pb.x), panel_tolerance) << what;
      EXPECT_LE(std::abs(pa.y - pb.y), panel_tolerance) << what;
      EXPECT_LE(std::abs(pa.br().x - pb.br().x), panel_tolerance) << what;
      EXPECT_LE(std::abs(pa.br().y - pb.br().y), panel_tolerance) << what;
      EXPECT_GE(std::max(pa.width, pa.height), 0.6 * size) << what;
    }
  }
}

}  // namespace
}  // namespace dk
