#include "core/quality/pair_epsilon.h"

#include <algorithm>

namespace dk {

WrenchFrame wrenchFrame(const TriangleMesh& mesh, const Eigen::Vector3d& reference) {
  WrenchFrame frame;
  frame.reference = reference;
  double r = 0.0;
  for (int v = 0; v < mesh.vertexCount(); ++v)
    r = std::max(r, (mesh.vertices.row(v).transpose() - reference).norm());
  frame.r_max = r > 0.0 ? r : 1.0;
  return frame;
}

Contact surfaceContact(const SurfaceQuery& surface, const Eigen::Vector3d& p,
                       const Eigen::Vector3d& q) {
  const Eigen::Vector3d away = p - q;  // the outward normal that best opposes the squeeze
  const ClosestPoint c = away.squaredNorm() > 0.0 ? surface.closestPoint(p, away.normalized())
                                                  : surface.closestPoint(p);
  return {c.point, c.normal};
}

double pairEpsilon(const SurfaceQuery& surface, const WrenchFrame& frame, const Eigen::Vector3d& p,
                   const Eigen::Vector3d& q, const EpsilonOptions& options) {
  const std::vector<Contact> contacts = {surfaceContact(surface, p, q),
                                         surfaceContact(surface, q, p)};
  if ((contacts[0].point - contacts[1].point).norm() <= 1e-12 * frame.r_max) return 0.0;
  return ferrariCannyEpsilon(contacts, frame.reference, frame.r_max, options);
}

}  // namespace dk
