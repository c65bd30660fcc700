// The fit of TI onto the object (spec §3): the shrink-wrap, and where it leaves folded or
// bridging nodes on a closed genus-0 surface, the spherical fallback's fits; the best is kept.
#pragma once

#include <vector>

#include "core/mesh/mesh_topology.h"
#include "core/mesh/surface_query.h"
#include "core/model/mws_model.h"
#include "core/model/tessellated_sphere.h"

namespace dk {

/// Fits `levels` (TI at levels 0..L, buildTessellatedSphereHierarchy) onto `surface_unit` (the
/// object in the unit frame, whose topology is `topology`) and returns the model with its sphere
/// (TI at level L, the last of `levels`), fit, fit_method, fit_candidates and, when the
/// fallback corrected a chart, chart_correction; normals, wave-fronts and cone curvature are
/// left to their own stages. Options must be valid (validate).
MwsModel fitModel(std::vector<TessellatedSphere> levels, const SurfaceQuery& surface_unit,
                  const MeshTopology& topology, const MwsOptions& options);

}  // namespace dk
