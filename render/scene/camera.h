// A perspective camera that frames a sphere: named views, orbiting, and projection to pixels.
#pragma once

#include <Eigen/Core>
#include <string_view>
#include <vector>

#include "render/scene/scene.h"

namespace dk::render {

/// A world point seen by a camera.
struct ScreenPoint {
  Eigen::Vector2d pixel;  ///< image coordinates: x right, y down, pixel (0, 0) covers [0, 1)^2
  double depth = 0.0;     ///< distance in front of the eye along the view axis; <= 0 is behind
};

/// Perspective camera aimed at the centre of a sphere and pulled back until the sphere fits
/// the image (with a margin) whatever the aspect ratio. A value type; setters chain.
///
/// Named views assume world axes: `up` (default +z) and `front`, the direction from the centre
/// towards a viewer of the "front" view (default -y). "right" looks from that viewer's right
/// (+x by default); "top" looks down with the front at the bottom of the image; "iso" looks from
/// front + right + up, so a cube shows its front, right and top faces.
class Camera {
 public:
  /// Vertical field of view of every camera, degrees.
  static constexpr double kFovYDegrees = 30.0;

  /// Frames the unit sphere at the origin, "iso" view.
  Camera();
  /// Frames the sphere (`center`, world frame; `radius` world units), "iso" view. Throws
  /// std::invalid_argument unless the radius is > 0 and everything is finite.
  Camera(const Eigen::Vector3d& center, double radius);
  /// Frames boundingSphere(scene) ("iso" view); an empty or point-like scene gets radius 1.
  static Camera framing(const Scene& scene);

  /// The names setView accepts: front, back, left, right, top, bottom, iso.
  static std::vector<std::string_view> viewNames();

  /// Sets the world axes the named views and orbit refer to (unit vectors are not required;
  /// `front` is made orthogonal to `up`). Keeps the current view direction. Throws
  /// std::invalid_argument if either is zero or they are parallel.
  Camera& setWorldAxes(const Eigen::Vector3d& up, const Eigen::Vector3d& front);
  /// Looks from the named side; throws std::invalid_argument for an unknown name.
  Camera& setView(std::string_view name);
  /// Moves the eye around the centre: azimuth about the world up axis (positive turns from the
  /// front view towards the right view), then elevation towards up; elevation stays within
  /// +-89.9 degrees of the horizon.
  Camera& orbit(double azimuth_degrees, double elevation_degrees);
  /// Looks along `direction` (from the eye towards the centre) with `up` towards the top of the
  /// image; throws std::invalid_argument if either is zero or they are parallel.
  Camera& lookAlong(const Eigen::Vector3d& direction, const Eigen::Vector3d& up);
  /// Scales the framed radius: 1 makes the sphere touch the nearer image border; default 1.05.
  /// Throws std::invalid_argument unless > 0.
  Camera& setMargin(double margin);

  /// The framed sphere's centre, world frame.
  const Eigen::Vector3d& center() const { return center_; }
  /// The framed sphere's radius, world units.
  double radius() const { return radius_; }
  /// Unit view direction, from the eye towards the centre, world frame.
  const Eigen::Vector3d& direction() const { return direction_; }
  /// Unit vector towards the top of the image, world frame, orthogonal to direction().
  const Eigen::Vector3d& up() const { return up_; }
  /// The margin setMargin set.
  double margin() const { return margin_; }

  /// Eye-to-centre distance for an image of this size, world units.
  double distance(int width, int height) const;
  /// Eye position for an image of this size, world frame.
  Eigen::Vector3d eye(int width, int height) const;
  /// World -> view transform (OpenGL convention: the camera looks along -z, y up).
  Eigen::Matrix4d viewMatrix(int width, int height) const;
  /// View -> clip transform (OpenGL convention, depth in [-1, 1]).
  Eigen::Matrix4d projectionMatrix(int width, int height) const;
  /// Near and far clipping distances for an image of this size, world units.
  Eigen::Vector2d clipRange(int width, int height) const;
  /// Where `p_world` lands on a width x height image, for placing labels next to 3D points.
  ScreenPoint project(const Eigen::Vector3d& p_world, int width, int height) const;

 private:
  Eigen::Vector3d center_ = Eigen::Vector3d::Zero();
  double radius_ = 1.0;
  double margin_ = 1.05;
  Eigen::Vector3d worldUp_ = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d worldFront_ = -Eigen::Vector3d::UnitY();
  Eigen::Vector3d direction_;
  Eigen::Vector3d up_;
};

}  // namespace dk::render
