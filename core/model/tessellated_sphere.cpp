#include "core/model/tessellated_sphere.h"

#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

namespace dk {

namespace {

// The regular icosahedron: 12 vertices (±1, ±φ, 0) cyclically, 20 CCW faces.
TriangleMesh icosahedron() {
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  TriangleMesh m;
  m.vertices.resize(12, 3);
  m.vertices << -1, phi, 0, 1, phi, 0, -1, -phi, 0, 1, -phi, 0,  //
      0, -1, phi, 0, 1, phi, 0, -1, -phi, 0, 1, -phi,            //
      phi, 0, -1, phi, 0, 1, -phi, 0, -1, -phi, 0, 1;
  m.vertices.rowwise().normalize();
  m.triangles.resize(20, 3);
  m.triangles << 0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11,  //
      1, 5, 9, 5, 11, 4, 11, 10, 2, 10, 7, 6, 7, 1, 8,             //
      3, 9, 4, 3, 4, 2, 3, 2, 6, 3, 6, 8, 3, 8, 9,                 //
      4, 9, 5, 2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8, 1;
  return m;
}

// Split every triangle 1→4; child k < 3 keeps corner k, child 3 is the centre triangle.
TriangleMesh subdivide(const TriangleMesh& coarse) {
  TriangleMesh fine;
  std::map<std::pair<int, int>, int> midpoint_of;
  std::vector<Eigen::Vector3d> vertices;
  vertices.reserve(coarse.vertexCount() + 3 * coarse.triangleCount() / 2);
  for (int v = 0; v < coarse.vertexCount(); ++v) vertices.emplace_back(coarse.vertices.row(v));
  auto midpoint = [&](int a, int b) {
    const auto key = std::minmax(a, b);
    auto [it, inserted] = midpoint_of.try_emplace(key, static_cast<int>(vertices.size()));
    if (inserted) vertices.push_back((vertices[a] + vertices[b]).normalized());
    return it->second;
  };
  fine.triangles.resize(4 * coarse.triangleCount(), 3);
  for (int t = 0; t < coarse.triangleCount(); ++t) {
    const int a = coarse.triangles(t, 0), b = coarse.triangles(t, 1), c = coarse.triangles(t, 2);
    const int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    fine.triangles.row(4 * t + 0) << a, ab, ca;
    fine.triangles.row(4 * t + 1) << ab, b, bc;
    fine.triangles.row(4 * t + 2) << ca, bc, c;
    fine.triangles.row(4 * t + 3) << ab, bc, ca;
  }
  fine.vertices.resize(static_cast<int>(vertices.size()), 3);
  for (int v = 0; v < static_cast<int>(vertices.size()); ++v) fine.vertices.row(v) = vertices[v];
  return fine;
}

TessellatedSphere dualOf(const TriangleMesh& primal, int level) {
  TessellatedSphere s;
  s.level = level;
  s.primal = primal;
  const int n = primal.triangleCount();
  s.directions.resize(n, 3);
  for (int t = 0; t < n; ++t) {
    const Eigen::Vector3d c = primal.vertices.row(primal.triangles(t, 0)) +
                              primal.vertices.row(primal.triangles(t, 1)) +
                              primal.vertices.row(primal.triangles(t, 2));
    s.directions.row(t) = c.normalized();
  }
  // Neighbour across edge (v_k, v_k+1), k = 0, 1, 2: the edge midpoints go round the triangle
  // counter-clockwise, and so do the neighbours.
  std::map<std::pair<int, int>, int> face_of_directed_edge;
  for (int t = 0; t < n; ++t)
    for (int k = 0; k < 3; ++k)
      face_of_directed_edge[{primal.triangles(t, k), primal.triangles(t, (k + 1) % 3)}] = t;
  s.neighbors.resize(n, 3);
  for (int t = 0; t < n; ++t)
    for (int k = 0; k < 3; ++k)
      s.neighbors(t, k) =
          face_of_directed_edge.at({primal.triangles(t, (k + 1) % 3), primal.triangles(t, k)});

  // Patches: walk the triangles around each primal vertex. Triangle t holds v at corner k;
  // the next triangle CCW around v is the one across edge (v_k-1, v_k) = neighbour k-1.
  s.patches.assign(primal.vertexCount(), {});
  std::vector<int> first_face(primal.vertexCount(), -1);
  for (int t = 0; t < n; ++t)
    for (int k = 0; k < 3; ++k)
      if (first_face[primal.triangles(t, k)] < 0) first_face[primal.triangles(t, k)] = t;
  for (int v = 0; v < primal.vertexCount(); ++v) {
    int t = first_face[v];
    do {
      s.patches[v].push_back(t);
      int k = 0;
      while (primal.triangles(t, k) != v) ++k;
      t = s.neighbors(t, (k + 2) % 3);
    } while (t != first_face[v] && s.patches[v].size() <= 6);
  }
  return s;
}

}  // namespace

int tessellatedSphereNodeCount(int level) { return 20 << (2 * level); }

std::vector<TessellatedSphere> buildTessellatedSphereHierarchy(int max_level) {
  if (max_level < 0 || max_level > 8)
    throw std::invalid_argument("tessellated sphere level must be in 0..8, got " +
                                std::to_string(max_level));
  std::vector<TessellatedSphere> levels;
  TriangleMesh primal = icosahedron();
  levels.push_back(dualOf(primal, 0));
  for (int l = 1; l <= max_level; ++l) {
    primal = subdivide(primal);
    levels.push_back(dualOf(primal, l));
  }
  return levels;
}

TessellatedSphere buildTessellatedSphere(int level) {
  return std::move(buildTessellatedSphereHierarchy(level).back());
}

TriangleMesh triangulatePatches(const TessellatedSphere& sphere, const Points& node_positions) {
  TriangleMesh m;
  m.vertices = node_positions;
  int count = 0;
  for (const auto& p : sphere.patches) count += static_cast<int>(p.size()) - 2;
  m.triangles.resize(count, 3);
  int row = 0;
  for (const auto& p : sphere.patches)
    for (size_t k = 1; k + 1 < p.size(); ++k) m.triangles.row(row++) << p[0], p[k], p[k + 1];
  return m;
}

}  // namespace dk
