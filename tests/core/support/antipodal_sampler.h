// A plain antipodal grasp sampler, the yardstick the planner's best grasp is held against: each
// sample p on S shoots a ray inward along S's normal, and the first surface it leaves closes
// the pair (p, q). Independent of TR, the kernels and F.
#pragma once

#include <cstdint>

#include "core/mesh/surface_query.h"
#include "core/quality/ferrari_canny.h"

namespace dk::test {

/// The sampler's best pair and its ε.
struct AntipodalBest {
  Eigen::Vector3d p = Eigen::Vector3d::Zero(), q = Eigen::Vector3d::Zero();
  double epsilon = 0.0;  ///< 0 when no sample found a force-closure pair
  int pairs = 0;         ///< samples whose ray found a far side
};

/// The best ε over `count` seeded area-uniform samples of `surface`'s mesh (unit frame of
/// spec §1: O at the origin, R_max from the mesh).
AntipodalBest bestAntipodalPair(const SurfaceQuery& surface, int count, uint32_t seed,
                                const EpsilonOptions& options);

}  // namespace dk::test
