// The triangles around each vertex of a triangle mesh, in compressed rows.
#pragma once

#include <vector>

#include "core/mesh/triangle_mesh.h"

namespace dk {

/// For every vertex v, its incident triangles: triangles[begin[v] .. begin[v + 1]), in
/// increasing index order.
struct VertexTriangles {
  std::vector<int> begin, triangles;
};

/// The incident triangles of each of `vertex_count` vertices of `triangles`.
VertexTriangles vertexTriangles(const Triangles& triangles, int vertex_count);

}  // namespace dk
