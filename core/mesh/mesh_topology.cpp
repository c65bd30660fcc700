#include "core/mesh/mesh_topology.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <climits>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace dk {
namespace {

// One triangle side: the face traverses t[corner] -> t[corner + 1]; `forward` when that is
// lo -> hi.
struct HalfEdge {
  int lo, hi, face, corner;
  bool forward;
};

// Half-edges grouped by undirected edge, sorted so that every walk below is deterministic.
// 8 bytes a half-edge: its upper vertex and direction, and its corner number (3 face +
// corner); the lower vertex is kept once per edge.
struct EdgeTable {
  struct Entry {
    int hi_forward;  // hi << 1 | forward
    int corner;      // 3 face + corner
  };
  std::vector<Entry> entries;  // by (lo, hi, face, corner)
  std::vector<int> begin;      // edge e owns entries[begin[e], begin[e + 1])
  std::vector<int> lo;         // per edge

  int edgeCount() const { return static_cast<int>(begin.size()) - 1; }
  int faceCount(int e) const { return begin[e + 1] - begin[e]; }
  // The k-th half-edge of edge e.
  HalfEdge at(int e, int k) const {
    const Entry& entry = entries[begin[e] + k];
    const int face = entry.corner / 3;
    return {lo[e], entry.hi_forward >> 1, face, entry.corner - 3 * face,
            (entry.hi_forward & 1) != 0};
  }
};

// Half-edges bucketed by their lower vertex (a counting sort, stable in face order), then each
// small bucket sorted by (hi, face, corner): the order of one global sort by (lo, hi, face,
// corner), in O(n) for meshes of bounded vertex degree.
EdgeTable buildEdgeTable(const Triangles& triangles, int vertex_count) {
  EdgeTable table;
  const int face_count = static_cast<int>(triangles.rows());
  if (face_count > INT_MAX / 3 || vertex_count > INT_MAX / 2) {
    throw std::length_error("mesh topology: too many triangles or vertices");
  }
  std::vector<int> bucket(static_cast<std::size_t>(vertex_count) + 1, 0);
  for (int f = 0; f < face_count; ++f) {
    for (int k = 0; k < 3; ++k) {
      ++bucket[std::min(triangles(f, k), triangles(f, (k + 1) % 3)) + 1];
    }
  }
  std::partial_sum(bucket.begin(), bucket.end(), bucket.begin());
  table.entries.resize(3 * static_cast<std::size_t>(face_count));
  {
    std::vector<int> fill(bucket.begin(), bucket.end() - 1);
    for (int f = 0; f < face_count; ++f) {
      for (int k = 0; k < 3; ++k) {
        const int a = triangles(f, k);
        const int b = triangles(f, (k + 1) % 3);
        table.entries[fill[std::min(a, b)]++] = {(std::max(a, b) << 1) | (a < b ? 1 : 0),
                                                 3 * f + k};
      }
    }
  }
  table.begin.reserve(table.entries.size() / 2 + 1);
  table.lo.reserve(table.entries.size() / 2);
  for (int v = 0; v < vertex_count; ++v) {
    const auto first = table.entries.begin() + bucket[v];
    const auto last = table.entries.begin() + bucket[v + 1];
    if (last - first > 1) {
      std::sort(first, last, [](const EdgeTable::Entry& x, const EdgeTable::Entry& y) {
        return std::make_pair(x.hi_forward >> 1, x.corner) <
               std::make_pair(y.hi_forward >> 1, y.corner);
      });
    }
    for (auto i = first; i != last; ++i) {
      if (i == first || (i->hi_forward >> 1) != ((i - 1)->hi_forward >> 1)) {
        table.begin.push_back(static_cast<int>(i - table.entries.begin()));
        table.lo.push_back(v);
      }
    }
  }
  table.begin.push_back(static_cast<int>(table.entries.size()));
  return table;
}

class UnionFind {
 public:
  explicit UnionFind(int n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  int find(int x) {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }
  // The smaller root wins, so roots do not depend on the order of the calls.
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a < b) std::swap(a, b);
    if (a != b) parent_[a] = b;
  }

 private:
  std::vector<int> parent_;
};

// Corner (face, position of `vertex` in it) of a half-edge's endpoint, as an element index.
int cornerOf(const HalfEdge& h, bool at_lo) {
  const bool at_first = (at_lo == h.forward);
  return 3 * h.face + (at_first ? h.corner : (h.corner + 1) % 3);
}

// Corners joined when their faces share an edge at that vertex: each set is one fan.
UnionFind buildFans(const EdgeTable& table, int face_count) {
  UnionFind fans(3 * face_count);
  for (int e = 0; e < table.edgeCount(); ++e) {
    const HalfEdge first = table.at(e, 0);
    for (int k = 1; k < table.faceCount(e); ++k) {
      const HalfEdge h = table.at(e, k);
      fans.unite(cornerOf(first, true), cornerOf(h, true));
      fans.unite(cornerOf(first, false), cornerOf(h, false));
    }
  }
  return fans;
}

// Relative winding of every face after BFS over manifold edges, per BFS component.
struct Propagation {
  std::vector<char> flip;      // per face: flip it to agree with its component's seed
  std::vector<int> component;  // per face: BFS component index, in order of seed
  std::vector<char> conflict;  // per component: no consistent winding exists
  std::vector<char> closed;    // per component: no boundary or non-manifold edge
  int component_count = 0;
};

Propagation propagateOrientation(const EdgeTable& table, int face_count) {
  // Each face side's edge; a face is open when one of its edges is a boundary or non-manifold.
  std::vector<int> edge_of(3 * static_cast<std::size_t>(face_count));
  std::vector<char> open_face(face_count, 0);
  for (int e = 0; e < table.edgeCount(); ++e) {
    for (int i = table.begin[e]; i < table.begin[e + 1]; ++i) {
      edge_of[table.entries[i].corner] = e;
      if (table.faceCount(e) != 2) open_face[table.entries[i].corner / 3] = 1;
    }
  }

  Propagation result;
  result.flip.assign(face_count, 0);
  result.component.assign(face_count, -1);
  std::vector<int> queue;  // breadth first: faces in the order they were reached
  queue.reserve(static_cast<std::size_t>(face_count));
  for (int seed = 0; seed < face_count; ++seed) {
    if (result.component[seed] >= 0) continue;
    const int c = result.component_count++;
    result.conflict.push_back(0);
    result.closed.push_back(1);
    result.component[seed] = c;
    queue.assign(1, seed);
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const int f = queue[head];
      if (open_face[f]) result.closed[c] = 0;
      // Across each manifold edge; `same` when both faces traverse it in the same direction,
      // so that one of them must be flipped.
      for (int k = 0; k < 3; ++k) {
        const int e = edge_of[3 * f + k];
        if (table.faceCount(e) != 2) continue;
        const HalfEdge h0 = table.at(e, 0);
        const HalfEdge h1 = table.at(e, 1);
        if (h0.face == h1.face) continue;
        const int g = h0.face == f ? h1.face : h0.face;
        const char same = h0.forward == h1.forward;
        const char wanted = result.flip[f] ^ same;
        if (result.component[g] < 0) {
          result.component[g] = c;
          result.flip[g] = wanted;
          queue.push_back(g);
        } else if (result.flip[g] != wanted) {
          result.conflict[c] = 1;
        }
      }
    }
  }
  return result;
}

int countBoundaryLoops(const EdgeTable& table, UnionFind& fans, int vertex_count) {
  std::vector<int> boundary;
  for (int e = 0; e < table.edgeCount(); ++e) {
    if (table.faceCount(e) == 1) boundary.push_back(e);  // edges
  }
  if (boundary.empty()) return 0;

  // Boundary edges at each vertex, in CSR form.
  std::vector<int> start(vertex_count + 1, 0);
  for (int e : boundary) {
    ++start[table.at(e, 0).lo + 1];
    ++start[table.at(e, 0).hi + 1];
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<int> incident(static_cast<std::size_t>(start[vertex_count]));
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (int b = 0; b < static_cast<int>(boundary.size()); ++b) {
    const HalfEdge h = table.at(boundary[b], 0);
    incident[fill[h.lo]++] = b;
    incident[fill[h.hi]++] = b;
  }

  auto fanAt = [&](int b, int vertex) {
    const HalfEdge h = table.at(boundary[b], 0);
    return fans.find(cornerOf(h, vertex == h.lo));
  };

  // Walk each chain; where several boundary edges meet at a vertex (two holes touching at a
  // pinch), continue within the fan we arrived through so that touching holes stay apart.
  std::vector<char> used(boundary.size(), 0);
  int loops = 0;
  for (int b0 = 0; b0 < static_cast<int>(boundary.size()); ++b0) {
    if (used[b0]) continue;
    ++loops;
    used[b0] = 1;
    const int origin = table.at(boundary[b0], 0).lo;
    int vertex = table.at(boundary[b0], 0).hi;
    int arriving = b0;
    while (vertex != origin) {
      const int fan = fanAt(arriving, vertex);
      int next = -1;
      for (int i = start[vertex]; i < start[vertex + 1]; ++i) {
        const int b = incident[i];
        if (used[b]) continue;
        if (fanAt(b, vertex) == fan) {
          next = b;
          break;
        }
        if (next < 0) next = b;
      }
      if (next < 0) break;  // an open chain (only at non-manifold configurations)
      used[next] = 1;
      const HalfEdge h = table.at(boundary[next], 0);
      vertex = (h.lo == vertex) ? h.hi : h.lo;
      arriving = next;
    }
  }
  return loops;
}

void flipFace(Triangles& triangles, int f) { std::swap(triangles(f, 1), triangles(f, 2)); }

}  // namespace

MeshTopology analyzeTopology(const TriangleMesh& mesh) {
  MeshTopology topology;
  const int face_count = mesh.triangleCount();
  const int vertex_count = mesh.vertexCount();
  if (face_count == 0) return topology;
  const EdgeTable table = buildEdgeTable(mesh.triangles, vertex_count);

  for (int e = 0; e < table.edgeCount(); ++e) {
    const int n = table.faceCount(e);
    if (n == 1) ++topology.boundary_edges;
    if (n > 2) ++topology.non_manifold_edges;
    if (n == 2 && table.at(e, 0).forward == table.at(e, 1).forward) {
      ++topology.inconsistent_edges;
    }
  }
  // Pieces touching at a single vertex are one object to grasp, so components join at vertices.
  UnionFind faces(face_count);
  std::vector<int> first_face(vertex_count, -1);
  for (int f = 0; f < face_count; ++f) {
    for (int k = 0; k < 3; ++k) {
      int& first = first_face[mesh.triangles(f, k)];
      if (first < 0) first = f;
      faces.unite(first, f);
    }
  }
  std::vector<int> component_of_root(face_count, -1);
  std::vector<int> component(face_count);
  for (int f = 0; f < face_count; ++f) {
    const int root = faces.find(f);
    if (component_of_root[root] < 0) component_of_root[root] = topology.components++;
    component[f] = component_of_root[root];
  }

  UnionFind fans = buildFans(table, face_count);
  std::vector<int> first_fan(vertex_count, -1);
  std::vector<char> non_manifold(vertex_count, 0);
  for (int f = 0; f < face_count; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.triangles(f, k);
      const int fan = fans.find(3 * f + k);
      if (first_fan[v] < 0) {
        first_fan[v] = fan;
      } else if (first_fan[v] != fan) {
        non_manifold[v] = 1;
      }
    }
  }
  topology.non_manifold_vertices =
      static_cast<int>(std::count(non_manifold.begin(), non_manifold.end(), 1));
  topology.boundary_loops = countBoundaryLoops(table, fans, vertex_count);

  const bool closed_manifold = topology.boundary_edges == 0 && topology.non_manifold_edges == 0 &&
                               topology.non_manifold_vertices == 0;
  topology.watertight = closed_manifold && topology.inconsistent_edges == 0;
  if (!closed_manifold) return topology;

  const Propagation propagation = propagateOrientation(table, face_count);
  if (std::find(propagation.conflict.begin(), propagation.conflict.end(), 1) !=
      propagation.conflict.end()) {
    return topology;  // non-orientable: (2 - chi) / 2 is not an orientable genus
  }
  // chi = V - E + F per component; every face at a vertex lies in one component.
  std::vector<long> chi(topology.components, 0);
  for (int f = 0; f < face_count; ++f) ++chi[component[f]];
  for (int v = 0; v < vertex_count; ++v) {
    if (first_face[v] >= 0) ++chi[component[first_face[v]]];
  }
  for (int e = 0; e < table.edgeCount(); ++e) {
    --chi[component[table.at(e, 0).face]];
  }
  long genus = 0;
  for (long x : chi) {
    if ((2 - x) % 2 != 0) return topology;
    genus += (2 - x) / 2;
  }
  topology.genus = static_cast<int>(genus);
  return topology;
}

OrientationRepair repairOrientation(TriangleMesh& mesh) {
  OrientationRepair repair;
  const int face_count = mesh.triangleCount();
  if (face_count == 0) return repair;
  const EdgeTable table = buildEdgeTable(mesh.triangles, mesh.vertexCount());
  const Propagation propagation = propagateOrientation(table, face_count);

  bool non_manifold_edge = false;
  for (int e = 0; e < table.edgeCount(); ++e) non_manifold_edge |= table.faceCount(e) > 2;
  const bool conflict = std::find(propagation.conflict.begin(), propagation.conflict.end(), 1) !=
                        propagation.conflict.end();
  repair.consistent = !conflict && !non_manifold_edge;

  Triangles& triangles = mesh.triangles;
  std::vector<char> flipped(face_count, 0);
  for (int f = 0; f < face_count; ++f) {
    if (propagation.flip[f]) {
      flipFace(triangles, f);
      flipped[f] = 1;
    }
  }

  // Signed volume per closed component, about a point of the component so that far-off meshes
  // keep their precision (the volume of a closed surface does not depend on that point).
  const int components = propagation.component_count;
  std::vector<double> volume(components, 0.0);
  std::vector<int> reference(components, -1);
  for (int f = 0; f < face_count; ++f) {
    const int c = propagation.component[f];
    if (!propagation.closed[c] || propagation.conflict[c]) continue;
    if (reference[c] < 0) reference[c] = triangles(f, 0);
    const Eigen::Vector3d r = mesh.vertices.row(reference[c]).transpose();
    const Eigen::Vector3d a = mesh.vertices.row(triangles(f, 0)).transpose() - r;
    const Eigen::Vector3d b = mesh.vertices.row(triangles(f, 1)).transpose() - r;
    const Eigen::Vector3d c3 = mesh.vertices.row(triangles(f, 2)).transpose() - r;
    volume[c] += a.dot(b.cross(c3)) / 6.0;
  }
  for (int f = 0; f < face_count; ++f) {
    const int c = propagation.component[f];
    if (propagation.closed[c] && !propagation.conflict[c] && volume[c] < 0.0) {
      flipFace(triangles, f);
      flipped[f] ^= 1;
      repair.outward_flipped = true;
    }
  }
  repair.faces_flipped = static_cast<int>(std::count(flipped.begin(), flipped.end(), 1));
  return repair;
}

std::vector<std::string> topologyWarnings(const MeshTopology& topology) {
  auto plural = [](int n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
  };
  std::vector<std::string> warnings;
  if (topology.boundary_edges > 0) {
    warnings.push_back(
        "open surface: " + plural(topology.boundary_edges, "boundary edge", "boundary edges") +
        " in " + plural(topology.boundary_loops, "loop", "loops"));
  }
  if (topology.non_manifold_edges > 0 || topology.non_manifold_vertices > 0) {
    std::string what;
    if (topology.non_manifold_edges > 0) {
      what = plural(topology.non_manifold_edges, "edge", "edges");
    }
    if (topology.non_manifold_vertices > 0) {
      if (!what.empty()) what += ", ";
      what += plural(topology.non_manifold_vertices, "vertex", "vertices");
    }
    warnings.push_back("non-manifold: " + what);
  }
  if (topology.inconsistent_edges > 0) {
    warnings.push_back(
        "inconsistent orientation: " + plural(topology.inconsistent_edges, "edge is", "edges are") +
        " traversed twice in the same direction");
  }
  if (topology.components > 1) {
    warnings.push_back(plural(topology.components, "component", "components"));
  }
  if (topology.genus && *topology.genus > 0) {
    warnings.push_back("genus " + std::to_string(*topology.genus) +
                       " (not genus 0: the model may bridge holes)");
  }
  return warnings;
}

}  // namespace dk
