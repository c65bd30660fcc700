#include "render/scene/camera.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

namespace dk::render {
namespace {

constexpr double kPi = 3.14159265358979323846;

void expectVector(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected,
                  const std::string& what) {
  EXPECT_LT((actual - expected).norm(), 1e-9) << what << ": " << actual.transpose();
}

TEST(Camera, NamedViewsLookFromTheirSide) {
  Camera camera;
  const struct {
    const char* name;
    Eigen::Vector3d to_eye;
    Eigen::Vector3d up;
  } views[] = {
      {"front", -Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()},
      {"back", Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()},
      {"right", Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ()},
      {"left", -Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ()},
      {"top", Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY()},
      {"bottom", -Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitY()},
      {"iso", Eigen::Vector3d(1, -1, 1).normalized(), Eigen::Vector3d(-1, 1, 2).normalized()},
  };
  for (const auto& view : views) {
    camera.setView(view.name);
    expectVector(-camera.direction(), view.to_eye, view.name);
    expectVector(camera.up(), view.up, std::string(view.name) + " up");
  }
  EXPECT_EQ(Camera::viewNames().size(), 7u);
  EXPECT_THROW(camera.setView("sideways"), std::invalid_argument);
}

TEST(Camera, RightOfTheFrontViewIsRightOnTheImage) {
  const Camera camera = Camera().setView("front");
  const ScreenPoint right = camera.project(Eigen::Vector3d(0.5, 0, 0), 200, 100);
  const ScreenPoint up = camera.project(Eigen::Vector3d(0, 0, 0.5), 200, 100);
  EXPECT_GT(right.pixel.x(), 100.0);
  EXPECT_NEAR(right.pixel.y(), 50.0, 1e-9);
  EXPECT_LT(up.pixel.y(), 50.0);
}

TEST(Camera, OrbitTurnsAndTilts) {
  Camera camera = Camera().setView("front");
  camera.orbit(90, 0);
  expectVector(-camera.direction(), Eigen::Vector3d::UnitX(), "front + 90 = right");
  camera.orbit(-180, 0);
  expectVector(-camera.direction(), -Eigen::Vector3d::UnitX(), "then - 180 = left");
  camera.setView("front").orbit(0, 30);
  expectVector(-camera.direction(), Eigen::Vector3d(0, -std::cos(kPi / 6), std::sin(kPi / 6)),
               "30 degrees up");
  camera.orbit(0, 200);  // clamped short of the pole
  EXPECT_NEAR(-camera.direction().z(), std::sin(89.9 * kPi / 180), 1e-9);
  camera.setView("top").orbit(0, -90);
  expectVector(-camera.direction(), -Eigen::Vector3d::UnitY(), "down from the top lands in front");
}

TEST(Camera, LookAlongAndItsErrors) {
  Camera camera;
  camera.lookAlong(Eigen::Vector3d(0, 0, -2), Eigen::Vector3d(0, 3, 1));
  expectVector(camera.direction(), -Eigen::Vector3d::UnitZ(), "direction");
  expectVector(camera.up(), Eigen::Vector3d::UnitY(), "up made orthogonal");
  EXPECT_THROW(camera.lookAlong(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitY()),
               std::invalid_argument);
  EXPECT_THROW(camera.lookAlong(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ()),
               std::invalid_argument);
  EXPECT_THROW(Camera(Eigen::Vector3d::Zero(), 0.0), std::invalid_argument);
  EXPECT_THROW(Camera(Eigen::Vector3d::Zero(), NAN), std::invalid_argument);
  EXPECT_THROW(camera.setMargin(0.0), std::invalid_argument);
  EXPECT_THROW(camera.distance(0, 10), std::invalid_argument);
}

// Project the silhouette of the framed sphere: its points touch the nearer image border, less
// the margin, for both landscape and portrait images.
TEST(Camera, FramedSphereTouchesTheNearerBorder) {
  const Eigen::Vector3d center(1.0, 2.0, -3.0);
  const double radius = 0.5;
  Camera camera(center, radius);
  camera.setMargin(1.0).orbit(33, 12);
  for (const auto& [width, height] : {std::pair{400, 300}, std::pair{300, 500}}) {
    const double d = camera.distance(width, height);
    const Eigen::Vector3d eye = camera.eye(width, height);
    EXPECT_NEAR((eye - center).norm(), d, 1e-9);
    // A silhouette point: on the sphere, where the line from the eye grazes it.
    const Eigen::Vector3d side =
        width < height ? camera.direction().cross(camera.up()) : camera.up();
    const double alpha = std::asin(radius / d);
    const Eigen::Vector3d to_tangent =
        (std::cos(alpha) * camera.direction() + std::sin(alpha) * side).normalized();
    const Eigen::Vector3d tangent = eye + std::sqrt(d * d - radius * radius) * to_tangent;
    EXPECT_NEAR((tangent - center).norm(), radius, 1e-9);
    const ScreenPoint p = camera.project(tangent, width, height);
    if (width < height) {
      EXPECT_NEAR(p.pixel.x(), width, 1e-6);
    } else {
      EXPECT_NEAR(p.pixel.y(), 0.0, 1e-6);
    }
    const ScreenPoint c = camera.project(center, width, height);
    EXPECT_NEAR(c.pixel.x(), 0.5 * width, 1e-9);
    EXPECT_NEAR(c.pixel.y(), 0.5 * height, 1e-9);
    EXPECT_NEAR(c.depth, d, 1e-9);
    const Eigen::Vector2d range = camera.clipRange(width, height);
    EXPECT_LT(range[0], d - radius);
    EXPECT_GT(range[1], d + radius);
    EXPECT_LT(camera.project(eye - camera.direction(), width, height).depth, 0.0) << "behind";
  }
}

TEST(Camera, FramingCoversTheScene) {
  Scene scene;
  scene.spheres.push_back({Eigen::Vector3d(10, 0, 0), 1.0, Rgb::Ones()});
  scene.points.push_back({Eigen::Vector3d(14, 0, 0), 4.0, Rgb::Zero()});
  const Camera camera = Camera::framing(scene);
  EXPECT_NEAR(camera.center().x(), 11.5, 1e-9);
  EXPECT_NEAR(camera.radius(), 2.5, 1e-9);
  const Camera empty = Camera::framing(Scene{});
  EXPECT_EQ(empty.radius(), 1.0);
}

TEST(Camera, WorldAxesRedefineTheNamedViews) {
  Camera camera;
  camera.setWorldAxes(Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()).setView("front");
  expectVector(-camera.direction(), Eigen::Vector3d::UnitZ(), "y-up front");
  camera.setView("right");
  expectVector(-camera.direction(), Eigen::Vector3d::UnitX(), "y-up right");
  EXPECT_THROW(camera.setWorldAxes(Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitY()),
               std::invalid_argument);
}

}  // namespace
}  // namespace dk::render
