// The object's mesh made fit to be drawn: coarse meshes subdivided so that values carried from
// TR's nodes can vary across them, vertices split at creases so that smooth shading keeps edges
// sharp.
#pragma once

#include <utility>
#include <vector>

#include "core/mesh/triangle_mesh.h"
#include "render/scene/scene.h"

namespace dk {

/// `mesh` with every triangle split 1 -> 4 at its edge midpoints, again and again until 95% of
/// the edges are no longer than `target_edge` or one more round would pass 300 000 triangles.
TriangleMesh subdivideForDisplay(const TriangleMesh& mesh, double target_edge);

/// `mesh` for smooth shading, its vertices split where neighbouring faces meet at more than 35°
/// so that a cube's edges stay sharp and a scan's surface smooth; each vertex gets the
/// area-weighted normal of the faces it keeps (vertex_normals set).
render::Mesh splitAtCreases(const TriangleMesh& mesh);

/// Every edge of `mesh` once, as (lower, higher) vertex indices, ordered by the higher index and
/// then the lower.
std::vector<std::pair<int, int>> uniqueEdges(const TriangleMesh& mesh);

}  // namespace dk
