#include "render/scene/camera.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace dk::render {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxElevationDegrees = 89.9;

double radians(double degrees) { return degrees * kPi / 180.0; }

void checkSize(int width, int height) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("camera: image size must be positive, got " +
                                std::to_string(width) + "x" + std::to_string(height));
  }
}

// Rodrigues' rotation of v about the unit axis k by angle (radians).
Eigen::Vector3d rotate(const Eigen::Vector3d& v, const Eigen::Vector3d& k, double angle) {
  return v * std::cos(angle) + k.cross(v) * std::sin(angle) +
         k * k.dot(v) * (1.0 - std::cos(angle));
}

}  // namespace

Camera::Camera() : Camera(Eigen::Vector3d::Zero(), 1.0) {}

Camera::Camera(const Eigen::Vector3d& center, double radius) : center_(center), radius_(radius) {
  if (!center.allFinite() || !std::isfinite(radius) || !(radius > 0.0)) {
    throw std::invalid_argument("camera: the framed sphere needs a finite centre and radius > 0");
  }
  setView("iso");
}

Camera Camera::framing(const Scene& scene) {
  const BoundingSphere bounds = boundingSphere(scene);
  // A single point (or nothing) has no size to frame; radius 1 keeps the camera usable.
  const double radius = bounds.radius > 0.0 ? bounds.radius : 1.0;
  return Camera(bounds.center, radius);
}

std::vector<std::string_view> Camera::viewNames() {
  return {"front", "back", "left", "right", "top", "bottom", "iso"};
}

Camera& Camera::setWorldAxes(const Eigen::Vector3d& up, const Eigen::Vector3d& front) {
  const Eigen::Vector3d unit_up = up.normalized();
  const Eigen::Vector3d orthogonal_front = front - front.dot(unit_up) * unit_up;
  if (!(up.norm() > 0.0) || !(orthogonal_front.norm() > 1e-9 * front.norm()) ||
      !unit_up.allFinite()) {
    throw std::invalid_argument("camera: world up and front must be non-zero and not parallel");
  }
  worldUp_ = unit_up;
  worldFront_ = orthogonal_front.normalized();
  return *this;
}

Camera& Camera::setView(std::string_view name) {
  // Directions from the centre to the eye, and the image's up, for each named view.
  const Eigen::Vector3d& up = worldUp_;
  const Eigen::Vector3d& front = worldFront_;
  // Seen from the front, the world's right is (view direction) x up = (-front) x up.
  const Eigen::Vector3d right = (-front).cross(up);
  Eigen::Vector3d to_eye;
  Eigen::Vector3d image_up = up;
  if (name == "front") {
    to_eye = front;
  } else if (name == "back") {
    to_eye = -front;
  } else if (name == "right") {
    to_eye = right;
  } else if (name == "left") {
    to_eye = -right;
  } else if (name == "top") {
    to_eye = up;
    image_up = -front;
  } else if (name == "bottom") {
    to_eye = -up;
    image_up = front;
  } else if (name == "iso") {
    to_eye = (front + right + up).normalized();
  } else {
    throw std::invalid_argument("camera: unknown view '" + std::string(name) +
                                "' (front, back, left, right, top, bottom, iso)");
  }
  return lookAlong(-to_eye, image_up);
}

Camera& Camera::orbit(double azimuth_degrees, double elevation_degrees) {
  Eigen::Vector3d to_eye = -direction_;
  to_eye = rotate(to_eye, worldUp_, radians(azimuth_degrees));
  Eigen::Vector3d image_up = rotate(up_, worldUp_, radians(azimuth_degrees));

  const double elevation = std::asin(std::clamp(to_eye.dot(worldUp_), -1.0, 1.0));
  // The heading on the horizon; straight above or below it is undefined, so take it from the
  // image's up, which points away from the viewer's side there.
  Eigen::Vector3d heading = to_eye - to_eye.dot(worldUp_) * worldUp_;
  if (heading.norm() < 1e-9) heading = -to_eye.dot(worldUp_) * image_up;
  heading.normalize();
  const double target = std::clamp(elevation + radians(elevation_degrees),
                                   -radians(kMaxElevationDegrees), radians(kMaxElevationDegrees));
  to_eye = std::cos(target) * heading + std::sin(target) * worldUp_;
  return lookAlong(-to_eye, worldUp_);
}

Camera& Camera::lookAlong(const Eigen::Vector3d& direction, const Eigen::Vector3d& up) {
  if (!(direction.norm() > 0.0) || !direction.allFinite() || !up.allFinite()) {
    throw std::invalid_argument("camera: view direction must be finite and non-zero");
  }
  const Eigen::Vector3d d = direction.normalized();
  const Eigen::Vector3d orthogonal_up = up - up.dot(d) * d;
  if (!(orthogonal_up.norm() > 1e-9 * std::max(1.0, up.norm()))) {
    throw std::invalid_argument("camera: up must be non-zero and not parallel to the direction");
  }
  direction_ = d;
  up_ = orthogonal_up.normalized();
  return *this;
}

Camera& Camera::setMargin(double margin) {
  if (!(margin > 0.0) || !std::isfinite(margin)) {
    throw std::invalid_argument("camera: margin must be > 0");
  }
  margin_ = margin;
  return *this;
}

double Camera::distance(int width, int height) const {
  checkSize(width, height);
  // The sphere fits where its tangent cone's half angle equals the narrower half field of view.
  const double half_y = 0.5 * radians(kFovYDegrees);
  const double aspect = static_cast<double>(width) / height;
  const double half_x = std::atan(std::tan(half_y) * aspect);
  return radius_ * margin_ / std::sin(std::min(half_x, half_y));
}

Eigen::Vector3d Camera::eye(int width, int height) const {
  return center_ - distance(width, height) * direction_;
}

Eigen::Matrix4d Camera::viewMatrix(int width, int height) const {
  const Eigen::Vector3d e = eye(width, height);
  const Eigen::Vector3d right = direction_.cross(up_);
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.block<1, 3>(0, 0) = right.transpose();
  view.block<1, 3>(1, 0) = up_.transpose();
  view.block<1, 3>(2, 0) = -direction_.transpose();
  view(0, 3) = -right.dot(e);
  view(1, 3) = -up_.dot(e);
  view(2, 3) = direction_.dot(e);
  return view;
}

Eigen::Vector2d Camera::clipRange(int width, int height) const {
  const double d = distance(width, height);
  // A far/near ratio near 100 keeps 24-bit depth precise; glyphs may reach a few radii beyond
  // the framed sphere (arrows, grippers), so far leaves room behind it.
  return {d / 20.0, d + 5.0 * radius_ * margin_};
}

Eigen::Matrix4d Camera::projectionMatrix(int width, int height) const {
  const Eigen::Vector2d range = clipRange(width, height);
  const double n = range[0];
  const double f = range[1];
  const double t = 1.0 / std::tan(0.5 * radians(kFovYDegrees));
  const double aspect = static_cast<double>(width) / height;
  Eigen::Matrix4d projection = Eigen::Matrix4d::Zero();
  projection(0, 0) = t / aspect;
  projection(1, 1) = t;
  projection(2, 2) = (f + n) / (n - f);
  projection(2, 3) = 2.0 * f * n / (n - f);
  projection(3, 2) = -1.0;
  return projection;
}

ScreenPoint Camera::project(const Eigen::Vector3d& p_world, int width, int height) const {
  const Eigen::Vector4d p_view = viewMatrix(width, height) * p_world.homogeneous();
  const Eigen::Vector4d clip = projectionMatrix(width, height) * p_view;
  ScreenPoint result;
  result.depth = -p_view.z();
  const double x = clip.x() / clip.w();
  const double y = clip.y() / clip.w();
  result.pixel = {0.5 * (x + 1.0) * width, 0.5 * (1.0 - y) * height};
  return result;
}

}  // namespace dk::render
