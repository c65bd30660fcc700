#include "render/gl/renderer.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <fstream>
#include <opencv2/core.hpp>
#include <string>

#include "render/gl/gl_context.h"
#include "render/scene/camera.h"
#include "render/scene/glyph_geometry.h"
#include "tests/render/support/render_test_helpers.h"

namespace dk::render {
namespace {

using testing::foregroundMask;
using testing::luma;
using testing::maskCentroid;
using testing::maskFraction;
using testing::saveForInspection;
using testing::sharedContext;
using testing::unitSphereScene;

constexpr double kPi = 3.14159265358979323846;

// Radius in pixels of the disc a sphere of radius r at the camera's centre projects to: the
// tangent cone's half angle asin(r / d), through the pinhole's focal length.
double projectedSphereRadius(const Camera& camera, double r, int width, int height) {
  const double d = camera.distance(width, height);
  const double focal = 0.5 * height / std::tan(0.5 * Camera::kFovYDegrees * kPi / 180.0);
  return focal * std::tan(std::asin(r / d));
}

size_t residentBytes() {
  std::ifstream statm("/proc/self/statm");
  size_t pages = 0;
  size_t resident = 0;
  statm >> pages >> resident;
  return resident * 4096;
}

class RendererTest : public ::testing::TestWithParam<Backend> {
 protected:
  GlContext& context() { return sharedContext(GetParam()); }
  std::string suffix() const { return std::string(backendName(GetParam())); }
};

TEST_P(RendererTest, UnitSphereIsCentredCoversItsDiscAndIsLitFromTheFront) {
  Renderer renderer(context());
  const Camera camera = Camera().setView("front");
  const int width = 400;
  const int height = 300;
  const cv::Mat image = renderer.render(unitSphereScene(), camera, width, height);
  saveForInspection("sphere_" + suffix(), image);
  ASSERT_EQ(image.type(), CV_8UC3);
  ASSERT_EQ(image.cols, width);
  ASSERT_EQ(image.rows, height);

  const cv::Mat mask = foregroundMask(image);
  const cv::Point2d centroid = maskCentroid(mask);
  EXPECT_NEAR(centroid.x, 0.5 * width, 0.02 * width);
  EXPECT_NEAR(centroid.y, 0.5 * height, 0.02 * height);

  const double radius = projectedSphereRadius(camera, 1.0, width, height);
  // The framing leaves a 5% margin on the shorter side.
  EXPECT_NEAR(radius, 0.5 * height / 1.05, 0.02 * height);
  const double expected = kPi * radius * radius / (width * height);
  EXPECT_NEAR(maskFraction(mask), expected, 0.02 * expected);

  const double centre = luma(image.at<cv::Vec3b>(height / 2, width / 2));
  const double rim =
      luma(image.at<cv::Vec3b>(height / 2, static_cast<int>(width / 2 + 0.93 * radius)));
  EXPECT_GT(centre, rim + 40.0) << "centre " << centre << ", rim " << rim;
  // A grey surface under the headlight: bright in the middle but not blown out to white.
  EXPECT_GT(centre, 170.0);
  EXPECT_LT(centre, 255.0);
}

TEST_P(RendererTest, CubeSeenFromIsoShowsThreeOfItsSixFaceColours) {
  Mesh cube = unitCubeMesh();
  // Pure hues, one per outward normal, found from the geometry rather than the face order.
  const std::array<Rgb, 6> colors = {Rgb(1, 0, 0), Rgb(0, 1, 0), Rgb(0, 0, 1),
                                     Rgb(1, 1, 0), Rgb(1, 0, 1), Rgb(0, 1, 1)};
  auto faceIndex = [](const Eigen::Vector3d& n) {
    Eigen::Index axis = 0;
    n.cwiseAbs().maxCoeff(&axis);
    return static_cast<int>(2 * axis + (n[axis] > 0 ? 1 : 0));  // -x +x -y +y -z +z
  };
  cube.face_colors.resize(cube.triangles.rows(), 3);
  for (Eigen::Index f = 0; f < cube.triangles.rows(); ++f) {
    const Eigen::Vector3d a = cube.vertices.row(cube.triangles(f, 0));
    const Eigen::Vector3d b = cube.vertices.row(cube.triangles(f, 1));
    const Eigen::Vector3d c = cube.vertices.row(cube.triangles(f, 2));
    cube.face_colors.row(f) =
        colors[static_cast<size_t>(faceIndex((b - a).cross(c - a)))].transpose();
  }
  cube.vertex_normals.resize(0, 3);
  cube.shading = Shading::kFlat;
  Scene scene;
  scene.meshes.push_back(cube);
  Renderer renderer(context());
  const cv::Mat image = renderer.render(scene, Camera::framing(scene).setView("iso"), 320, 320);
  saveForInspection("cube_iso_" + suffix(), image);

  // Classify each foreground pixel by the nearest pure hue (chromaticity, so shading does not
  // matter).
  const cv::Mat mask = foregroundMask(image);
  std::array<int, 6> counts{};
  int total = 0;
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      if (!mask.at<unsigned char>(y, x)) continue;
      const cv::Vec3b& p = image.at<cv::Vec3b>(y, x);
      const Eigen::Vector3d rgb(p[2], p[1], p[0]);
      if (rgb.sum() < 30) continue;
      const Eigen::Vector3d chroma = rgb / rgb.sum();
      int best = 0;
      double best_distance = 1e9;
      for (int k = 0; k < 6; ++k) {
        const Eigen::Vector3d target =
            colors[static_cast<size_t>(k)].cast<double>() / colors[static_cast<size_t>(k)].sum();
        const double distance = (chroma - target).norm();
        if (distance < best_distance) {
          best_distance = distance;
          best = k;
        }
      }
      ++counts[static_cast<size_t>(best)];
      ++total;
    }
  }
  ASSERT_GT(total, 1000);
  // "iso" looks from front (-y) + right (+x) + up (+z): faces +x, -y and +z face the eye.
  for (int k : {1, 2, 5}) EXPECT_GT(counts[static_cast<size_t>(k)], 0.2 * total) << "face " << k;
  for (int k : {0, 3, 4}) EXPECT_LT(counts[static_cast<size_t>(k)], 0.01 * total) << "face " << k;
}

TEST_P(RendererTest, SameInputGivesTheSameBytes) {
  Scene scene = unitSphereScene();
  scene.meshes[0].wireframe_width = 1.5f;
  scene.spheres.push_back({Eigen::Vector3d(1.2, 0, 0.5), 0.2, Rgb(0.9f, 0.2f, 0.1f)});
  scene.segments.push_back({Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(1, 1, 1), 3.0,
                            WidthUnit::kPixels, Rgb(0, 0, 0)});
  scene.points.push_back({Eigen::Vector3d(0, -1.1, 0), 9.0, Rgb(0, 0.5f, 0)});
  Mesh shell = unitSphereMesh(2);
  shell.vertices *= 1.4;
  shell.opacity = 0.3f;
  scene.meshes.push_back(shell);
  const Camera camera = Camera::framing(scene).orbit(20, 10);
  Renderer first(context());
  const cv::Mat a = first.render(scene, camera, 256, 192);
  const cv::Mat b = first.render(scene, camera, 256, 192);
  Renderer second(context());
  const cv::Mat c = second.render(scene, camera, 256, 192);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(a, c, cv::NORM_INF), 0.0);
}

TEST_P(RendererTest, ReusedFiftyTimesAtAlternatingSizesKeepsWorking) {
  Renderer renderer(context());
  const Scene scene = unitSphereScene(Rgb(0.3f, 0.5f, 0.9f));
  const std::array<cv::Size, 2> sizes = {cv::Size(320, 240), cv::Size(200, 300)};
  size_t resident_at_ten = 0;
  for (int i = 0; i < 50; ++i) {
    const cv::Size size = sizes[static_cast<size_t>(i % 2)];
    const Camera camera = Camera().orbit(7.0 * i, 0.0);
    const cv::Mat image = renderer.render(scene, camera, size.width, size.height);
    ASSERT_EQ(image.size(), size) << "render " << i;
    const cv::Mat mask = foregroundMask(image);
    const cv::Point2d centroid = maskCentroid(mask);
    ASSERT_NEAR(centroid.x, 0.5 * size.width, 0.02 * size.width) << "render " << i;
    ASSERT_NEAR(centroid.y, 0.5 * size.height, 0.02 * size.height) << "render " << i;
    const double radius = projectedSphereRadius(camera, 1.0, size.width, size.height);
    const double expected = kPi * radius * radius / size.area();
    ASSERT_NEAR(maskFraction(mask), expected, 0.03 * expected) << "render " << i;
    if (i == 10) resident_at_ten = residentBytes();
  }
  // Forty more renders of the same two sizes must not keep allocating. (AddressSanitizer holds
  // freed memory in quarantine, so there the resident size says nothing; LeakSanitizer checks.)
#ifndef __SANITIZE_ADDRESS__
  EXPECT_LT(residentBytes(), resident_at_ten + 32u * 1024u * 1024u);
#else
  (void)resident_at_ten;
#endif
}

TEST_P(RendererTest, BackgroundOptionAndNoAntiAliasing) {
  RendererOptions options;
  options.background = Rgb(0.0f, 0.0f, 0.2f);
  options.samples = 1;
  Renderer renderer(context(), options);
  const cv::Mat image = renderer.render(unitSphereScene(), Camera(), 64, 64);
  EXPECT_EQ(image.at<cv::Vec3b>(0, 0), cv::Vec3b(51, 0, 0));
  renderer.setBackground(Rgb(1.0f, 1.0f, 1.0f));
  EXPECT_EQ(renderer.render(unitSphereScene(), Camera(), 64, 64).at<cv::Vec3b>(0, 0),
            cv::Vec3b(255, 255, 255));
}

// Multisampling leaves intermediate colours along a silhouette; one sample leaves none.
TEST_P(RendererTest, MultisamplingSmoothsEdges) {
  Scene scene = unitSphereScene(Rgb(0.0f, 0.0f, 0.0f));
  auto edgeLevels = [&](int samples) {
    RendererOptions options;
    options.samples = samples;
    Renderer renderer(context(), options);
    const cv::Mat image = renderer.render(scene, Camera(), 128, 128);
    int intermediate = 0;
    for (int y = 0; y < image.rows; ++y) {
      for (int x = 0; x < image.cols; ++x) {
        const int g = image.at<cv::Vec3b>(y, x)[1];
        if (g > 80 && g < 220) ++intermediate;
      }
    }
    return intermediate;
  };
  EXPECT_EQ(edgeLevels(1), 0);
  EXPECT_GT(edgeLevels(4), 100);
}

TEST_P(RendererTest, EveryPrimitiveShowsItsColour) {
  Scene scene;
  Mesh ground = unitCubeMesh();
  ground.vertices.col(2) *= 0.05;
  ground.vertices.col(2).array() -= 0.6;
  ground.vertices.leftCols(2) *= 2.0;
  ground.vertex_normals.resize(0, 3);
  ground.shading = Shading::kFlat;
  ground.wireframe_width = 1.0f;
  scene.meshes.push_back(ground);
  scene.spheres.push_back({Eigen::Vector3d(-0.6, 0.0, 0.0), 0.25, Rgb(1, 0, 0)});
  Arrow arrow;
  arrow.origin = Eigen::Vector3d(0.2, 0.0, -0.55);
  arrow.direction = Eigen::Vector3d::UnitZ();
  arrow.length = 0.9;
  arrow.color = Rgb(0, 0, 1);
  arrow.shaft_radius = 0.04;
  scene.arrows.push_back(arrow);
  scene.segments.push_back({Eigen::Vector3d(-0.9, -0.5, 0.6), Eigen::Vector3d(0.9, -0.5, 0.6), 0.08,
                            WidthUnit::kWorld, Rgb(0, 1, 0)});
  scene.segments.push_back({Eigen::Vector3d(-0.9, -0.5, 0.8), Eigen::Vector3d(0.9, -0.5, 0.8), 4.0,
                            WidthUnit::kPixels, Rgb(1, 0, 1)});
  scene.points.push_back({Eigen::Vector3d(0.7, -0.5, 0.0), 14.0, Rgb(0, 1, 1)});
  ParallelGripper gripper;
  gripper.p = Eigen::Vector3d(0.65, 0.3, 0.3);
  gripper.q = Eigen::Vector3d(0.95, 0.3, 0.3);
  gripper.approach = -Eigen::Vector3d::UnitZ();
  gripper.finger_width = 0.08;
  gripper.finger_depth = 0.2;
  gripper.color = Rgb(1, 0.6f, 0);
  scene.grippers.push_back(gripper);
  Renderer renderer(context());
  const Camera camera = Camera::framing(scene).setView("front").orbit(15, 20);
  const cv::Mat image = renderer.render(scene, camera, 480, 360);
  saveForInspection("primitives_" + suffix(), image);

  // Count pixels whose chromaticity is near each pure colour.
  auto countNear = [&](const Rgb& color) {
    int n = 0;
    const Eigen::Vector3d target = color.cast<double>() / color.sum();
    for (int y = 0; y < image.rows; ++y) {
      for (int x = 0; x < image.cols; ++x) {
        const cv::Vec3b& p = image.at<cv::Vec3b>(y, x);
        const Eigen::Vector3d rgb(p[2], p[1], p[0]);
        if (rgb.sum() < 60) continue;
        if ((rgb / rgb.sum() - target).norm() < 0.08) ++n;
      }
    }
    return n;
  };
  EXPECT_GT(countNear(Rgb(1, 0, 0)), 300) << "sphere";
  EXPECT_GT(countNear(Rgb(0, 0, 1)), 150) << "arrow";
  EXPECT_GT(countNear(Rgb(0, 1, 0)), 300) << "world-width segment";
  EXPECT_GT(countNear(Rgb(1, 0, 1)), 300) << "pixel-width segment";
  EXPECT_GT(countNear(Rgb(0, 1, 1)), 80) << "point";
  EXPECT_GT(countNear(Rgb(1, 0.6f, 0)), 200) << "gripper";

  // The point is a disc of 14 px diameter at its projected position.
  const ScreenPoint point = camera.project(scene.points[0].position, 480, 360);
  const cv::Vec3b& at_point =
      image.at<cv::Vec3b>(static_cast<int>(point.pixel.y()), static_cast<int>(point.pixel.x()));
  EXPECT_LT(at_point[2], 60);
  EXPECT_GT(at_point[1], 150);
  EXPECT_GT(at_point[0], 150);
}

TEST_P(RendererTest, TransparentOverlayShowsWhatIsBehind) {
  Scene scene = unitSphereScene(Rgb(0.9f, 0.1f, 0.1f));
  Mesh shell = unitSphereMesh(3);
  shell.vertices *= 1.3;
  shell.color = Rgb(0.1f, 0.1f, 0.9f);
  shell.opacity = 0.35f;
  scene.meshes.push_back(shell);
  Renderer renderer(context());
  const cv::Mat image = renderer.render(scene, Camera::framing(scene), 200, 200);
  saveForInspection("transparent_" + suffix(), image);
  const cv::Vec3b centre = image.at<cv::Vec3b>(100, 100);
  EXPECT_GT(centre[2], centre[1] + 40) << "the red sphere shows through";
  EXPECT_GT(centre[0], centre[1] + 20) << "tinted by the blue shell";
  // Outside the inner sphere but inside the shell: blue over white.
  const cv::Vec3b ring = image.at<cv::Vec3b>(100, 100 + 85);
  EXPECT_GT(ring[0], ring[2] + 20);
  EXPECT_GT(ring[1], 100) << "the white background shows through";
}

TEST_P(RendererTest, RejectsMalformedScenesAndSizes) {
  Renderer renderer(context());
  Scene scene = unitSphereScene();
  EXPECT_THROW(renderer.render(scene, Camera(), 0, 10), std::invalid_argument);
  scene.meshes[0].triangles(0, 0) = 100000;
  EXPECT_THROW(renderer.render(scene, Camera(), 10, 10), std::invalid_argument);
  scene = unitSphereScene();
  scene.meshes[0].face_colors = Colors::Ones(3, 3);
  EXPECT_THROW(renderer.render(scene, Camera(), 10, 10), std::invalid_argument);
  scene = unitSphereScene();
  scene.spheres.push_back({Eigen::Vector3d(NAN, 0, 0), 1.0, Rgb::Ones()});
  EXPECT_THROW(renderer.render(scene, Camera(), 10, 10), std::invalid_argument);
  // Still fine afterwards.
  EXPECT_EQ(renderer.render(unitSphereScene(), Camera(), 10, 10).cols, 10);
  RendererOptions options;
  options.samples = 64;
  EXPECT_THROW(Renderer(context(), options), std::invalid_argument);
}

// Camera::project is what callers use to put labels next to 3D points: it must agree with
// where the renderer draws them, including the row order of the image.
TEST_P(RendererTest, ProjectAgreesWithWhereGlyphsAreDrawn) {
  Scene scene;
  const std::array<Eigen::Vector3d, 4> centers = {
      Eigen::Vector3d(0.8, 0.1, 0.6), Eigen::Vector3d(-0.7, 0.3, -0.5),
      Eigen::Vector3d(0.2, -0.9, -0.4), Eigen::Vector3d(-0.3, 0.2, 0.9)};
  const std::array<Rgb, 4> colors = {Rgb(1, 0, 0), Rgb(0, 0.8f, 0), Rgb(0, 0, 1), Rgb(1, 0, 1)};
  for (size_t i = 0; i < centers.size(); ++i)
    scene.spheres.push_back({centers[i], 0.08, colors[i]});
  const Camera camera = Camera(Eigen::Vector3d::Zero(), 1.2).orbit(25, 15);
  Renderer renderer(context());
  const cv::Mat image = renderer.render(scene, camera, 360, 240);
  saveForInspection("projection_" + suffix(), image);
  for (size_t i = 0; i < centers.size(); ++i) {
    const ScreenPoint p = camera.project(centers[i], 360, 240);
    ASSERT_GT(p.depth, 0.0);
    const cv::Vec3b& pixel =
        image.at<cv::Vec3b>(static_cast<int>(p.pixel.y()), static_cast<int>(p.pixel.x()));
    const Eigen::Vector3d rgb(pixel[2], pixel[1], pixel[0]);
    const Eigen::Vector3d expected = colors[i].cast<double>();
    EXPECT_GT(rgb.normalized().dot(expected.normalized()), 0.97)
        << "sphere " << i << ": " << rgb.transpose();
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, RendererTest, ::testing::ValuesIn(testing::builtBackends()),
                         [](const ::testing::TestParamInfo<Backend>& param) {
                           return std::string(backendName(param.param));
                         });

// Both backends are Mesa here; the pictures must agree up to rasteriser differences.
TEST(RendererBackends, EglRendersTheSameSphereAsOsMesa) {
  if (!isBackendBuilt(Backend::kOsMesa)) GTEST_SKIP() << "built without OSMesa";
  Scene scene = unitSphereScene(Rgb(0.7f, 0.5f, 0.3f));
  scene.meshes[0].wireframe_width = 1.0f;
  const Camera camera = Camera().orbit(30, 15);
  Renderer os_mesa(sharedContext(Backend::kOsMesa));
  Renderer egl(sharedContext(Backend::kEgl));
  const cv::Mat a = os_mesa.render(scene, camera, 256, 256);
  const cv::Mat b = egl.render(scene, camera, 256, 256);
  cv::Mat difference;
  cv::absdiff(a, b, difference);
  EXPECT_LT(cv::mean(difference)[0], 0.5);
  cv::Mat gray;
  cv::extractChannel(difference, gray, 1);
  EXPECT_LT(cv::countNonZero(gray > 16), static_cast<int>(0.002 * gray.total()));
}

}  // namespace
}  // namespace dk::render
