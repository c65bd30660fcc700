#include "core/kernels/surface_safety.h"

#include <cmath>
#include <numbers>

#include "core/util/errors.h"
#include "core/util/number_text.h"

namespace dk {

void validate(const ContactOptions& o) {
  if (!(o.rho_angle_degrees < 0.0 || (o.rho_angle_degrees > 0.0 && o.rho_angle_degrees < 90.0)))
    throw OptionError("grasp.contact.rho_angle_degrees",
                      "must be in (0, 90) degrees, got " + exactDigits(o.rho_angle_degrees));
  if (!(o.rho_max > 0.0 && o.rho_max <= 10.0))
    throw OptionError("grasp.contact.rho_max",
                      "must be in (0, 10] (unit frame), got " + exactDigits(o.rho_max));
  if (!(o.normal_disc_spacings >= 0.0 && o.normal_disc_spacings <= 10.0))
    throw OptionError(
        "grasp.contact.normal_disc_spacings",
        "must be in [0, 10] node spacings, got " + exactDigits(o.normal_disc_spacings));
}

bool readsSurface(const ContactOptions& o) {
  return o.rho == RhoSource::kSurface || o.normals == ContactNormals::kSurface;
}

std::string rhoSourceName(RhoSource source) {
  return source == RhoSource::kSurface ? "surface" : "wavefronts";
}

std::string contactNormalsName(ContactNormals normals) {
  return normals == ContactNormals::kSurface ? "surface" : "model";
}

SurfaceContacts computeSurfaceContacts(const SurfaceQuery& surface, const SurfacePatches& patches,
                                       const Points& x, const Points& reference,
                                       const std::vector<char>& candidate, double cone_degrees,
                                       double rho_max, double disc_radius) {
  const int n = static_cast<int>(x.rows());
  SurfaceContacts out;
  out.computed = true;
  out.points = x;
  out.normals = reference;
  out.rho.assign(static_cast<size_t>(n), 0.0);
  out.cone_degrees = cone_degrees;
  out.disc_radius = disc_radius;
  const double cos_angle = std::cos(cone_degrees * std::numbers::pi / 180.0);
#pragma omp parallel
  {
    PatchWorkspace workspace;  // one per thread; each node's answer depends on it only
#pragma omp for schedule(dynamic, 16)
    for (int i = 0; i < n; ++i) {
      if (!candidate[static_cast<size_t>(i)]) continue;
      const ClosestPoint c = surface.closestPoint(x.row(i).transpose());
      if (c.triangle < 0) continue;
      const SurfacePoint at{c.point, c.triangle};
      out.points.row(i) = c.point.transpose();
      out.normals.row(i) = patches.smoothedNormal(at, disc_radius, workspace).transpose();
      out.rho[static_cast<size_t>(i)] =
          patches.normalConeRadius(at, reference.row(i).transpose(), cos_angle, rho_max, workspace);
    }
  }
  return out;
}

}  // namespace dk
