#include "core/model/chart/spherical_fit.h"

#include <algorithm>
#include <cmath>
#include <nanoflann.hpp>

#include "core/mesh/surface_samples.h"
#include "core/mesh/vertex_triangles.h"
#include "core/model/fold_repair.h"

namespace dk {

namespace {

// G at one level: each vertex has a place on the sphere (the state, whose triangles are kept
// positively oriented) and the chart point of the surface it stands for.
struct PrimalState {
  Points u;                    // V x 3 unit vectors
  std::vector<ChartPoint> at;  // V chart points, image u
  Points x;                    // V x 3 points of the surface
};

void placeOnSurface(const SphereChart& chart, PrimalState& s) {
  s.x.resize(s.u.rows(), 3);
  for (int k = 0; k < static_cast<int>(s.u.rows()); ++k) s.x.row(k) = chart.toSurface(s.at[k]);
}

Eigen::Vector3d towards(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double f) {
  return (from + f * (to - from)).normalized();
}

// The surface samples of one level, their images, the triangle of G holding each image and
// the vertex of G owning each sample.
struct Cells {
  SurfaceSamples samples;
  Points images;
  std::vector<int> triangle;
  std::vector<int> owner;
};

// The triangle of G whose cone holds u: a walk from `start`, or a search of all triangles
// where the walk does not arrive (rare).
int triangleOf(const Triangles& triangles, const std::vector<std::array<int, 3>>& across,
               const Points& u, const Eigen::Vector3d& q, int start) {
  const int t = walkOnSphere(u, triangles, across, q, start);
  if (t >= 0) return t;
  int best = 0;
  double best_weight = -std::numeric_limits<double>::infinity();
  for (int f = 0; f < triangles.rows(); ++f) {
    const Eigen::Vector3d a = u.row(triangles(f, 0)), b = u.row(triangles(f, 1)),
                          c = u.row(triangles(f, 2));
    if (q.dot(a + b + c) <= 0.0) continue;
    const double w = std::min(
        {sphereOrientation(q, b, c), sphereOrientation(a, q, c), sphereOrientation(a, b, q)});
    if (w > best_weight) {
      best_weight = w;
      best = f;
    }
  }
  return best;
}

using VertexTree = nanoflann::KDTreeEigenMatrixAdaptor<Points, 3, nanoflann::metric_L2_Simple>;

Cells makeCells(const SphereChart& chart, const Triangles& triangles,
                const std::vector<std::array<int, 3>>& across, const PrimalState& s,
                int sample_count) {
  Cells c;
  c.samples = evenSamples(chart.mesh(), sample_count);
  const int m = static_cast<int>(c.samples.points.rows());
  c.images.resize(m, 3);
  c.triangle.assign(m, 0);
  c.owner.assign(m, 0);
  std::vector<int> incident(s.u.rows(), 0);
  for (int t = static_cast<int>(triangles.rows()) - 1; t >= 0; --t)
    for (int k = 0; k < 3; ++k) incident[triangles(t, k)] = t;
  const VertexTree tree(3, std::cref(s.u), 16);
#pragma omp parallel for schedule(static)
  for (int k = 0; k < m; ++k) {
    const Eigen::Vector3d u =
        chart.toSphere({c.samples.triangles(k), c.samples.barycentric.row(k).transpose()});
    c.images.row(k) = u;
    Eigen::Index index;
    double d2;
    tree.index->knnSearch(u.data(), 1, &index, &d2);
    c.triangle[k] = incident[index];
  }
  return c;
}

// A sample belongs to the corner nearest on the surface of the triangle of G that holds its
// image on the sphere. Cells thus stay inside their vertex's star on the sphere, so a vertex's
// target is always one it can reach without inverting a triangle, and never lies across a
// thin wall (the chart separates its sides).
void ownCells(const Triangles& triangles, const std::vector<std::array<int, 3>>& across,
              const PrimalState& s, Cells& c) {
  const int m = static_cast<int>(c.samples.points.rows());
#pragma omp parallel for schedule(static)
  for (int k = 0; k < m; ++k) {
    const int t = triangleOf(triangles, across, s.u, c.images.row(k), c.triangle[k]);
    c.triangle[k] = t;
    const Eigen::Vector3d p = c.samples.points.row(k);
    int owner = triangles(t, 0);
    double best = (s.x.row(owner).transpose() - p).squaredNorm();
    for (int j = 1; j < 3; ++j) {
      const double d2 = (s.x.row(triangles(t, j)).transpose() - p).squaredNorm();
      if (d2 < best) {
        best = d2;
        owner = triangles(t, j);
      }
    }
    c.owner[k] = owner;
  }
}

// Moves G's vertices towards `proposed` (where target[i] >= 0). Gauss-Seidel in index order:
// each vertex takes the largest of the steps 1, 1/2, 1/4, ... towards its target that keeps
// its own triangles positively oriented, given where the vertices before it went.
// Deterministic, and G stays an embedding after every move.
void applyMoves(const Triangles& triangles, const VertexTriangles& star, const SphereChart& chart,
                int halvings, const Points& proposed, const std::vector<int>& target,
                PrimalState& s) {
  const int v = static_cast<int>(s.u.rows());
  std::vector<char> moved(v, 0);
  for (int i = 0; i < v; ++i) {
    if (target[i] < 0) continue;
    const Eigen::Vector3d from = s.u.row(i), to = proposed.row(i);
    double f = 1.0;
    for (int h = 0; h <= halvings; ++h, f *= 0.5) {
      s.u.row(i) = towards(from, to, f);
      if (starPositive(triangles, s.u, star, i)) {
        moved[i] = 1;
        break;
      }
    }
    if (!moved[i]) {
      s.u.row(i) = from;
    }
  }
#pragma omp parallel for schedule(static)
  for (int i = 0; i < v; ++i)
    if (moved[i]) s.at[i] = chart.locate(s.u.row(i), s.at[i].triangle);
  placeOnSurface(chart, s);
}

// One Lloyd step of G's vertices measured on the surface: each vertex goes to the point of
// the surface nearest the weighted centroid of its samples, mapped to the sphere. Moves that
// would invert a triangle of G on the sphere are halved, then dropped, so G stays an
// embedding and the surface points it names stay in order.
void lloydStep(const Triangles& triangles, const std::vector<std::array<int, 3>>& across,
               const VertexTriangles& star, const SphereChart& chart, int halvings, Cells& cells,
               PrimalState& s) {
  const int v = static_cast<int>(s.u.rows());
  ownCells(triangles, across, s, cells);
  const SurfaceSamples& samples = cells.samples;
  const int m = static_cast<int>(samples.points.rows());
  Points sum = Points::Zero(v, 3);
  std::vector<double> weight(v, 0.0);
  for (int k = 0; k < m; ++k) {  // sequential: the sums do not depend on thread timing
    const int i = cells.owner[k];
    sum.row(i) += samples.weights(k) * samples.points.row(k);
    weight[i] += samples.weights(k);
  }
  for (int i = 0; i < v; ++i)
    if (weight[i] > 0.0) sum.row(i) /= weight[i];
  // The target is the point of the cell's own triangles nearest its centroid: on the
  // surface, and never on another part that happens to be nearer the centroid (the far side
  // of a concavity the cell spans, which the chart may map close by).
  std::vector<int> best_triangle(v, -1);
  std::vector<double> best_d2(v, std::numeric_limits<double>::infinity());
  Points best_point(v, 3);
  const TriangleMesh& mesh = chart.mesh();
  for (int k = 0; k < m; ++k) {
    const int i = cells.owner[k], t = samples.triangles(k);
    if (t == best_triangle[i]) continue;
    const auto tri = mesh.triangles.row(t);
    const Eigen::Vector3d x = closestPointOnTriangle(
        sum.row(i).transpose(), mesh.vertices.row(tri(0)).transpose(),
        mesh.vertices.row(tri(1)).transpose(), mesh.vertices.row(tri(2)).transpose());
    const double d2 = (x - sum.row(i).transpose()).squaredNorm();
    if (d2 < best_d2[i]) {
      best_d2[i] = d2;
      best_triangle[i] = t;
      best_point.row(i) = x;
    }
  }
  Points proposed = s.u;
#pragma omp parallel for schedule(static)
  for (int i = 0; i < v; ++i)
    if (best_triangle[i] >= 0)
      proposed.row(i) = chart.toSphere(chart.onTriangle(best_triangle[i], best_point.row(i)));

  applyMoves(triangles, star, chart, halvings, proposed, best_triangle, s);
}

// G one level finer: old vertices stay, each edge gets its midpoint on the sphere, which keeps
// every triangle positively oriented (children of the 1-to-4 split lie inside their parent).
PrimalState refine(const TriangleMesh& coarse, const TriangleMesh& fine, const SphereChart& chart,
                   const PrimalState& s) {
  PrimalState r;
  const int v = fine.vertexCount();
  r.u.resize(v, 3);
  r.at.resize(v);
  r.u.topRows(s.u.rows()) = s.u;
  std::copy(s.at.begin(), s.at.end(), r.at.begin());
  for (int t = 0; t < coarse.triangleCount(); ++t) {
    // Child 3 of parent t is (ab, bc, ca) (tessellated_sphere.cpp's subdivide).
    for (int k = 0; k < 3; ++k) {
      const int a = coarse.triangles(t, k), b = coarse.triangles(t, (k + 1) % 3);
      const int mid = fine.triangles(4 * t + 3, k);
      r.u.row(mid) = (s.u.row(a) + s.u.row(b)).normalized();
    }
  }
#pragma omp parallel for schedule(static)
  for (int i = static_cast<int>(s.u.rows()); i < v; ++i) r.at[i] = chart.locate(r.u.row(i));
  placeOnSurface(chart, r);
  return r;
}

}  // namespace

ImplosionResult fitThroughSphere(const std::vector<TessellatedSphere>& hierarchy,
                                 const SurfaceQuery& surface, const SphereChart& chart,
                                 const SphericalFitOptions& o) {
  const int top = static_cast<int>(hierarchy.size()) - 1;
  PrimalState s;
  s.u = hierarchy[0].primal.vertices;
  s.at.resize(s.u.rows());
  for (int i = 0; i < static_cast<int>(s.u.rows()); ++i) s.at[i] = chart.locate(s.u.row(i));
  placeOnSurface(chart, s);
  int iterations = 0;
  for (int level = 0; level <= top; ++level) {
    const TriangleMesh& g = hierarchy[level].primal;
    if (level > 0) s = refine(hierarchy[level - 1].primal, g, chart, s);
    const int steps = level <= o.coarse_level ? o.coarse_iterations : o.level_iterations;
    if (steps == 0) continue;
    const std::vector<std::array<int, 3>> across = triangleAdjacency(g.triangles);
    const VertexTriangles star = vertexTriangles(g.triangles, g.vertexCount());
    Cells cells = makeCells(chart, g.triangles, across, s, o.samples_per_vertex * g.vertexCount());
    for (int step = 0; step < steps; ++step)
      lloydStep(g.triangles, across, star, chart, o.halvings, cells, s);
    iterations += steps;
  }

  // Node j of TR stands for triangle j of G: the point of the surface nearest the centroid of
  // its corners, if its image lies in the triangle's image, else the image of the spherical
  // centroid (always inside, so the nodes stay in order).
  const TessellatedSphere& ti = hierarchy[top];
  const Triangles& triangles = ti.primal.triangles;
  ImplosionResult r;
  r.positions.resize(ti.nodeCount(), 3);
#pragma omp parallel for schedule(static)
  for (int j = 0; j < ti.nodeCount(); ++j) {
    const int a = triangles(j, 0), b = triangles(j, 1), c = triangles(j, 2);
    const Eigen::Vector3d xa = s.x.row(a), xb = s.x.row(b), xc = s.x.row(c);
    const Eigen::Vector3d ua = s.u.row(a), ub = s.u.row(b), uc = s.u.row(c);
    const Eigen::Vector3d n = (xb - xa).cross(xc - xa);
    const ClosestPoint cp = surface.closestPoint((xa + xb + xc) / 3.0, n);
    const Eigen::Vector3d image = chart.toSphere(chart.onTriangle(cp.triangle, cp.point));
    const bool inside = sphereOrientation(ua, ub, image) >= 0.0 &&
                        sphereOrientation(ub, uc, image) >= 0.0 &&
                        sphereOrientation(uc, ua, image) >= 0.0;
    r.positions.row(j) =
        inside ? cp.point
               : chart.toSurface(chart.locate((ua + ub + uc).normalized(), s.at[a].triangle));
  }
  r.bridging.assign(ti.nodeCount(), 0);
  iterations += repairFolds(ti.neighbors, surface, r.bridging, r.positions, o.fold_repair).rounds;
  measureFit(ti, surface, r);
  r.quality.iterations = iterations;
  return r;
}

}  // namespace dk
