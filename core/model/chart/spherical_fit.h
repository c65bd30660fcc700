// The fit of TI onto a closed genus-0 surface through its spherical parameterisation (spec §3's
// alternative): TI's primal mesh G is relaxed on the sphere, where its triangles can be kept
// positively oriented, by Lloyd steps measured on the surface. The fit is one-to-one by
// construction and spreads the nodes by surface area, so thin protrusions, which the
// conformal map shrinks to specks, get their share of nodes.
#pragma once

#include <vector>

#include "core/model/chart/sphere_chart.h"
#include "core/model/fold_repair.h"
#include "core/model/implosion.h"

namespace dk {

/// Parameters of fitThroughSphere.
struct SphericalFitOptions {
  int coarse_level = 2;           ///< levels 0..coarse_level get coarse_iterations Lloyd steps
  int coarse_iterations = 40;     ///< Lloyd steps on each coarse level (cheap: few vertices)
  int level_iterations = 8;       ///< Lloyd steps on each finer level
  int samples_per_vertex = 24;    ///< even surface samples per vertex of G
  int halvings = 8;               ///< halvings of a step that would invert a triangle of G
  FoldRepairOptions fold_repair;  ///< the repair of folds at the end
};

/// Fits `hierarchy.back()` onto `surface` (unit frame) through `chart`, a spherical
/// parameterisation of the same mesh. Every node lies on the surface; none bridges.
ImplosionResult fitThroughSphere(const std::vector<TessellatedSphere>& hierarchy,
                                 const SurfaceQuery& surface, const SphereChart& chart,
                                 const SphericalFitOptions& options = {});

}  // namespace dk
