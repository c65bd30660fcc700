// The sheet's panels: what the pictures show (facts about pixels, never exact bytes across Mesa
// versions), the header, and the sheet's composition.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>
#include <sstream>

#include "app/figures/figure_sheet.h"
#include "app/figures/figure_style.h"
#include "app/figures/kernel_palette.h"
#include "app/figures/object_display.h"
#include "app/figures/sheet_panels.h"
#include "app/figures/view_axes.h"
#include "app/pipeline/analysis.h"
#include "core/util/errors.h"
#include "render/scene/colormaps.h"
#include "tests/app/support/sphere_obj.h"

namespace dk {
namespace {

namespace fs = std::filesystem;

constexpr int kSize = 256;  // panel size for the tests: small and quick

std::string data(const std::string& name) { return std::string(DKGRASP_TEST_DATA) + "/" + name; }

// The analyses the in-process tests share (each test binary process computes them once).
const Analysis& cubeAnalysis() {
  static const Analysis a = [] {
    AnalysisOptions o;
    o.mesh_path = data("box_25mm.stl");
    return analyze(o);
  }();
  return a;
}

const ObjectDisplay& cubeDisplay() {
  static const ObjectDisplay d = prepareObjectDisplay(cubeAnalysis(), ViewAxes{});
  return d;
}

FigureRenderer& figureRenderer() {
  static FigureRenderer renderer;
  return renderer;
}

// A latitude-longitude sphere of radius 1 (a mesh unrelated to TI's grid), as an OBJ file.
std::string writeSphereObj() {
  return test::writeUvSphereObj("dkgrasp_sheet_test_sphere", 48, 96).string();
}

// ---- Pixel facts.

struct Hsv {
  double hue = 0;  // degrees [0, 360)
  double saturation = 0, value = 0;
};

Hsv hsv(double r, double g, double b) {
  const double hi = std::max({r, g, b}), lo = std::min({r, g, b});
  Hsv out;
  out.value = hi;
  out.saturation = hi > 0 ? (hi - lo) / hi : 0;
  if (hi - lo <= 0) return out;
  double h = hi == r   ? (g - b) / (hi - lo)
             : hi == g ? 2 + (b - r) / (hi - lo)
                       : 4 + (r - g) / (hi - lo);
  h *= 60;
  out.hue = h < 0 ? h + 360 : h;
  return out;
}

Hsv pixelHsv(const cv::Vec3b& bgr) { return hsv(bgr[2] / 255.0, bgr[1] / 255.0, bgr[0] / 255.0); }
Hsv colorHsv(const render::Rgb& c) { return hsv(c[0], c[1], c[2]); }

double hueDistance(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 360.0);
  return std::min(d, 360.0 - d);
}

// Object pixels: anything not (nearly) the white background.
bool isObject(const cv::Vec3b& p) { return p[0] < 245 || p[1] < 245 || p[2] < 245; }

// How many of the kernel palette's first six colours (the cube's six kernels) cover at least
// `min_fraction` of the object pixels: each saturated pixel counts for the colour of nearest
// hue, if within 5 degrees.
int kernelColoursShown(const std::vector<cv::Mat>& images, double min_fraction) {
  std::vector<double> hues;
  for (int k = 0; k < 6; ++k) hues.push_back(colorHsv(KernelPalette::distinctColors()[k]).hue);
  std::vector<long> counts(hues.size(), 0);
  long object = 0;
  for (const cv::Mat& image : images)
    for (int y = 0; y < image.rows; ++y)
      for (int x = 0; x < image.cols; ++x) {
        const cv::Vec3b p = image.at<cv::Vec3b>(y, x);
        if (!isObject(p)) continue;
        ++object;
        const Hsv c = pixelHsv(p);
        if (c.saturation < 0.25 || c.value < 0.12) continue;
        size_t best = 0;
        for (size_t k = 1; k < hues.size(); ++k)
          if (hueDistance(c.hue, hues[k]) < hueDistance(c.hue, hues[best])) best = k;
        if (hueDistance(c.hue, hues[best]) <= 5.0) ++counts[best];
      }
  int shown = 0;
  for (long count : counts) shown += object > 0 && count >= min_fraction * object;
  return shown;
}

// Spread of the colour of an object: the circular standard deviation of the hue of its
// saturated pixels (degrees), and the fraction of object pixels that are saturated.
struct ColourSpread {
  double hue_std = 0, mean_hue = 0, saturated_fraction = 0;
  double chroma_std = 0;  // of (r, g) / (r + g + b): colour without the shading's brightness
};

ColourSpread colourSpread(const cv::Mat& image) {
  double sx = 0, sy = 0, cr = 0, cg = 0, crr = 0, cgg = 0;
  long saturated = 0, object = 0;
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) {
      const cv::Vec3b p = image.at<cv::Vec3b>(y, x);
      if (!isObject(p)) continue;
      ++object;
      const double sum = std::max(1.0, static_cast<double>(p[0]) + p[1] + p[2]);
      const double r = p[2] / sum, g = p[1] / sum;
      cr += r;
      cg += g;
      crr += r * r;
      cgg += g * g;
      const Hsv c = pixelHsv(p);
      if (c.saturation < 0.3) continue;
      ++saturated;
      sx += std::cos(c.hue * kDeg);
      sy += std::sin(c.hue * kDeg);
    }
  ColourSpread out;
  if (object == 0) return out;
  cr /= object;
  cg /= object;
  out.chroma_std = std::sqrt(std::max(0.0, crr / object - cr * cr + cgg / object - cg * cg));
  if (saturated == 0) return out;
  const double r = std::hypot(sx, sy) / saturated;
  out.hue_std = std::sqrt(-2.0 * std::log(std::max(r, 1e-12))) / kDeg;
  out.mean_hue = std::fmod(std::atan2(sy, sx) / kDeg + 360.0, 360.0);
  out.saturated_fraction = static_cast<double>(saturated) / object;
  return out;
}

// Blobs of the contact colour (saturated red) of at least `min_area` pixels, largest first.
std::vector<cv::Point2d> contactBlobs(const cv::Mat& image, int min_area) {
  const Hsv contact = colorHsv(contactColor());
  cv::Mat mask(image.size(), CV_8U, cv::Scalar(0));
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) {
      const Hsv c = pixelHsv(image.at<cv::Vec3b>(y, x));
      if (c.saturation > 0.8 && c.value > 0.45 && hueDistance(c.hue, contact.hue) < 8.0)
        mask.at<unsigned char>(y, x) = 255;
    }
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8);
  std::vector<std::pair<int, cv::Point2d>> blobs;
  for (int i = 1; i < n; ++i)
    if (stats.at<int>(i, cv::CC_STAT_AREA) >= min_area)
      blobs.push_back({stats.at<int>(i, cv::CC_STAT_AREA),
                       cv::Point2d(centroids.at<double>(i, 0), centroids.at<double>(i, 1))});
  std::sort(blobs.begin(), blobs.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<cv::Point2d> out;
  for (const auto& blob : blobs) out.push_back(blob.second);
  return out;
}

std::vector<cv::Mat> renderViews(const Panel& panel) {
  std::vector<cv::Mat> images;
  for (const PanelView& view : panel.views)
    images.push_back(figureRenderer().renderView(view, kSize, kSize));
  return images;
}

const std::vector<std::string> kPanelNames = {"01-input",
                                              "02-model",
                                              "03-votes",
                                              "04-kernels-sphere",
                                              "05-kernel-regions",
                                              "06-cone-curvature-2",
                                              "07-cone-curvature-5",
                                              "08-cone-curvature-10",
                                              "09-safety-wavefronts",
                                              "10-best-grasp",
                                              "11-kernel-pairs",
                                              "12-ranking"};

TEST(SheetLayout, LargeSizesAreDownscaledInTheSheetOnly) {
  // Composing is pure image work: 1024 px panels make a sheet no wider than 4096 px.
  std::vector<cv::Mat> panels(12, cv::Mat(1100, 1024, CV_8UC3, cv::Scalar(200, 200, 200)));
  const cv::Mat sheet =
      composePanelSheet(cubeAnalysis(), panels, FigureOptions{}, figureRenderer().text());
  EXPECT_LE(sheet.cols, 4096);
  EXPECT_GT(sheet.cols, 4000);
}

// ---- What the pictures show.

TEST(SheetPanels, CubeKernelRegionsShowSixKernelColours) {
  ASSERT_GE(cubeAnalysis().grasps.snr.kernels.size(), 6u);
  const Panel regions = kernelRegionsPanel(cubeAnalysis(), cubeDisplay());
  ASSERT_EQ(regions.views.size(), 2u) << "two opposite views show all six faces";
  EXPECT_GE(kernelColoursShown(renderViews(regions), 0.02), 6);
  // The same count on the plain input view finds none: the measure can fail.
  EXPECT_LE(kernelColoursShown(renderViews(inputPanel(cubeAnalysis(), cubeDisplay())), 0.02), 1);
}

// A sphere's cone curvature is constant (spec §7): one colour on the object, whatever the
// shading. TR's twelve pentagons make CC_2 up to 70% larger around them (CC_2 0.073-0.136 at
// L = 3, median 0.080) and show as deeper red spots; by CC_10 the spread is 5% (0.327-0.358).
TEST(SheetPanels, SphereConeCurvatureIsUniform) {
  AnalysisOptions o;
  o.mesh_path = writeSphereObj();
  const Analysis sphere = analyze(o);
  const ObjectDisplay display = prepareObjectDisplay(sphere, ViewAxes{});
  for (int order : {2, 5, 10}) {
    const Panel panel = coneCurvaturePanel(sphere, display, order);
    const ColourSpread spread = colourSpread(renderViews(panel).front());
    RecordProperty("hue_std_cc" + std::to_string(order), std::to_string(spread.hue_std));
    EXPECT_LT(spread.hue_std, 6.0) << "CC" << order;
    EXPECT_GT(spread.saturated_fraction, 0.9) << "CC" << order;
    EXPECT_LT(hueDistance(spread.mean_hue, 0.0), 25.0) << "CC" << order << ": convex is red";
    if (order == 10) {
      // The colours given to the object's vertices, before any shading: all but the same
      // (RMS distance to their mean, RGB in [0, 1]: 0.04 measured; the cube's CC_2 0.4).
      auto rms = [](const render::Colors& colors) {
        const Eigen::RowVector3f mean = colors.colwise().mean();
        return std::sqrt((colors.rowwise() - mean).rowwise().squaredNorm().mean());
      };
      const render::Colors& colors = panel.views.front().scene.meshes.front().vertex_colors;
      ASSERT_GT(colors.rows(), 0);
      const float cube = rms(coneCurvaturePanel(cubeAnalysis(), cubeDisplay(), 2)
                                 .views.front()
                                 .scene.meshes.front()
                                 .vertex_colors);
      RecordProperty("vertex_colour_rms_cc10", std::to_string(rms(colors)));
      EXPECT_LT(rms(colors), 0.06f);
      EXPECT_GT(cube, 0.15f);
    }
  }
  // On the cube the same measure sees that faces (white) and edges (red) differ.
  const ColourSpread cube =
      colourSpread(renderViews(coneCurvaturePanel(cubeAnalysis(), cubeDisplay(), 2)).front());
  EXPECT_TRUE(cube.hue_std > 6.0 || cube.saturated_fraction < 0.9)
      << cube.hue_std << " " << cube.saturated_fraction;
}

TEST(SheetPanels, EachCandidateShowsItsTwoContacts) {
  const Analysis& a = cubeAnalysis();
  ASSERT_GE(a.grasps.search.top.size(), 3u);
  // The view only: the legend below it has a swatch of the contact colour too.
  for (int rank = 1; rank <= 3; ++rank) {
    const Panel panel = candidatePanel(a, cubeDisplay(), rank);
    ASSERT_EQ(panel.views.size(), 1u);
    const cv::Mat image = figureRenderer().renderView(panel.views.front(), kSize, kSize);
    const std::vector<cv::Point2d> blobs = contactBlobs(image, 6);
    ASSERT_GE(blobs.size(), 2u) << "rank " << rank;
    EXPECT_GT(cv::norm(blobs[0] - blobs[1]), 0.15 * kSize) << "rank " << rank << ": contacts apart";
    // The title names the rank, the notes carry F and the six features in Greek.
    EXPECT_NE(panel.title.find("Rank " + std::to_string(rank)), std::string::npos) << panel.title;
    std::string notes;
    for (const std::string& line : panel.notes) notes += line + "\n";
    for (const char* symbol : {"F =", "\u03c4", "\u03c3", "\u03b1", "\u03bb", "\u03c7", "\u03c1"})
      EXPECT_NE(notes.find(symbol), std::string::npos) << symbol << " in " << notes;
  }
  // No contact colour where there is no grasp drawn.
  const cv::Mat input =
      figureRenderer().renderView(inputPanel(a, cubeDisplay()).views.front(), kSize, kSize);
  EXPECT_TRUE(contactBlobs(input, 6).empty());
  EXPECT_THROW(candidatePanel(a, cubeDisplay(), 0), std::out_of_range);
  EXPECT_THROW(candidatePanel(a, cubeDisplay(), static_cast<int>(a.grasps.search.top.size()) + 1),
               std::out_of_range);
}

TEST(SheetPanels, EveryPanelHasATitleBar) {
  const auto builders = sheetPanelBuilders(cubeAnalysis(), cubeDisplay());
  ASSERT_EQ(builders.size(), kPanelNames.size());
  for (size_t i = 0; i < builders.size(); ++i) {
    const Panel panel = builders[i]();
    EXPECT_EQ(panel.name, kPanelNames[i]);
    EXPECT_FALSE(panel.title.empty()) << panel.name;
    const cv::Mat image = figureRenderer().renderPanel(panel, kSize);
    // The bar's grey band on top, with dark text in it.
    const cv::Vec3b corner = image.at<cv::Vec3b>(1, 1);
    EXPECT_EQ(corner, cv::Vec3b(235, 235, 235)) << panel.name;
    int dark = 0;
    for (int y = 0; y < image.rows - kSize; ++y)
      for (int x = 0; x < image.cols; ++x) dark += image.at<cv::Vec3b>(y, x)[1] < 100;
    EXPECT_GT(dark, 20) << panel.name << ": no title text";
  }
}

TEST(SheetPanels, AnAnalysisWithoutGraspsStillDrawsEveryPanel) {
  AnalysisOptions o;
  o.mesh_path = data("box_25mm.stl");
  o.model.level = 2;
  o.grasp.search.max_width = 1e-6;  // input units: no pair is that narrow
  const Analysis a = analyze(o);
  ASSERT_TRUE(a.grasps.search.top.empty());
  FigureOptions options;
  options.panel_size = 128;
  const SheetImages images = renderSheet(a, options, figureRenderer());
  EXPECT_EQ(images.panels.size(), 12u);
  EXPECT_TRUE(images.candidates.empty());
  EXPECT_FALSE(images.sheet.empty());
}

TEST(SheetHeader, NamesBothFitDistancesNotTheMeanNodeDistance) {
  // Nodes are projected onto S, so their mean distance is ~1e-17 and says nothing; the header
  // gives the farthest node from S and the farthest point of S from the model.
  Analysis a = cubeAnalysis();
  a.model.fit.quality.max_distance = 0.0707;
  a.model.fit.quality.coverage_max = 0.363;
  a.model.fit.quality.mean_distance = 1e-17;
  const std::string line = sheetHeader(a, false).front();
  EXPECT_NE(line.find("nodes \u2264 0.0707 from the surface"), std::string::npos) << line;
  EXPECT_NE(line.find("surface \u2264 0.363 from the model"), std::string::npos) << line;
  EXPECT_EQ(line.find("1e-17"), std::string::npos) << line;
}

}  // namespace
}  // namespace dk
