// Cone curvature of TR nodes (spec §7; paper §3.1 (v); Adán & Adán, IEEE TPAMI 2004).
#pragma once

#include <Eigen/Core>

#include "core/mesh/triangle_mesh.h"
#include "core/model/wave_fronts.h"

namespace dk {

/// Cone curvature CC_j of every node for orders 1..max_order, as an n x max_order array
/// (column j-1 = order j), radians in [-π/2, π/2]: convex positive, concave negative, flat 0.
/// Needs wave-fronts up to max_order.
Eigen::MatrixXd coneCurvature(const WaveFronts& wave_fronts, const Points& node_positions,
                              const Points& node_normals, int max_order);

}  // namespace dk
