#include "core/mesh/mesh_repair.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numeric>
#include <tuple>
#include <vector>

#include "core/mesh/first_occurrence_numbering.h"

namespace dk {
namespace {

// Zero-area threshold relative to diagonal^2: far below any real feature, far above the
// rounding noise of a cross product of collinear double vectors.
constexpr double kDegenerateAreaRelative = 1e-14;

// Below this weld distance (relative to the diagonal) grid coordinates would carry rounding
// errors of a sizeable fraction of a cell, so welding falls back to exact matching.
constexpr double kSmallestToleranceRelative = 1e-12;

// Grid cells span this many weld distances, so that a tolerance ball reaches past the cell's
// walls only near them: about 1.5 cells per axis are searched instead of 3.
constexpr double kCellsPerTolerance = 4.0;
// Slack (in cells) on the reach test; the cell coordinates' rounding error stays below 1e-3
// cells above kSmallestToleranceRelative.
constexpr double kCellMargin = 0.01;

using Position = std::array<double, 3>;
using Cell = std::array<std::int64_t, 3>;

std::uint64_t bitsOf(double x) {
  x += 0.0;  // -0.0 and +0.0 are the same position
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  return bits;
}

// splitmix64's finaliser: neighbouring keys land far apart.
std::uint64_t mix(std::uint64_t h) {
  h ^= h >> 30;
  h *= 0xBF58476D1CE4E5B9ull;
  h ^= h >> 27;
  h *= 0x94D049BB133111EBull;
  return h ^ (h >> 31);
}

std::uint64_t hash3(std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  return mix(mix(mix(a) ^ b) ^ c);
}

std::size_t tableCapacity(std::size_t elements) {
  std::size_t capacity = 16;
  while (capacity < 2 * elements) capacity *= 2;
  return capacity;
}

// The distinct positions of `v`'s usable vertices in order of first occurrence, and each
// vertex's position number.
void numberExactPositions(const Points& v, const std::vector<char>& usable, int usable_count,
                          std::vector<Position>& positions, std::vector<int>& position_of) {
  const int n = static_cast<int>(v.rows());
  position_of.assign(n, -1);
  auto hashOf = [](const Position& p) { return hash3(bitsOf(p[0]), bitsOf(p[1]), bitsOf(p[2])); };
  FirstOccurrenceNumbering<Position, decltype(hashOf)> numbering(
      tableCapacity(static_cast<std::size_t>(n) / 2), hashOf);
  numbering.reserve(static_cast<std::size_t>(usable_count));
  for (int i = 0; i < n; ++i) {
    if (usable[i]) position_of[i] = numbering.number({v(i, 0), v(i, 1), v(i, 2)});
  }
  positions = numbering.takeKeys();
}

// For every position, the lowest-numbered earlier position within `tolerance` that is itself a
// representative, or itself: positions are numbered in vertex order, so this is the rule "the
// lowest vertex index within tolerance among the representatives already chosen". Each grid
// cell keeps the first position inserted (its key is recomputed from it, not stored) and a
// chain of the representatives in it.
std::vector<int> joinWithinTolerance(const std::vector<Position>& positions,
                                     const Eigen::Vector3d& origin, double tolerance) {
  const int count = static_cast<int>(positions.size());
  const double cell_size = kCellsPerTolerance * tolerance;
  const double reach = 1.0 / kCellsPerTolerance + kCellMargin;  // in cells
  const double tolerance2 = tolerance * tolerance;
  auto cellOf = [&](const Position& p, double* depth) {
    Cell key;
    for (int d = 0; d < 3; ++d) {
      const double x = (p[d] - origin[d]) / cell_size;
      const double floor = std::floor(x);
      key[d] = static_cast<std::int64_t>(floor);
      if (depth != nullptr) depth[d] = x - floor;
    }
    return key;
  };
  auto hashOf = [](const Cell& c) {
    return hash3(static_cast<std::uint64_t>(c[0]), static_cast<std::uint64_t>(c[1]),
                 static_cast<std::uint64_t>(c[2]));
  };
  struct Slot {
    int owner = -1;  // the first position inserted in the cell
    int head = -1;   // the last, chained below
  };
  std::vector<Slot> slots(tableCapacity(static_cast<std::size_t>(count)));
  const std::size_t mask = slots.size() - 1;
  auto slotOf = [&](const Cell& key) {
    std::size_t at = hashOf(key) & mask;
    while (slots[at].owner >= 0 && cellOf(positions[slots[at].owner], nullptr) != key) {
      at = (at + 1) & mask;
    }
    return at;
  };
  std::vector<int> chain(count, -1);
  std::vector<int> joined(count);
  for (int k = 0; k < count; ++k) {
    const Position& p = positions[k];
    double depth[3];
    const Cell key = cellOf(p, depth);
    int best = -1;
    for (int dx = depth[0] < reach ? -1 : 0; dx <= (depth[0] > 1.0 - reach ? 1 : 0); ++dx) {
      for (int dy = depth[1] < reach ? -1 : 0; dy <= (depth[1] > 1.0 - reach ? 1 : 0); ++dy) {
        for (int dz = depth[2] < reach ? -1 : 0; dz <= (depth[2] > 1.0 - reach ? 1 : 0); ++dz) {
          const Slot& slot = slots[slotOf(Cell{key[0] + dx, key[1] + dy, key[2] + dz})];
          for (int j = slot.head; j >= 0; j = chain[j]) {
            if (best >= 0 && j >= best) continue;
            const Position& q = positions[j];
            const double d0 = q[0] - p[0], d1 = q[1] - p[1], d2 = q[2] - p[2];
            if (d0 * d0 + d1 * d1 + d2 * d2 < tolerance2) best = j;
          }
        }
      }
    }
    joined[k] = best >= 0 ? best : k;
    if (best >= 0) continue;
    Slot& slot = slots[slotOf(key)];
    if (slot.owner < 0) slot.owner = k;
    chain[k] = slot.head;
    slot.head = k;
  }
  return joined;
}

// The vertices some triangle refers to.
std::vector<char> referencedVertices(const Triangles& triangles, int vertex_count) {
  std::vector<char> referenced(vertex_count, 0);
  for (int f = 0; f < static_cast<int>(triangles.rows()); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int i = triangles(f, k);
      assert(i >= 0 && i < vertex_count && "cleanMesh: triangle index out of range");
      referenced[i] = 1;
    }
  }
  return referenced;
}

// The bounding box of the usable vertices and how many there are; a non-finite one is no
// longer usable.
struct UsableBox {
  Eigen::AlignedBox3d box;
  int usable_count = 0;
};

UsableBox boxOfFinite(const Points& vertices, std::vector<char>& usable) {
  UsableBox out;
  for (int i = 0; i < static_cast<int>(vertices.rows()); ++i) {
    if (!usable[i]) continue;
    const Eigen::Vector3d p = vertices.row(i).transpose();
    if (p.allFinite()) {
      out.box.extend(p);
      ++out.usable_count;
    } else {
      usable[i] = 0;
    }
  }
  return out;
}

// Joins the positions within `tolerance` of a lower representative (joinWithinTolerance) and
// renumbers: `positions` keeps the representatives, `position_of` points at them. Returns how
// many positions were joined.
int weldNearPositions(const Eigen::Vector3d& origin, double tolerance,
                      std::vector<Position>& positions, std::vector<int>& position_of) {
  // Renumber the representatives densely in place, keeping their order; a joined position
  // takes its representative's (lower, already renumbered) number.
  std::vector<int> number = joinWithinTolerance(positions, origin, tolerance);
  int representatives = 0;
  for (int k = 0; k < static_cast<int>(positions.size()); ++k) {
    if (number[k] == k) {
      positions[representatives] = positions[k];
      number[k] = representatives++;
    } else {
      number[k] = number[number[k]];
    }
  }
  const int joined = static_cast<int>(positions.size()) - representatives;
  positions.resize(representatives);
  for (int& k : position_of) {
    if (k >= 0) k = number[k];
  }
  return joined;
}

// Moves every face onto the welded positions, in place, and says which are kept: not those
// with a repeated or unusable vertex, nor those of area below `min_area`.
std::vector<char> dropDegenerateFaces(Triangles& triangles, const std::vector<int>& position_of,
                                      const std::vector<Position>& positions, double min_area,
                                      CleanReport& report) {
  const int face_count = static_cast<int>(triangles.rows());
  std::vector<char> keep(face_count, 0);
  for (int f = 0; f < face_count; ++f) {
    int t[3];
    for (int k = 0; k < 3; ++k) t[k] = triangles(f, k) = position_of[triangles(f, k)];
    // A face on a non-finite vertex has no area: it is degenerate too.
    if (t[0] < 0 || t[1] < 0 || t[2] < 0 || t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) {
      ++report.degenerate_faces_dropped;
      continue;
    }
    const Position& pa = positions[t[0]];
    const Position& pb = positions[t[1]];
    const Position& pc = positions[t[2]];
    const Eigen::Vector3d a(pa[0], pa[1], pa[2]);
    const Eigen::Vector3d b(pb[0], pb[1], pb[2]);
    const Eigen::Vector3d c(pc[0], pc[1], pc[2]);
    if (!(0.5 * (b - a).cross(c - a).norm() >= min_area)) {
      ++report.degenerate_faces_dropped;
      continue;
    }
    keep[f] = 1;
  }
  return keep;
}

// The windings seen among the faces of one vertex set.
enum Winding : unsigned char { kEven = 1, kOdd = 2 };

// Unkeeps the kept faces that share their vertex set with another: later copies of a set seen
// with one winding, every copy of a set seen with both (a fin).
void dropDuplicateFaces(const Triangles& triangles, int position_count, std::vector<char>& keep,
                        CleanReport& report) {
  const int face_count = static_cast<int>(triangles.rows());
  // Faces sharing a vertex set share their smallest vertex: bucket the faces by it (a counting
  // sort, stable in face order), sort each bucket by the other two, and decide per run.
  auto smallest = [&](int f) {
    return std::min({triangles(f, 0), triangles(f, 1), triangles(f, 2)});
  };
  auto others = [&](int f) {  // the two larger vertices, ascending, and the winding
    const int a = triangles(f, 0), b = triangles(f, 1), c = triangles(f, 2);
    const int m = (a < b) ? (a < c ? 0 : 2) : (b < c ? 1 : 2);
    const int second = triangles(f, (m + 1) % 3);
    const int third = triangles(f, (m + 2) % 3);
    return std::make_tuple(std::min(second, third), std::max(second, third),
                           second < third ? kEven : kOdd);
  };
  std::vector<int> bucket(static_cast<std::size_t>(position_count) + 1, 0);
  for (int f = 0; f < face_count; ++f) {
    if (keep[f]) ++bucket[smallest(f) + 1];
  }
  std::partial_sum(bucket.begin(), bucket.end(), bucket.begin());
  std::vector<int> order(static_cast<std::size_t>(bucket[position_count]));
  {
    std::vector<int> fill(bucket.begin(), bucket.end() - 1);
    for (int f = 0; f < face_count; ++f) {
      if (keep[f]) order[fill[smallest(f)]++] = f;
    }
  }
  for (int v = 0; v < position_count; ++v) {
    const auto first = order.begin() + bucket[v];
    const auto last = order.begin() + bucket[v + 1];
    if (last - first < 2) continue;
    std::sort(first, last, [&](int f, int g) {
      const auto [f1, f2, fw] = others(f);
      const auto [g1, g2, gw] = others(g);
      return std::tie(f1, f2, f) < std::tie(g1, g2, g);
    });
    for (auto run = first; run != last;) {
      const auto [r1, r2, rw] = others(*run);
      unsigned char windings = rw;
      auto end = run + 1;
      for (; end != last; ++end) {
        const auto [e1, e2, ew] = others(*end);
        if (e1 != r1 || e2 != r2) break;
        windings |= ew;
      }
      const bool fin = windings == (kEven | kOdd);
      for (auto f = run; f != end; ++f) {
        if (!fin && f == run) continue;  // the first copy of a single-winding set stays
        keep[*f] = 0;
        ++report.duplicate_faces_dropped;
        if (fin) ++report.fin_faces_dropped;
      }
      run = end;
    }
  }
}

// Writes the kept faces and the positions they use over `mesh`, the positions in their order
// (that of their vertices). Returns how many positions are kept.
int compactMesh(const std::vector<Position>& positions, const std::vector<char>& keep,
                TriangleMesh& mesh) {
  const int position_count = static_cast<int>(positions.size());
  const int face_count = static_cast<int>(mesh.triangles.rows());
  Points& vertices = mesh.vertices;
  Triangles& triangles = mesh.triangles;
  std::vector<int> new_index(position_count, -1);
  for (int f = 0; f < face_count; ++f) {
    if (!keep[f]) continue;
    for (int k = 0; k < 3; ++k) new_index[triangles(f, k)] = 0;
  }
  int next = 0;
  for (int k = 0; k < position_count; ++k) {
    if (new_index[k] == 0) new_index[k] = next++;
  }
  // Written over the input, which is no longer needed; shrinking reallocates in place.
  for (int k = 0; k < position_count; ++k) {
    if (new_index[k] >= 0) {
      vertices.row(new_index[k]) << positions[k][0], positions[k][1], positions[k][2];
    }
  }
  vertices.conservativeResize(next, 3);
  int kept = 0;
  for (int f = 0; f < face_count; ++f) {
    if (!keep[f]) continue;
    for (int k = 0; k < 3; ++k) triangles(kept, k) = new_index[triangles(f, k)];
    ++kept;
  }
  triangles.conservativeResize(kept, 3);
  return next;
}

}  // namespace

CleanReport cleanMesh(TriangleMesh& mesh, double weld_tolerance_relative) {
  CleanReport report;
  const int vertex_count = mesh.vertexCount();

  std::vector<char> usable = referencedVertices(mesh.triangles, vertex_count);  // and finite
  // Unreferenced vertices may hold garbage (NaN, far-away points): keep them out of the box.
  const UsableBox usable_box = boxOfFinite(mesh.vertices, usable);
  const Eigen::AlignedBox3d& box = usable_box.box;
  const double diagonal = box.isEmpty() ? 0.0 : box.diagonal().norm();
  const Eigen::Vector3d origin = box.isEmpty() ? Eigen::Vector3d::Zero() : box.min();

  double tolerance = weld_tolerance_relative * diagonal;
  if (!(tolerance >= kSmallestToleranceRelative * diagonal) || !std::isfinite(tolerance)) {
    tolerance = 0.0;
  }
  report.weld_distance = tolerance;

  // Welding: exact copies first (a copy always joins the representative of its first
  // occurrence: that occurrence, or a lower representative, is within reach, and every later
  // representative has a higher index), so only distinct positions enter the grid.
  std::vector<Position> positions;
  std::vector<int> position_of;  // per vertex: its welded position, -1 when not usable
  numberExactPositions(mesh.vertices, usable, usable_box.usable_count, positions, position_of);
  if (tolerance > 0.0) {
    report.near_vertices_welded = weldNearPositions(origin, tolerance, positions, position_of);
  }
  const int position_count = static_cast<int>(positions.size());
  report.vertices_welded = usable_box.usable_count - position_count;

  const double min_area = kDegenerateAreaRelative * diagonal * diagonal;
  std::vector<char> keep =
      dropDegenerateFaces(mesh.triangles, position_of, positions, min_area, report);
  dropDuplicateFaces(mesh.triangles, position_count, keep, report);

  // Positions no kept face uses go; welded-away vertices are counted as welded, not as unused.
  const int kept_positions = compactMesh(positions, keep, mesh);
  report.unused_vertices_removed = vertex_count - kept_positions - report.vertices_welded;
  return report;
}

}  // namespace dk
