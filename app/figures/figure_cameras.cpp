#include "app/figures/figure_cameras.h"

#include <algorithm>
#include <cmath>

namespace dk {

namespace {

using Vec3 = Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;

}  // namespace

render::Camera objectCamera(const ObjectDisplay& d) {
  render::Camera camera(d.frame.center, d.frame.radius);
  camera.setWorldAxes(d.axes.up, d.axes.front);
  camera.setView("iso");
  return camera;
}

render::Camera oppositeCamera(const ObjectDisplay& d) {
  render::Camera camera = objectCamera(d);
  const Vec3 direction = -camera.direction();
  camera.lookAlong(direction, d.axes.up);
  return camera;
}

render::Camera sphereCamera(const ObjectDisplay& d, bool opposite, double radius) {
  render::Camera camera(Vec3::Zero(), radius);
  camera.setWorldAxes(d.axes.up, d.axes.front);
  camera.setView("iso");
  if (opposite) {
    const Vec3 direction = -camera.direction();
    camera.lookAlong(direction, d.axes.up);
  }
  return camera;
}

Vec3 imageUpFor(const Vec3& direction, const ViewAxes& axes) {
  const Vec3 dir = direction.normalized();
  return std::abs(dir.dot(axes.up.normalized())) < 0.95 ? axes.up : axes.front;
}

// Perspective: a point nearer the eye needs more room, so each point asks for the distance at
// which it meets the edge of the (padded) field of view.
double fittingDistance(const Vec3& center, const Vec3& direction, const Vec3& up,
                       const render::Points& points, int width, int height, double padding) {
  const Vec3 right = direction.cross(up);
  const double tan_y =
      std::tan(0.5 * render::Camera::kFovYDegrees * kPi / 180.0) * (1 - 2 * padding);
  const double tan_x = tan_y * width / height;
  double distance = 0;
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const Vec3 r = points.row(i).transpose() - center;
    const double z = r.dot(direction);
    distance =
        std::max({distance, std::abs(r.dot(right)) / tan_x - z, std::abs(r.dot(up)) / tan_y - z});
  }
  return distance;
}

double radiusForDistance(double distance, int width, int height, double margin) {
  const double half_y = 0.5 * render::Camera::kFovYDegrees * kPi / 180.0;
  const double half_x = std::atan(std::tan(half_y) * width / height);
  return distance * std::sin(std::min(half_x, half_y)) / margin;
}

render::Camera fitCamera(const render::Camera& camera, const render::Points& points, int width,
                         int height, double padding) {
  if (points.rows() == 0 || width < 1 || height < 1) return camera;
  const Vec3 dir = camera.direction();
  const Vec3 up = camera.up();
  const Vec3 right = dir.cross(up);
  const Vec3 c0 = camera.center();
  // Centre the points' extent across the view, then back off until the farthest-out point
  // fits its half field of view.
  double x_lo = 1e300, x_hi = -1e300, y_lo = 1e300, y_hi = -1e300, z_lo = 1e300;
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const Vec3 r = points.row(i).transpose() - c0;
    x_lo = std::min(x_lo, r.dot(right));
    x_hi = std::max(x_hi, r.dot(right));
    y_lo = std::min(y_lo, r.dot(up));
    y_hi = std::max(y_hi, r.dot(up));
    z_lo = std::min(z_lo, r.dot(dir));
  }
  const Vec3 center = c0 + 0.5 * (x_lo + x_hi) * right + 0.5 * (y_lo + y_hi) * up;
  double distance = fittingDistance(center, dir, up, points, width, height, padding);
  // Keep the eye in front of every point, with room for the near plane.
  distance = std::max(distance, 1.2 * (-z_lo + 1e-6));
  if (!(distance > 0)) return camera;
  render::Camera fitted(center, radiusForDistance(distance, width, height, camera.margin()));
  fitted.setMargin(camera.margin());
  fitted.lookAlong(dir, up);
  return fitted;
}

}  // namespace dk
