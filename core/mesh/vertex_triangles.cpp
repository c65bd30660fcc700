#include "core/mesh/vertex_triangles.h"

namespace dk {

VertexTriangles vertexTriangles(const Triangles& triangles, int vertex_count) {
  VertexTriangles result;
  result.begin.assign(vertex_count + 1, 0);
  for (int f = 0; f < triangles.rows(); ++f)
    for (int k = 0; k < 3; ++k) ++result.begin[triangles(f, k) + 1];
  for (int v = 0; v < vertex_count; ++v) result.begin[v + 1] += result.begin[v];
  result.triangles.resize(result.begin[vertex_count]);
  std::vector<int> fill(result.begin.begin(), result.begin.end() - 1);
  for (int f = 0; f < triangles.rows(); ++f)
    for (int k = 0; k < 3; ++k) result.triangles[fill[triangles(f, k)]++] = f;
  return result;
}

}  // namespace dk
