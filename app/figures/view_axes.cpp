#include "app/figures/view_axes.h"

#include "core/util/errors.h"

namespace dk {

ViewAxes viewAxesFor(const std::string& up_axis, const std::string& field) {
  using Vec3 = Eigen::Vector3d;
  std::string name = up_axis;
  double sign = 1;
  if (!name.empty() && (name[0] == '-' || name[0] == '+')) {
    sign = name[0] == '-' ? -1 : 1;
    name.erase(0, 1);
  }
  Vec3 up;
  if (name == "x" || name == "X") {
    up = Vec3::UnitX();
  } else if (name == "y" || name == "Y") {
    up = Vec3::UnitY();
  } else if (name == "z" || name == "Z") {
    up = Vec3::UnitZ();
  } else {
    throw OptionError(field, "must be x, y, z, -x, -y or -z, got '" + up_axis + "'");
  }
  ViewAxes axes;
  axes.up = sign * up;
  // The front view looks from -y for z-up objects and from +z for y-up ones (the two
  // conventions of scanned models), from +z for x-up.
  axes.front = name == "z" || name == "Z" ? Vec3(-Vec3::UnitY()) : Vec3(Vec3::UnitZ());
  return axes;
}

}  // namespace dk
