// Node normals of TR (spec §5; paper §2.2).
#pragma once

#include "core/model/tessellated_sphere.h"

namespace dk {

/// u(N_i) = normalise((p_b - p_a) x (p_c - p_a)) for the CCW neighbours (a, b, c) of node i.
/// Outward wherever the fit has no fold-over. Never oriented by n·(p - O) > 0, which is wrong
/// on non-star-shaped parts. A node whose neighbours are collinear gets the zero vector.
Points nodeNormals(const NodeNeighbors& neighbors, const Points& node_positions);

}  // namespace dk
