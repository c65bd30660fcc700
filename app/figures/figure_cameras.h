// The cameras of the figures: the object's iso view and its far side, TI seen the same way, an
// image up for any direction, and a camera fitted to the points it must show.
#pragma once

#include <Eigen/Core>

#include "app/figures/object_display.h"
#include "app/figures/view_axes.h"
#include "render/scene/camera.h"
#include "render/scene/scene.h"

namespace dk {

/// The object's iso view (front and right between, from above), framing `display.frame`.
render::Camera objectCamera(const ObjectDisplay& display);

/// The object from the far side of objectCamera: the faces the iso view cannot see.
render::Camera oppositeCamera(const ObjectDisplay& display);

/// TI (the unit sphere at the origin) framed by a sphere of `radius`, seen from objectCamera's
/// direction (or, if `opposite`, the reverse) so that a direction on TI shows where the object
/// faces of that normal appear.
render::Camera sphereCamera(const ObjectDisplay& display, bool opposite, double radius);

/// An image up direction for a camera looking along `direction`: the object's up unless the
/// two are nearly parallel, then its front.
Eigen::Vector3d imageUpFor(const Eigen::Vector3d& direction, const ViewAxes& axes);

/// The least distance from `center` at which an eye looking along `direction` (unit, with
/// image `up`) sees every point of `points` inside a width x height image with `padding`
/// (fraction of each side) to spare. Keeping the eye in front of the points (the near plane) is
/// the caller's part.
double fittingDistance(const Eigen::Vector3d& center, const Eigen::Vector3d& direction,
                       const Eigen::Vector3d& up, const render::Points& points, int width,
                       int height, double padding);

/// The radius render::Camera needs (Camera::distance = radius * margin / sin of the narrower
/// half field of view) to put its eye `distance` from its centre in a width x height image.
double radiusForDistance(double distance, int width, int height, double margin);

/// `camera` looking the same way, moved across its view and along it so that every point of
/// `points_world` falls inside a width x height image with `padding` (fraction of each side)
/// to spare. Returns `camera` unchanged for no points.
render::Camera fitCamera(const render::Camera& camera, const render::Points& points_world,
                         int width, int height, double padding = 0.04);

}  // namespace dk
