// The object's axes for the named views (the --up option): which way is up in every image and
// which side faces the viewer of the "front" view.
#pragma once

#include <Eigen/Core>
#include <string>

namespace dk {

/// The object's axes for named views: `up` is the top of the image, `front` faces the viewer
/// of the "front" view. Unit frame (the input's axes: normalisation does not rotate).
struct ViewAxes {
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d front = -Eigen::Vector3d::UnitY();
};

/// Axes with `up` along one signed coordinate axis ("x", "y", "z", "-x", "-y", "-z") and a
/// front orthogonal to it. Throws OptionError for `field` (the option that holds `up_axis`,
/// "figures.up_axis" or "turntable.up_axis") for any other name.
ViewAxes viewAxesFor(const std::string& up_axis, const std::string& field);

}  // namespace dk
