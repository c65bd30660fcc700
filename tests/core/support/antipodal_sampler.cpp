#include "tests/core/support/antipodal_sampler.h"

#include "core/mesh/surface_samples.h"
#include "core/quality/pair_epsilon.h"

namespace dk::test {

AntipodalBest bestAntipodalPair(const SurfaceQuery& surface, int count, uint32_t seed,
                                const EpsilonOptions& options) {
  const TriangleMesh& mesh = surface.mesh();
  const WrenchFrame frame = wrenchFrame(mesh, Eigen::Vector3d::Zero());
  const SurfaceSamples samples = sampleSurface(mesh, count, seed);
  // Start the ray a hair inside so that it does not hit its own triangle.
  const double skip = 1e-9;
  AntipodalBest best;
  for (Eigen::Index i = 0; i < samples.points.rows(); ++i) {
    const Eigen::Vector3d p = samples.points.row(i).transpose();
    const Eigen::Vector3d inward = -samples.normals.row(i).transpose();
    const RayHit hit = surface.castRay(p, inward, skip);
    if (!hit.hit) continue;
    ++best.pairs;
    const double epsilon = pairEpsilon(surface, frame, p, hit.point, options);
    if (epsilon > best.epsilon) best = {p, hit.point, epsilon, best.pairs};
  }
  return best;
}

}  // namespace dk::test
