#include "core/model/implosion.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <nanoflann.hpp>

#include "core/mesh/surface_samples.h"
#include "core/model/fold_repair.h"
#include "core/model/node_normals.h"

namespace dk {

namespace {

double meanEdgeLength(const NodeNeighbors& nb, const Points& x) {
  double sum = 0.0;
  for (int i = 0; i < x.rows(); ++i)
    for (int k = 0; k < 3; ++k) sum += (x.row(nb(i, k)) - x.row(i)).norm();
  return sum / (3.0 * static_cast<double>(x.rows()));
}

// Every node keeps an anchor, the last point of S found for it: its distance to S is at most
// its distance to the anchor, a bound that lets the closest-point query visit only the few
// triangles within it (the answer is the same). Empty anchors give no bound.
double bound(const Points& anchor, int i, const Eigen::Vector3d& p) {
  return anchor.rows() > i ? (p - anchor.row(i).transpose()).norm()
                           : std::numeric_limits<double>::infinity();
}

// Where the external force pulls node x: its closest point on S, unless that point lies on a
// surface facing away from the node (a thin wall passed through, the far side of a
// concavity); then the first hit of the ray along the node's inward normal (spec §3).
Eigen::Vector3d surfaceTarget(const SurfaceQuery& surface, const Eigen::Vector3d& x,
                              const Eigen::Vector3d& normal, ClosestPoint* closest,
                              Eigen::Vector3d* target_normal = nullptr,
                              double radius = std::numeric_limits<double>::infinity()) {
  *closest = surface.closestPoint(x, normal, radius);
  if (target_normal) *target_normal = closest->normal;
  if (closest->normal.dot(normal) >= 0.0 || normal.isZero()) return closest->point;
  const RayHit hit = surface.castRay(x, -normal, 0.0, 4.0);
  if (hit.hit && hit.normal.dot(normal) > 0.0) {
    if (target_normal) *target_normal = hit.normal;
    return hit.point;
  }
  return closest->point;
}

// Relaxation weight of every node: its area proxy (the mean squared length of its three
// edges) to the power `exponent` (0: uniform weights).
std::vector<double> nodeAreas(const NodeNeighbors& nb, const Points& x, double exponent) {
  std::vector<double> area(x.rows(), 1.0);
  if (exponent == 0.0) return area;
  for (int i = 0; i < static_cast<int>(x.rows()); ++i) {
    double sum = 0.0;
    for (int k = 0; k < 3; ++k) sum += (x.row(nb(i, k)) - x.row(i)).squaredNorm();
    area[i] = std::pow(sum / 3.0, exponent) + 1e-300;
  }
  return area;
}

// Tangential and normal parts of the area-weighted umbrella vector (weighted neighbour
// centroid - node). Weighting by the neighbours' areas (Botsch & Kobbelt's tangential
// relaxation for isotropic remeshing) pulls nodes towards sparse regions, so density
// flows onto protrusions; uniform weights converge to a harmonic-like map that drains them.
void umbrella(const NodeNeighbors& nb, const Points& x, const std::vector<double>& area, int i,
              const Eigen::Vector3d& normal, Eigen::Vector3d* tangential,
              Eigen::Vector3d* normal_part) {
  const Eigen::Vector3d xi = x.row(i);
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  double w = 0.0;
  for (int k = 0; k < 3; ++k) {
    const int j = nb(i, k);
    c += area[j] * x.row(j).transpose();
    w += area[j];
  }
  const Eigen::Vector3d l = c / w - xi;
  *normal_part = l.dot(normal) * normal;
  *tangential = l - *normal_part;
}

// One Jacobi step of the deformable model: every node moves by the external force (capped),
// the tangential relaxation and the normal smoothing, all computed from the old positions.
void deformStep(const NodeNeighbors& nb, const SurfaceQuery& surface, const ImplosionOptions& o,
                double normal_weight, Points& x, Points& anchor) {
  const Points normals = nodeNormals(nb, x);
  const std::vector<double> area = nodeAreas(nb, x, o.area_exponent);
  const double cap = o.step_cap * meanEdgeLength(nb, x);
  Points next(x.rows(), 3);
  Points found(x.rows(), 3);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < static_cast<int>(x.rows()); ++i) {
    const Eigen::Vector3d xi = x.row(i), ni = normals.row(i);
    ClosestPoint closest;
    Eigen::Vector3d pull =
        surfaceTarget(surface, xi, ni, &closest, nullptr, bound(anchor, i, xi)) - xi;
    found.row(i) = closest.point;
    const double len = pull.norm();
    if (len > cap) pull *= cap / len;
    Eigen::Vector3d lt, ln;
    umbrella(nb, x, area, i, ni, &lt, &ln);
    next.row(i) = xi + o.external_weight * pull + o.tangential_weight * lt + normal_weight * ln;
  }
  x.swap(next);
  anchor.swap(found);
}

// Moves that would turn a node's normal around are the start of a fold: put those nodes back
// where they were (twice, as putting one back can flip its neighbour).
void keepOrientation(const NodeNeighbors& nb, const Points& before, const Points& before_normals,
                     Points& after) {
  for (int pass = 0; pass < 2; ++pass) {
    const Points normals = nodeNormals(nb, after);
    bool reverted = false;
    for (int i = 0; i < static_cast<int>(after.rows()); ++i)
      if (normals.row(i).dot(before_normals.row(i)) < 0.0) {
        after.row(i) = before.row(i);
        reverted = true;
      }
    if (!reverted) return;
  }
}

// Moves that turn a node's normal against the surface under it start a fold: put the node's
// neighbours (whose positions make its normal) and the node back where they were, until no
// node newly opposes the surface. The surface normal at the new position stands for both.
void keepAgreement(const NodeNeighbors& nb, const Points& before, const Points& before_normals,
                   const Points& surface_normals, const std::vector<char>& bridging,
                   Points& after) {
  const int n = static_cast<int>(after.rows());
  for (int pass = 0; pass < 4; ++pass) {
    const Points normals = nodeNormals(nb, after);
    std::vector<char> revert(n, 0);
    bool any = false;
    for (int i = 0; i < n; ++i) {
      if (bridging[i]) continue;
      const Eigen::Vector3d s = surface_normals.row(i);
      if (normals.row(i).dot(s) >= 0.0 || before_normals.row(i).dot(s) < 0.0) continue;
      revert[i] = 1;
      for (int k = 0; k < 3; ++k) revert[nb(i, k)] = 1;
      any = true;
    }
    if (!any) return;
    for (int i = 0; i < n; ++i)
      if (revert[i]) after.row(i) = before.row(i);
  }
}

using NodeTree = nanoflann::KDTreeEigenMatrixAdaptor<Points, 3, nanoflann::metric_L2_Simple>;

// The weighted sums of the surface samples in each generator's cell on S, for a Lloyd step.
// A sample is owned by the nearest of its 4 nearest generators whose normal agrees with the
// sample's, so it is never claimed across a thin wall.
struct CellSums {
  Points sum;                  ///< per generator, the weighted sum of its samples
  std::vector<double> weight;  ///< per generator, their total weight (0: an empty cell)
};

CellSums cellSums(const Points& generators, const Points& generator_normals,
                  const SurfaceSamples& samples) {
  const NodeTree tree(3, std::cref(generators), 16);
  const int m = static_cast<int>(samples.points.rows());
  std::vector<int> owner(m, -1);
#pragma omp parallel for schedule(static)
  for (int k = 0; k < m; ++k) {
    const double query[3] = {samples.points(k, 0), samples.points(k, 1), samples.points(k, 2)};
    Eigen::Index index[4];
    double d2[4];
    const size_t found = tree.index->knnSearch(query, 4, index, d2);
    for (size_t r = 0; r < found; ++r)
      if (generator_normals.row(index[r]).dot(samples.normals.row(k)) > 0.0) {
        owner[k] = static_cast<int>(index[r]);
        break;
      }
  }
  CellSums cells{Points::Zero(generators.rows(), 3), std::vector<double>(generators.rows(), 0.0)};
  for (int k = 0; k < m; ++k)  // sequential: the sums do not depend on thread timing
    if (owner[k] >= 0) {
      cells.sum.row(owner[k]) += samples.weights(k) * samples.points.row(k);
      cells.weight[owner[k]] += samples.weights(k);
    }
  return cells;
}

// Restricted Lloyd step on S, on TI's primal mesh G: the patch centres (G's vertices) move
// to the centroids of their cells on S, and each node then sits at the projected centroid of
// its three patch centres (its triangle of G). Lloyd on the nodes themselves fights TI's
// graph: the stable Voronoi configuration of 3-connected generators is not a honeycomb, so
// it distorts the lattice (on a fine sphere it moved nodes by half a spacing off TI and
// spread CC_3 over 0.104..0.129); G is a triangulation, whose Lloyd optimum is the regular
// lattice. The steps spread nodes evenly by area and pull them onto protrusions that the
// closest-point force alone lets the membrane cut off. A sample is owned by the nearest of
// its 4 nearest patch centres whose normal agrees with the sample's, so it is never claimed
// across a thin wall; patches holding a bridging node stay where they are.
void lloydStep(const TessellatedSphere& ti, const SurfaceQuery& surface,
               const SurfaceSamples& samples, const ImplosionOptions& o,
               const std::vector<char>& bridging, Points& x, Points& anchor) {
  const NodeNeighbors& nb = ti.neighbors;
  const Points normals = nodeNormals(nb, x);
  const int v = ti.patchCount();
  Points centre(v, 3), centre_normal(v, 3);
  std::vector<char> held(v, 0);
#pragma omp parallel for schedule(static)
  for (int p = 0; p < v; ++p) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::Zero();
    for (int node : ti.patches[p]) {
      mean += x.row(node).transpose();
      normal += normals.row(node).transpose();
      held[p] = held[p] || bridging[node];
    }
    mean /= static_cast<double>(ti.patches[p].size());
    if (normal.norm() > 0.0) normal.normalize();
    double radius = std::numeric_limits<double>::infinity();
    for (int node : ti.patches[p]) radius = std::min(radius, bound(anchor, node, mean));
    ClosestPoint closest;
    centre.row(p) =
        held[p] ? mean : surfaceTarget(surface, mean, normal, &closest, nullptr, radius);
    centre_normal.row(p) = normal;
  }
  const CellSums cells = cellSums(centre, centre_normal, samples);
#pragma omp parallel for schedule(static)
  for (int p = 0; p < v; ++p) {
    if (held[p] || !(cells.weight[p] > 0.0)) continue;
    ClosestPoint closest;
    const Eigen::Vector3d centroid = cells.sum.row(p).transpose() / cells.weight[p];
    const Eigen::Vector3d target =
        surfaceTarget(surface, centroid, centre_normal.row(p).transpose(), &closest, nullptr,
                      (centroid - centre.row(p).transpose()).norm());
    centre.row(p) += o.lloyd_weight * (target - centre.row(p).transpose()).transpose();
  }
  Points next = x;
  Points surface_normals = normals;
#pragma omp parallel for schedule(static)
  for (int j = 0; j < ti.nodeCount(); ++j) {
    if (bridging[j]) continue;
    const auto tri = ti.primal.triangles.row(j);
    const Eigen::Vector3d mean =
        (centre.row(tri(0)) + centre.row(tri(1)) + centre.row(tri(2))).transpose() / 3.0;
    ClosestPoint closest;
    Eigen::Vector3d target_normal;
    next.row(j) = surfaceTarget(surface, mean, normals.row(j).transpose(), &closest, &target_normal,
                                bound(anchor, j, mean));
    surface_normals.row(j) = target_normal;
  }
  keepOrientation(nb, x, normals, next);
  keepAgreement(nb, x, normals, surface_normals, bridging, next);
  x.swap(next);
  for (int j = 0; j < ti.nodeCount(); ++j)
    if (!bridging[j]) anchor.row(j) = x.row(j);  // on S, moved or put back
}

// Restricted Lloyd step on S over the nodes themselves, for the coarse level: each node moves
// towards the centroid of the surface samples nearest to it (its Voronoi cell on S). Cruder
// than the primal step below (it distorts TI's lattice, which the finer levels' primal steps
// undo), but far stronger at pulling nodes onto protrusions that the closest-point force
// alone lets the membrane cut off, as a whole cell's samples pull its node. A sample is owned
// by the nearest of its 4 nearest nodes whose normal agrees with the sample's, so it is never
// claimed across a thin wall. Nodes without samples follow their closest point.
void nodeLloydStep(const NodeNeighbors& nb, const SurfaceQuery& surface,
                   const SurfaceSamples& samples, const ImplosionOptions& o,
                   const std::vector<char>& bridging, Points& x, const Points& anchor) {
  const Points normals = nodeNormals(nb, x);
  const std::vector<double> area = nodeAreas(nb, x, o.area_exponent);
  const CellSums cells = cellSums(x, normals, samples);
  const int n = static_cast<int>(x.rows());
  Points next(n, 3);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d xi = x.row(i), ni = normals.row(i);
    if (bridging[i]) {  // a bridge has no cell on S: it keeps its place
      next.row(i) = xi;
      continue;
    }
    ClosestPoint closest;
    const bool has_cell = cells.weight[i] > 0.0;
    const Eigen::Vector3d centroid =
        has_cell ? Eigen::Vector3d(cells.sum.row(i).transpose() / cells.weight[i]) : xi;
    const Eigen::Vector3d target =
        has_cell ? surface.closestPoint(centroid, ni, bound(anchor, i, centroid)).point
                 : surfaceTarget(surface, xi, ni, &closest, nullptr, bound(anchor, i, xi));
    Eigen::Vector3d lt, ln;
    umbrella(nb, x, area, i, ni, &lt, &ln);
    next.row(i) = xi + o.lloyd_weight * (target - xi) + o.lloyd_regularization * lt;
  }
  keepOrientation(nb, x, normals, next);
  x.swap(next);
}

// Final phase: relax tangentially, then project onto S, so nodes lie exactly on S and nodes
// inside a flat face stay in its plane. Bridging nodes keep deforming instead: projecting
// them would pile them onto the rim of the hole they span.
void relaxOnSurface(const NodeNeighbors& nb, const SurfaceQuery& surface, const ImplosionOptions& o,
                    const std::vector<char>& bridging, Points& x, Points& anchor) {
  const Points normals = nodeNormals(nb, x);
  const std::vector<double> area = nodeAreas(nb, x, o.area_exponent);
  const double cap = o.step_cap * meanEdgeLength(nb, x);
  Points next(x.rows(), 3);
  Points surface_normals = normals;
  Points found = anchor;
#pragma omp parallel for schedule(static)
  for (int i = 0; i < static_cast<int>(x.rows()); ++i) {
    const Eigen::Vector3d xi = x.row(i), ni = normals.row(i);
    Eigen::Vector3d lt, ln;
    umbrella(nb, x, area, i, ni, &lt, &ln);
    ClosestPoint closest;
    if (bridging[i]) {
      Eigen::Vector3d pull =
          surfaceTarget(surface, xi, ni, &closest, nullptr, bound(anchor, i, xi)) - xi;
      const double len = pull.norm();
      if (len > cap) pull *= cap / len;
      next.row(i) = xi + o.external_weight * pull + o.tangential_weight * lt;
    } else {
      const Eigen::Vector3d moved = xi + o.tangential_weight * lt;
      Eigen::Vector3d target_normal;
      next.row(i) =
          surfaceTarget(surface, moved, ni, &closest, &target_normal, bound(anchor, i, moved));
      surface_normals.row(i) = target_normal;
    }
    found.row(i) = closest.point;
  }
  keepOrientation(nb, x, normals, next);
  keepAgreement(nb, x, normals, surface_normals, bridging, next);
  x.swap(next);
  anchor.swap(found);  // points of S near each node, moved or put back
}

// The edges of S used by one triangle only: rims of holes. Entry [t][k] is edge k (corner k to
// corner k + 1) of triangle t.
std::vector<std::array<char, 3>> boundaryEdges(const TriangleMesh& mesh) {
  const int nt = mesh.triangleCount();
  const uint64_t v = static_cast<uint64_t>(mesh.vertexCount()), h = 3 * static_cast<uint64_t>(nt);
  // One 64-bit key per half-edge, (edge, half-edge): sorting these is far cheaper than pairs.
  std::vector<uint64_t> keys(3 * nt);
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      const uint64_t a = mesh.triangles(t, k), b = mesh.triangles(t, (k + 1) % 3);
      keys[3 * t + k] = (std::min(a, b) * v + std::max(a, b)) * h + (3 * t + k);
    }
  std::sort(keys.begin(), keys.end());
  std::vector<std::array<char, 3>> boundary(nt, {0, 0, 0});
  for (size_t e = 0; e < keys.size(); ++e) {
    const uint64_t edge = keys[e] / h;
    const bool single =
        (e == 0 || keys[e - 1] / h != edge) && (e + 1 == keys.size() || keys[e + 1] / h != edge);
    if (single) boundary[(keys[e] % h) / 3][(keys[e] % h) % 3] = 1;
  }
  return boundary;
}

// Whether the closest point `c` lies on a rim of S (a boundary edge): a node standing off S
// there is over a hole.
bool onRim(const TriangleMesh& mesh, const std::vector<std::array<char, 3>>& boundary,
           const ClosestPoint& c) {
  const std::array<char, 3>& rim = boundary[c.triangle];
  if (!rim[0] && !rim[1] && !rim[2]) return false;
  const auto tri = mesh.triangles.row(c.triangle);
  const Eigen::Vector3d a = mesh.vertices.row(tri(0)), b = mesh.vertices.row(tri(1)),
                        d = mesh.vertices.row(tri(2));
  const Eigen::Vector3d corner[3] = {a, b, d};
  for (int k = 0; k < 3; ++k) {
    if (!rim[k]) continue;
    const Eigen::Vector3d p = corner[k], q = corner[(k + 1) % 3];
    const double t =
        std::clamp((c.point - p).dot(q - p) / std::max((q - p).squaredNorm(), 1e-300), 0.0, 1.0);
    if ((p + t * (q - p) - c.point).norm() <= 1e-9 * (q - p).norm()) return true;
  }
  return false;
}

// Nodes that bridge a hole, a gap or a concavity instead of lying on S (issue: non-genus-zero
// and open objects): farther from S than bridge_distance mean edge lengths; or off S by more
// than on_surface_distance with their closest point on a rim of S (over a hole of an open
// mesh); or, with `by_normal`, off S by that much with a normal that disagrees with S's at
// their closest point by more than acos(bridge_cosine). The last two catch membranes across a
// hole or a gap whose nodes are pulled close to its rim or wall: near S, but standing across
// it. The normal test decides only at the end: after the coarse shrink, nodes on their way
// into a concavity disagree with S too, and the finer levels bring them onto it.
std::vector<char> bridgingNodes(const NodeNeighbors& nb, const SurfaceQuery& surface,
                                const std::vector<std::array<char, 3>>& boundary,
                                const ImplosionOptions& o, const Points& x, const Points& anchor,
                                bool by_normal) {
  const double h = meanEdgeLength(nb, x);
  const Points normals = nodeNormals(nb, x);
  std::vector<char> bridging(x.rows(), 0);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < static_cast<int>(x.rows()); ++i) {
    const Eigen::Vector3d n = normals.row(i);
    const ClosestPoint c =
        surface.closestPoint(x.row(i).transpose(), n, bound(anchor, i, x.row(i).transpose()));
    const bool off = c.distance > o.on_surface_distance * h;
    bridging[i] = c.distance > o.bridge_distance * h ||
                  (off && onRim(surface.mesh(), boundary, c)) ||
                  (by_normal && off && c.normal.dot(n) < o.bridge_cosine);
  }
  return bridging;
}

// Bridging nodes that have reached S (close to it, with an agreeing normal) rejoin it; done at
// every level, so that a membrane over a concavity the coarse level could not enter settles
// into it as the spacing shrinks.
void rejoin(const TessellatedSphere& ti, const SurfaceQuery& surface,
            const std::vector<std::array<char, 3>>& boundary, const ImplosionOptions& o,
            const Points& x, const Points& anchor, std::vector<char>& bridging) {
  if (std::find(bridging.begin(), bridging.end(), 1) == bridging.end()) return;
  const std::vector<char> still =
      bridgingNodes(ti.neighbors, surface, boundary, o, x, anchor, true);
  for (int i = 0; i < ti.nodeCount(); ++i) bridging[i] = bridging[i] && still[i];
}

// Refines a fitted level to the next: the centre child stays at its parent, corner children
// move half way towards their corner of G, whose position is the mean of its patch.
Points refine(const TessellatedSphere& coarse, const Points& x_coarse) {
  Points corner(coarse.patchCount(), 3);
  for (int v = 0; v < coarse.patchCount(); ++v) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int node : coarse.patches[v]) sum += x_coarse.row(node).transpose();
    corner.row(v) = sum / static_cast<double>(coarse.patches[v].size());
  }
  const int n = coarse.nodeCount();
  Points fine(4 * n, 3);
  for (int t = 0; t < n; ++t) {
    const auto tri = coarse.primal.triangles.row(t);
    const Eigen::Vector3d mean =
        (corner.row(tri(0)) + corner.row(tri(1)) + corner.row(tri(2))).transpose() / 3.0;
    for (int k = 0; k < 3; ++k)
      fine.row(4 * t + k) = x_coarse.row(t) + 0.5 * (corner.row(tri(k)) - mean.transpose());
    fine.row(4 * t + 3) = x_coarse.row(t);
  }
  return fine;
}

}  // namespace

void measureFit(const TessellatedSphere& ti, const SurfaceQuery& surface, ImplosionResult& r) {
  const int n = ti.nodeCount();
  const Points normals = nodeNormals(ti.neighbors, r.positions);
  r.node_distance.assign(n, 0.0);
  r.folded.assign(n, 0);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    // Nodes off S are the bridging ones; the others lie on it, so a tiny radius holds them.
    const ClosestPoint c =
        surface.closestPoint(r.positions.row(i).transpose(), normals.row(i).transpose(),
                             r.bridging[i] ? std::numeric_limits<double>::infinity() : 1e-9);
    r.node_distance[i] = c.distance;
    // A bridging node is off the surface: its normal's disagreement is what makes it a bridge,
    // not a fold (folds are of nodes on the surface).
    r.folded[i] = !r.bridging[i] && c.normal.dot(normals.row(i).transpose()) < 0.0 ? 1 : 0;
  }
  FitQuality& q = r.quality;
  q.mean_distance = 0.0;
  q.max_distance = 0.0;
  for (int i = 0; i < n; ++i) {
    q.mean_distance += r.node_distance[i];
    q.max_distance = std::max(q.max_distance, r.node_distance[i]);
  }
  q.mean_distance /= n;
  q.folded_nodes = static_cast<int>(std::count(r.folded.begin(), r.folded.end(), 1));
  q.bridging_nodes = static_cast<int>(std::count(r.bridging.begin(), r.bridging.end(), 1));

  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      const int j = ti.neighbors(i, k);
      if (j < i) continue;
      const double len = (r.positions.row(j) - r.positions.row(i)).norm();
      sum += len;
      sum2 += len * len;
    }
  const double edges = 1.5 * n;
  q.spacing_mean = sum / edges;
  q.spacing_spread =
      std::sqrt(std::max(0.0, sum2 / edges - q.spacing_mean * q.spacing_mean)) / q.spacing_mean;

  // Coverage, the other direction: how far S gets from TR. Truncated protrusions and covered
  // concavities show here even when every node sits on S. Face centroids of S, at most 8000.
  const TriangleMesh& s = surface.mesh();
  const SurfaceQuery model(triangulatePatches(ti, r.positions));
  const NodeTree nodes(3, std::cref(r.positions), 16);
  const int stride = std::max(1, s.triangleCount() / 8000);
  const int samples = (s.triangleCount() + stride - 1) / stride;
  std::vector<double> gap(samples);
#pragma omp parallel for schedule(static)
  for (int k = 0; k < samples; ++k) {
    const auto tri = s.triangles.row(k * stride);
    const Eigen::Vector3d c =
        (s.vertices.row(tri(0)) + s.vertices.row(tri(1)) + s.vertices.row(tri(2))) / 3.0;
    // The nearest node lies on TR: its distance bounds the query.
    Eigen::Index nearest;
    double d2;
    nodes.index->knnSearch(c.data(), 1, &nearest, &d2);
    gap[k] = model.closestPoint(c, Eigen::Vector3d::Zero(), std::sqrt(d2)).distance;
  }
  q.coverage_mean = 0.0;
  q.coverage_max = 0.0;
  for (double g : gap) {
    q.coverage_mean += g;
    q.coverage_max = std::max(q.coverage_max, g);
  }
  q.coverage_mean /= std::max(1, samples);
}

ImplosionResult implode(const std::vector<TessellatedSphere>& hierarchy,
                        const SurfaceQuery& surface, const ImplosionOptions& o) {
  const int top = static_cast<int>(hierarchy.size()) - 1;
  const int first = std::min(top, o.coarse_level);
  ImplosionResult r;
  Points anchor;  // per node, the last point of S found for it (none yet)
  const EvenSampler sampler(surface.mesh());
  int iterations = 0;
  auto spread = [&](const TessellatedSphere& ti, int steps) {
    // Cells of about samples_per_node samples: enough for a centroid, cheap at coarse levels
    // where most of the redistribution happens.
    if (steps <= 0) return;
    const SurfaceSamples samples =
        sampler.sample(std::max(o.min_samples, o.samples_per_node * ti.nodeCount()));
    for (int s = 0; s < steps; ++s)
      if (ti.level == first)
        nodeLloydStep(ti.neighbors, surface, samples, o, r.bridging, r.positions, anchor);
      else
        lloydStep(ti, surface, samples, o, r.bridging, r.positions, anchor);
    iterations += steps;
  };

  // The coarse level shrinks from the enclosing sphere; the normal smoothing fades out so that
  // the final shape is decided by S, not by it. Nodes still far from S then bridge a hole or a
  // concavity: they keep deforming but are never projected, so the figures show the bridge.
  const TessellatedSphere& coarse = hierarchy[first];
  r.positions = o.start_radius * coarse.directions;
  for (int s = 0; s < o.coarse_iterations; ++s) {
    const double fade = 1.0 - static_cast<double>(s) / o.coarse_iterations;
    deformStep(coarse.neighbors, surface, o, o.normal_weight * fade, r.positions, anchor);
  }
  iterations += o.coarse_iterations;
  const std::vector<std::array<char, 3>> boundary = boundaryEdges(surface.mesh());
  r.bridging = bridgingNodes(coarse.neighbors, surface, boundary, o, r.positions, anchor, false);
  spread(coarse, o.coarse_lloyd_iterations);
  // A fold left at one level would become four at the next: repair every level.
  iterations +=
      repairFolds(coarse.neighbors, surface, r.bridging, r.positions, o.fold_repair).rounds;

  // Finer levels start on the surface from the coarser fit: relax and project, then spread.
  for (int level = first + 1; level <= top; ++level) {
    const TessellatedSphere& ti = hierarchy[level];
    r.positions = refine(hierarchy[level - 1], r.positions);
    Points inherited(ti.nodeCount(), 3);  // a child's parent's anchor is on S too
    for (int c = 0; c < ti.nodeCount(); ++c) inherited.row(c) = anchor.row(c / 4);
    anchor.swap(inherited);
    std::vector<char> bridging(ti.nodeCount());
    for (int c = 0; c < ti.nodeCount(); ++c) bridging[c] = r.bridging[c / 4];
    r.bridging.swap(bridging);
    rejoin(ti, surface, boundary, o, r.positions, anchor, r.bridging);
    for (int s = 0; s < o.level_iterations; ++s)
      relaxOnSurface(ti.neighbors, surface, o, r.bridging, r.positions, anchor);
    iterations += o.level_iterations;
    spread(ti, o.lloyd_iterations);
    iterations += repairFolds(ti.neighbors, surface, r.bridging, r.positions, o.fold_repair).rounds;
  }

  // The final relax-and-project and the local repair of folds.
  const TessellatedSphere& ti = hierarchy[top];
  rejoin(ti, surface, boundary, o, r.positions, anchor, r.bridging);
  for (int s = 0; s < o.surface_iterations; ++s)
    relaxOnSurface(ti.neighbors, surface, o, r.bridging, r.positions, anchor);
  iterations += o.surface_iterations;
  iterations += repairFolds(ti.neighbors, surface, r.bridging, r.positions, o.fold_repair).rounds;

  measureFit(ti, surface, r);
  r.quality.iterations = iterations;
  return r;
}

bool betterFit(const FitQuality& a, const FitQuality& b) {
  if (a.folded_nodes != b.folded_nodes) return a.folded_nodes < b.folded_nodes;
  if (a.bridging_nodes != b.bridging_nodes) return a.bridging_nodes < b.bridging_nodes;
  return a.coverage_mean < b.coverage_mean;
}

}  // namespace dk
