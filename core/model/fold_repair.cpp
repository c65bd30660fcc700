#include "core/model/fold_repair.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/model/max_min_on_disc.h"

namespace dk {

namespace {

// The unnormalised normal of node i (spec §5): (p_b - p_a) x (p_c - p_a) of its CCW
// neighbours; its length is twice the area of the neighbours' triangle.
Eigen::Vector3d rawNormal(const NodeNeighbors& nb, const Points& x, int i) {
  const Eigen::Vector3d a = x.row(nb(i, 0)), b = x.row(nb(i, 1)), c = x.row(nb(i, 2));
  return (b - a).cross(c - a);
}

// The gradient of s . N_j (N_j node j's raw normal, s fixed) in the position of j's neighbour
// at `slot`: (x_b - x_c) x s, with b and c j's other two neighbours in CCW order. N_j is affine
// in each neighbour's position.
Eigen::Vector3d normalGradient(const NodeNeighbors& nb, const Points& x, int j, int slot,
                               const Eigen::Vector3d& s) {
  const Eigen::Vector3d b = x.row(nb(j, (slot + 1) % 3)), c = x.row(nb(j, (slot + 2) % 3));
  return (b - c).cross(s);
}

double spacing(const NodeNeighbors& nb, const Points& x, int i) {
  double sum = 0.0;
  for (int k = 0; k < 3; ++k) sum += (x.row(nb(i, k)) - x.row(i)).norm();
  return sum / 3.0;
}

// What a node's fold test reads: its normal, the surface normal at its closest point (the
// face agreeing best with the node's normal where several meet) and their cosine.
struct NodeState {
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();   // unnormalised
  Eigen::Vector3d surface = Eigen::Vector3d::Zero();  // unit
  double cosine = 1.0;
};

// Nodes on the surface pass a tiny `radius` (the closest-point query then visits only the
// triangles at the node); the answer does not depend on it.
constexpr double kOnSurface = 1e-9;
constexpr double kAnywhere = std::numeric_limits<double>::infinity();

NodeState evaluate(const NodeNeighbors& nb, const SurfaceQuery& surface, const Points& x, int i,
                   double radius) {
  NodeState s;
  s.normal = rawNormal(nb, x, i);
  const double len = s.normal.norm();
  const Eigen::Vector3d unit =
      len > 0.0 ? Eigen::Vector3d(s.normal / len) : Eigen::Vector3d::Zero();
  s.surface = surface.closestPoint(x.row(i).transpose(), unit, radius).normal;
  s.cosine = len > 0.0 ? s.surface.dot(unit) : -1.0;
  return s;
}

// Back onto the surface after a tangential move: the closest point if its face agrees with
// the surface normal the node had, else the first hit along that normal from above (the
// closest point may lie across a thin wall). False if neither lands on an agreeing face.
bool projectBack(const SurfaceQuery& surface, const Eigen::Vector3d& p, const Eigen::Vector3d& n,
                 double h, double radius, Eigen::Vector3d* out) {
  const ClosestPoint c = surface.closestPoint(p, n, radius);
  if (c.normal.dot(n) > 0.0) {
    *out = c.point;
    return true;
  }
  const RayHit hit = surface.castRay(p + h * n, -n, 0.0, 2.0 * h);
  if (hit.hit && hit.normal.dot(n) > 0.0) {
    *out = hit.point;
    return true;
  }
  return false;
}

}  // namespace

std::vector<char> foldedNodes(const NodeNeighbors& nb, const SurfaceQuery& surface,
                              const Points& x) {
  const int n = static_cast<int>(x.rows());
  std::vector<char> folded(n, 0);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i)
    folded[i] = evaluate(nb, surface, x, i, kAnywhere).cosine < 0.0 ? 1 : 0;
  return folded;
}

namespace {

// The folded nodes among those on the surface (bridging ones are 0).
std::vector<char> foldedOnSurface(const NodeNeighbors& nb, const SurfaceQuery& surface,
                                  const std::vector<char>& bridging, const Points& x) {
  const int n = static_cast<int>(x.rows());
  std::vector<char> folded(n, 0);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i)
    folded[i] = !bridging[i] && evaluate(nb, surface, x, i, kOnSurface).cosine < 0.0 ? 1 : 0;
  return folded;
}

// The nodes the projection rounds work on: those within `ring` hops of a violated node.
struct FoldRegion {
  std::vector<char> contains;  // per node
  std::vector<int> nodes;      // in the order they joined, until sorted
};

// Adds the nodes within `ring` hops of node i to the region.
void growRegion(const NodeNeighbors& nb, int i, int ring, FoldRegion& region) {
  std::vector<int> frontier{i}, next;
  for (int hop = 0; hop <= ring; ++hop) {
    next.clear();
    for (int j : frontier) {
      if (!region.contains[j]) {
        region.contains[j] = 1;
        region.nodes.push_back(j);
      }
      if (hop < ring)
        for (int k = 0; k < 3; ++k) next.push_back(nb(j, k));
    }
    frontier.swap(next);
  }
}

// Each node of the region below the margin asks its movable neighbours for the least move that
// lifts its cosine to the margin: c . N is affine in each neighbour's position (normalGradient,
// tangent to the surface). `move` sums the moves asked of each node of the region and its
// neighbours, `count` says how many.
void askForMoves(const NodeNeighbors& nb, const SurfaceQuery& surface,
                 const std::vector<char>& fixed, const Points& x,
                 const std::vector<NodeState>& state, const std::vector<int>& region,
                 const FoldRepairOptions& o, Points& move, std::vector<int>& count) {
  for (int j : region) {
    move.row(j).setZero();
    count[j] = 0;
    for (int k = 0; k < 3; ++k) {
      move.row(nb(j, k)).setZero();
      count[nb(j, k)] = 0;
    }
  }
  for (int j : region) {
    if (fixed[j] || state[j].cosine >= o.margin) continue;
    const NodeState& s = state[j];
    const double deficit = o.margin * s.normal.norm() - s.normal.dot(s.surface);
    Eigen::Vector3d gradient[3];
    double norm2 = 0.0;
    for (int k = 0; k < 3; ++k) {
      gradient[k] = normalGradient(nb, x, j, k, s.surface);
      if (!fixed[nb(j, k)]) norm2 += gradient[k].squaredNorm();
    }
    // A collapsed ring (zero area) has no direction to grow in by the deficit alone.
    const double h = spacing(nb, x, j);
    const double lift = s.normal.norm() < 1e-3 * h * h ? o.margin * h * h : deficit;
    if (norm2 > 0.0)
      for (int k = 0; k < 3; ++k) {
        const int a = nb(j, k);
        if (fixed[a]) continue;
        move.row(a) += (lift / norm2) * gradient[k].transpose();
        ++count[a];
      }
    // A folded node may also move itself to where the surface faces its way: next to a
    // crease or a thin rim that the spacing cannot follow, a face agreeing with its normal
    // is often within reach, straight below it along that normal.
    if (s.cosine < 0.0 && s.normal.norm() > 0.0) {
      const Eigen::Vector3d u = s.normal.normalized();
      const RayHit hit = surface.castRay(x.row(j).transpose() + 0.5 * h * u, -u, 0.0, h);
      if (hit.hit && hit.normal.dot(u) > 0.0) {
        move.row(j) += (hit.point - x.row(j).transpose()).transpose();
        ++count[j];
      }
    }
  }
}

// The nodes of the region and their neighbours that were asked to move, ascending; their counts
// are negated (listed once).
std::vector<int> movedNodes(const NodeNeighbors& nb, const std::vector<int>& region,
                            std::vector<int>& count) {
  std::vector<int> moved;
  for (int j : region)
    for (int k = -1; k < 3; ++k) {
      const int a = k < 0 ? j : nb(j, k);
      if (count[a] > 0) {
        moved.push_back(a);
        count[a] = -count[a];  // listed once
      }
    }
  std::sort(moved.begin(), moved.end());
  return moved;
}

// Moves each of `moved` by the mean of the moves asked of it, made tangent to its surface normal
// and capped at max_step spacings, and projects it back onto the surface; a node whose
// projection fails stays where it was.
void applyMoves(const NodeNeighbors& nb, const SurfaceQuery& surface,
                const std::vector<NodeState>& state, const std::vector<int>& moved,
                const Points& move, const std::vector<int>& count, const FoldRepairOptions& o,
                Points& x) {
  Points next = x;
#pragma omp parallel for schedule(static)
  for (int m = 0; m < static_cast<int>(moved.size()); ++m) {
    const int a = moved[m];
    const Eigen::Vector3d na = state[a].surface;
    Eigen::Vector3d d = move.row(a).transpose() / static_cast<double>(-count[a]);
    d -= d.dot(na) * na;
    const double h = spacing(nb, x, a), len = d.norm();
    if (len > o.max_step * h) d *= o.max_step * h / len;
    Eigen::Vector3d p;
    if (projectBack(surface, x.row(a).transpose() + d, na, h, d.norm() + kOnSurface, &p))
      next.row(a) = p;
  }
  x.swap(next);
}

// Re-evaluates the nodes whose state the moves changed: the moved nodes (their surface normal)
// and their neighbours (their normals). Returns them, ascending.
std::vector<int> updateStates(const NodeNeighbors& nb, const SurfaceQuery& surface,
                              const std::vector<char>& fixed, const Points& x,
                              const std::vector<int>& moved, std::vector<NodeState>& state) {
  std::vector<int> touched;
  for (int a : moved) {
    touched.push_back(a);
    for (int k = 0; k < 3; ++k) touched.push_back(nb(a, k));
  }
  std::sort(touched.begin(), touched.end());
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
#pragma omp parallel for schedule(static)
  for (int m = 0; m < static_cast<int>(touched.size()); ++m)
    state[touched[m]] =
        evaluate(nb, surface, x, touched[m], fixed[touched[m]] ? kAnywhere : kOnSurface);
  return touched;
}

// Step 1 of repairFolds: the projection rounds.
FoldRepairReport projectFolds(const NodeNeighbors& nb, const SurfaceQuery& surface,
                              const std::vector<char>& fixed, Points& x,
                              const FoldRepairOptions& o) {
  const int n = static_cast<int>(x.rows());
  FoldRepairReport report;
  std::vector<NodeState> state(n);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i)
    state[i] = evaluate(nb, surface, x, i, fixed[i] ? kAnywhere : kOnSurface);
  auto violated = [&](int i) { return !fixed[i] && state[i].cosine < 0.0; };
  FoldRegion region{std::vector<char>(n, 0), {}};
  for (int i = 0; i < n; ++i)
    if (violated(i)) {
      ++report.folded_before;
      growRegion(nb, i, o.ring, region);
    }
  if (report.folded_before == 0) return report;

  Points move(n, 3);
  std::vector<int> count(n, 0);
  for (report.rounds = 0; report.rounds < o.max_rounds; ++report.rounds) {
    std::sort(region.nodes.begin(),
              region.nodes.end());  // a fixed order: the sums are reproducible
    bool any = false;
    for (int j : region.nodes) any = any || violated(j);
    if (!any) break;
    askForMoves(nb, surface, fixed, x, state, region.nodes, o, move, count);
    const std::vector<int> moved = movedNodes(nb, region.nodes, count);
    applyMoves(nb, surface, state, moved, move, count, o, x);
    for (int a : updateStates(nb, surface, fixed, x, moved, state))
      if (violated(a) && !region.contains[a]) growRegion(nb, a, o.ring, region);
  }
  for (int i = 0; i < n; ++i) report.folded_after += violated(i);
  return report;
}

// The nodes within `ring` hops of a folded node on the surface.
std::vector<int> regionAround(const NodeNeighbors& nb, const std::vector<char>& folded,
                              const std::vector<char>& bridging, int ring) {
  const int n = static_cast<int>(folded.size());
  std::vector<int> hops(n, -1), frontier, next, region;
  for (int i = 0; i < n; ++i)
    if (folded[i] && !bridging[i]) {
      hops[i] = 0;
      frontier.push_back(i);
    }
  for (int h = 0; h < ring && !frontier.empty(); ++h) {
    next.clear();
    for (int j : frontier)
      for (int k = 0; k < 3; ++k)
        if (hops[nb(j, k)] < 0) {
          hops[nb(j, k)] = h + 1;
          next.push_back(nb(j, k));
        }
    frontier.swap(next);
  }
  for (int i = 0; i < n; ++i)
    if (hops[i] >= 0 && !bridging[i]) region.push_back(i);
  return region;
}

// Step 2 of repairFolds on one region: relax it as a membrane with the nodes around it held,
// then put back on the surface every node that lands close to it with an agreeing normal
// (one at a time, in index order, and only if that folds no node on the surface); the rest
// stay off it, bridging. Returns the number left off.
int releaseAsMembrane(const NodeNeighbors& nb, const SurfaceQuery& surface,
                      const std::vector<int>& region, int sweeps, std::vector<char>& bridging,
                      Points& x) {
  const int n = static_cast<int>(x.rows());
  std::vector<char> in_region(n, 0);
  for (int i : region) in_region[i] = 1;
  for (int sweep = 0; sweep < sweeps; ++sweep)
    for (int i : region) x.row(i) = (x.row(nb(i, 0)) + x.row(nb(i, 1)) + x.row(nb(i, 2))) / 3.0;
  // Nodes whose fold status a move of node i can change: i and its neighbours.
  auto foldsAround = [&](int i) {
    int count = 0;
    for (int k = -1; k < 3; ++k) {
      const int j = k < 0 ? i : nb(i, k);
      if (!bridging[j] && !in_region[j])
        count += evaluate(nb, surface, x, j, kOnSurface).cosine < 0.0;
    }
    return count;
  };
  int released = 0;
  for (int i : region) {
    const NodeState s = evaluate(nb, surface, x, i, kAnywhere);
    const double h = spacing(nb, x, i);
    const ClosestPoint c = surface.closestPoint(x.row(i).transpose(), s.normal.normalized());
    const Eigen::Vector3d membrane = x.row(i);
    bool placed = false;
    if (c.distance < 0.5 * h && s.cosine > 0.3) {
      const int before = foldsAround(i);
      in_region[i] = 0;
      x.row(i) = c.point;
      placed = evaluate(nb, surface, x, i, kOnSurface).cosine >= 0.0 && foldsAround(i) <= before;
      if (!placed) {
        in_region[i] = 1;
        x.row(i) = membrane;
      }
    }
    if (!placed) {
      bridging[i] = 1;
      ++released;
    }
  }
  return released;
}

// Above any cosine: what a bridging neighbour counts as (its normal may disagree with S).
constexpr double kNoConstraint = 2.0;

// The least cosine among the nodes on S whose normals node i makes (its three neighbours).
double leastNeighbourCosine(const NodeNeighbors& nb, const SurfaceQuery& surface,
                            const std::vector<char>& bridging, const Points& x, int i) {
  double least = kNoConstraint;
  for (int k = 0; k < 3; ++k)
    if (!bridging[nb(i, k)])
      least = std::min(least, evaluate(nb, surface, x, nb(i, k), kOnSurface).cosine);
  return least;
}

// One sweep of the untangling over `region` (Gauss-Seidel, in its order): each node whose
// neighbours' least cosine is below the margin moves, within max_step spacings in its tangent
// plane, to where that least cosine is largest, as the cosines are to first order (c . N of
// each neighbour is affine in the node's position); the move, projected back onto S, is kept
// only if it really raises the least cosine and does not fold the node itself (its surface
// normal changes with the face it lands on), else it is halved, at most three times.
void untangleSweep(const NodeNeighbors& nb, const SurfaceQuery& surface,
                   const std::vector<char>& bridging, const std::vector<int>& region,
                   const FoldRepairOptions& o, Points& x) {
  for (int i : region) {
    if (bridging[i]) continue;
    // The states of the neighbours on S give both the least cosine and the slopes.
    std::array<NodeState, 3> state;
    std::array<double, 3> cosine;
    double before = kNoConstraint;
    for (int k = 0; k < 3; ++k) {
      cosine[k] = kNoConstraint;
      if (bridging[nb(i, k)]) continue;
      state[k] = evaluate(nb, surface, x, nb(i, k), kOnSurface);
      cosine[k] = state[k].cosine;
      before = std::min(before, cosine[k]);
    }
    if (before >= o.margin) continue;
    const NodeState own = evaluate(nb, surface, x, i, kOnSurface);
    const Eigen::Vector3d n = own.surface;
    const Eigen::Vector3d e1 = n.unitOrthogonal(), e2 = n.cross(e1);
    std::array<Eigen::Vector2d, 3> slope;
    for (int k = 0; k < 3; ++k) {
      const int j = nb(i, k);
      slope[k].setZero();
      if (bridging[j]) continue;
      int slot = 0;
      while (slot < 3 && nb(j, slot) != i) ++slot;
      const double len = state[k].normal.norm();
      if (slot == 3 || !(len > 0.0)) continue;
      // The gradient of j's cosine in node i's position, |N| held.
      const Eigen::Vector3d g = normalGradient(nb, x, j, slot, state[k].surface) / len;
      slope[k] = Eigen::Vector2d(g.dot(e1), g.dot(e2));
    }
    const double h = spacing(nb, x, i);
    Eigen::Vector2d move = maxMinOnDisc(cosine, slope, o.max_step * h);
    const Eigen::Vector3d from = x.row(i);
    for (int halving = 0; halving < 4 && !move.isZero(); ++halving, move *= 0.5) {
      const Eigen::Vector3d d = move.x() * e1 + move.y() * e2;
      Eigen::Vector3d to;
      if (!projectBack(surface, from + d, n, h, d.norm() + kOnSurface, &to)) continue;
      x.row(i) = to;
      if (leastNeighbourCosine(nb, surface, bridging, x, i) > before &&
          evaluate(nb, surface, x, i, kOnSurface).cosine >= std::min(0.0, own.cosine))
        break;
      x.row(i) = from;
    }
  }
}

int countFoldedOnSurface(const NodeNeighbors& nb, const SurfaceQuery& surface,
                         const std::vector<char>& bridging, const Points& x) {
  const std::vector<char> folded = foldedOnSurface(nb, surface, bridging, x);
  return static_cast<int>(std::count(folded.begin(), folded.end(), 1));
}

// Step 2 of repairFolds: untangling sweeps over the nodes within o.ring hops of a fold, until
// none is left or o.untangle_patience sweeps in a row clear none, then projection rounds.
void untangleFolds(const NodeNeighbors& nb, const SurfaceQuery& surface,
                   const std::vector<char>& bridging, Points& x, const FoldRepairOptions& o,
                   FoldRepairReport& report) {
  int fewest = report.folded_after, idle = 0;
  for (int sweep = 0;
       sweep < o.untangle_sweeps && report.folded_after > 0 && idle < o.untangle_patience;
       ++sweep) {
    untangleSweep(nb, surface, bridging,
                  regionAround(nb, foldedOnSurface(nb, surface, bridging, x), bridging, o.ring), o,
                  x);
    report.folded_after = countFoldedOnSurface(nb, surface, bridging, x);
    ++report.untangle_sweeps;
    idle = report.folded_after < fewest ? 0 : idle + 1;
    fewest = std::min(fewest, report.folded_after);
  }
  if (report.folded_after > 0) {
    const FoldRepairReport again = projectFolds(nb, surface, bridging, x, o);
    report.rounds += again.rounds;
    report.folded_after = again.folded_after;
  }
}

// Step 3 of repairFolds: each release either puts a region back unfolded or leaves more nodes
// off the surface, and the rings grow while folds remain.
void releaseFolds(const NodeNeighbors& nb, const SurfaceQuery& surface, std::vector<char>& bridging,
                  Points& x, const FoldRepairOptions& o, FoldRepairReport& report) {
  for (size_t attempt = 0; report.folded_after > 0 && attempt < o.membrane_rings.size();
       ++attempt) {
    const std::vector<int> region = regionAround(nb, foldedOnSurface(nb, surface, bridging, x),
                                                 bridging, o.membrane_rings[attempt]);
    report.released += releaseAsMembrane(nb, surface, region, o.membrane_sweeps, bridging, x);
    report.folded_after = countFoldedOnSurface(nb, surface, bridging, x);
  }
}

}  // namespace

FoldRepairReport repairFolds(const NodeNeighbors& nb, const SurfaceQuery& surface,
                             std::vector<char>& bridging, Points& x, const FoldRepairOptions& o) {
  FoldRepairReport report = projectFolds(nb, surface, bridging, x, o);
  // Slow folds (a thin limb the lattice wraps tightly) often clear with more rounds, which
  // keeps their nodes on the surface. Where they do not, the extra rounds may have drifted
  // into a tangle the membrane cannot undo, so it starts from the first rounds' result.
  if (report.folded_after > 0 && o.extra_rounds > 0) {
    Points longer = x;
    FoldRepairOptions more = o;
    more.max_rounds = o.extra_rounds;
    const FoldRepairReport extra = projectFolds(nb, surface, bridging, longer, more);
    report.rounds += extra.rounds;
    if (extra.folded_after == 0) {
      x.swap(longer);
      report.folded_after = 0;
    }
  }
  if (report.folded_after == 0) return report;
  if (o.untangle_sweeps == 0) {
    releaseFolds(nb, surface, bridging, x, o, report);
    return report;
  }
  // The untangling clears what the rounds leave on most fits (the dino's legs at L = 5: 219
  // folds to none). Where it does not, the membrane runs both from its result and from the
  // rounds' one, and the better outcome is kept: from the untangled state the membrane may
  // leave a fold that it clears from the other.
  std::vector<char> untangled_bridging = bridging;
  Points untangled = x;
  FoldRepairReport from_untangled = report;
  untangleFolds(nb, surface, untangled_bridging, untangled, o, from_untangled);
  if (from_untangled.folded_after > 0) {
    releaseFolds(nb, surface, untangled_bridging, untangled, o, from_untangled);
    releaseFolds(nb, surface, bridging, x, o, report);
    const bool better = from_untangled.folded_after < report.folded_after ||
                        (from_untangled.folded_after == report.folded_after &&
                         from_untangled.released <= report.released);
    if (!better) return report;
  }
  bridging.swap(untangled_bridging);
  x.swap(untangled);
  return from_untangled;
}

}  // namespace dk
