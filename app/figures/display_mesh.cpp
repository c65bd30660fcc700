#include "app/figures/display_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_map>

namespace dk {

namespace {

using Vec3 = Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;
// Display triangles beyond which a coarse mesh is not subdivided further.
constexpr int kMaxDisplayTriangles = 300'000;
// Neighbouring faces meeting at more than this angle keep a sharp edge in the display.
constexpr double kCreaseDegrees = 35.0;

// An undirected edge as one number: the higher vertex in the upper 32 bits, the lower below.
std::uint64_t edgeKey(int a, int b) {
  const auto lo = static_cast<std::uint64_t>(std::min(a, b));
  const auto hi = static_cast<std::uint64_t>(std::max(a, b));
  return (hi << 32) | lo;
}

int lowerVertex(std::uint64_t key) { return static_cast<int>(key & 0xffffffffu); }
int higherVertex(std::uint64_t key) { return static_cast<int>(key >> 32); }

// Every triangle split 1 -> 4 at its edge midpoints (shared midpoints, so no cracks).
TriangleMesh subdivideOnce(const TriangleMesh& mesh) {
  std::unordered_map<std::uint64_t, int> midpoint;
  midpoint.reserve(static_cast<size_t>(3 * mesh.triangleCount()));
  std::vector<Vec3> added;
  const int v0 = mesh.vertexCount();
  auto middle = [&](int a, int b) {
    const auto [it, inserted] =
        midpoint.try_emplace(edgeKey(a, b), v0 + static_cast<int>(added.size()));
    if (inserted) added.push_back(0.5 * (mesh.vertices.row(a) + mesh.vertices.row(b)).transpose());
    return it->second;
  };
  TriangleMesh out;
  out.triangles.resize(4 * mesh.triangleCount(), 3);
  for (int t = 0; t < mesh.triangleCount(); ++t) {
    const int a = mesh.triangles(t, 0), b = mesh.triangles(t, 1), c = mesh.triangles(t, 2);
    const int ab = middle(a, b), bc = middle(b, c), ca = middle(c, a);
    out.triangles.row(4 * t) << a, ab, ca;
    out.triangles.row(4 * t + 1) << ab, b, bc;
    out.triangles.row(4 * t + 2) << ca, bc, c;
    out.triangles.row(4 * t + 3) << ab, bc, ca;
  }
  out.vertices.resize(v0 + static_cast<int>(added.size()), 3);
  out.vertices.topRows(v0) = mesh.vertices;
  for (size_t i = 0; i < added.size(); ++i) out.vertices.row(v0 + static_cast<int>(i)) = added[i];
  return out;
}

}  // namespace

// So that values carried from TR's nodes vary across a coarse mesh's large triangles (a cube
// has twelve).
TriangleMesh subdivideForDisplay(const TriangleMesh& mesh, double target_edge) {
  TriangleMesh m = mesh;
  for (;;) {
    std::vector<double> lengths;
    lengths.reserve(static_cast<size_t>(3 * m.triangleCount()));
    for (int t = 0; t < m.triangleCount(); ++t)
      for (int k = 0; k < 3; ++k)
        lengths.push_back(
            (m.vertices.row(m.triangles(t, k)) - m.vertices.row(m.triangles(t, (k + 1) % 3)))
                .norm());
    if (lengths.empty()) return m;
    const auto p95 = lengths.begin() + static_cast<std::ptrdiff_t>(0.95 * (lengths.size() - 1));
    std::nth_element(lengths.begin(), p95, lengths.end());
    if (*p95 <= target_edge || 4 * m.triangleCount() > kMaxDisplayTriangles) return m;
    m = subdivideOnce(m);
  }
}

// The corners of a vertex are grouped across the manifold edges that are not creases (union
// find over the 3 * faces corners), and each group becomes one vertex.
render::Mesh splitAtCreases(const TriangleMesh& mesh) {
  const int faces = mesh.triangleCount();
  render::Points face_normal(faces, 3);  // length = twice the area
  for (int f = 0; f < faces; ++f) {
    const Vec3 a = mesh.vertices.row(mesh.triangles(f, 0));
    const Vec3 b = mesh.vertices.row(mesh.triangles(f, 1));
    const Vec3 c = mesh.vertices.row(mesh.triangles(f, 2));
    face_normal.row(f) = (b - a).cross(c - a).transpose();
  }
  std::vector<int> parent(static_cast<size_t>(3 * faces));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[static_cast<size_t>(x)] != x) {
      parent[static_cast<size_t>(x)] = parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
      x = parent[static_cast<size_t>(x)];
    }
    return x;
  };
  auto unite = [&](int x, int y) {
    x = find(x);
    y = find(y);
    if (x != y) parent[static_cast<size_t>(std::max(x, y))] = std::min(x, y);
  };
  struct HalfEdge {
    std::uint64_t key;
    int face;
  };
  std::vector<HalfEdge> edges;
  edges.reserve(static_cast<size_t>(3 * faces));
  for (int f = 0; f < faces; ++f)
    for (int k = 0; k < 3; ++k)
      edges.push_back({edgeKey(mesh.triangles(f, k), mesh.triangles(f, (k + 1) % 3)), f});
  std::sort(edges.begin(), edges.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return x.key != y.key ? x.key < y.key : x.face < y.face;
  });
  const double cos_crease = std::cos(kCreaseDegrees * kPi / 180.0);
  auto corner = [&](int f, int v) {
    for (int k = 0; k < 3; ++k)
      if (mesh.triangles(f, k) == v) return 3 * f + k;
    return -1;
  };
  for (size_t i = 0; i + 1 < edges.size();) {
    size_t j = i + 1;
    while (j < edges.size() && edges[j].key == edges[i].key) ++j;
    if (j - i == 2) {  // manifold edge: smooth across it unless it is a crease
      const int f = edges[i].face, g = edges[i + 1].face;
      const Vec3 nf = face_normal.row(f), ng = face_normal.row(g);
      const double denominator = nf.norm() * ng.norm();
      if (denominator > 0 && nf.dot(ng) > cos_crease * denominator) {
        for (int v : {lowerVertex(edges[i].key), higherVertex(edges[i].key)})
          unite(corner(f, v), corner(g, v));
      }
    }
    i = j;
  }
  render::Mesh out;
  std::vector<int> group_vertex(static_cast<size_t>(3 * faces), -1);
  std::vector<int> source;
  std::vector<Vec3> normals;
  out.triangles.resize(faces, 3);
  for (int c = 0; c < 3 * faces; ++c) {
    const int root = find(c);
    int& v = group_vertex[static_cast<size_t>(root)];
    if (v < 0) {
      v = static_cast<int>(source.size());
      source.push_back(mesh.triangles(root / 3, root % 3));
      normals.push_back(Vec3::Zero());
    }
    normals[static_cast<size_t>(v)] += face_normal.row(c / 3).transpose();
    out.triangles(c / 3, c % 3) = v;
  }
  out.vertices.resize(static_cast<Eigen::Index>(source.size()), 3);
  out.vertex_normals.resize(static_cast<Eigen::Index>(source.size()), 3);
  for (size_t v = 0; v < source.size(); ++v) {
    out.vertices.row(static_cast<Eigen::Index>(v)) = mesh.vertices.row(source[v]);
    const double n = normals[v].norm();
    const Vec3 normal = n > 0 ? Vec3(normals[v] / n) : Vec3(Vec3::UnitZ());
    out.vertex_normals.row(static_cast<Eigen::Index>(v)) = normal.transpose();
  }
  return out;
}

std::vector<std::pair<int, int>> uniqueEdges(const TriangleMesh& mesh) {
  std::vector<std::uint64_t> keys;
  for (int t = 0; t < mesh.triangleCount(); ++t)
    for (int k = 0; k < 3; ++k)
      keys.push_back(edgeKey(mesh.triangles(t, k), mesh.triangles(t, (k + 1) % 3)));
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  std::vector<std::pair<int, int>> edges;
  edges.reserve(keys.size());
  for (std::uint64_t key : keys) edges.emplace_back(lowerVertex(key), higherVertex(key));
  return edges;
}

}  // namespace dk
