#include "core/model/chart/area_equalization.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "core/mesh/vertex_triangles.h"
#include "core/model/chart/sphere_chart.h"
#include "core/model/chart/spherical_parameterization.h"

namespace dk {

namespace {

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

double surfaceArea(const TriangleMesh& mesh, int t) {
  const auto tri = mesh.triangles.row(t);
  const Eigen::Vector3d a = mesh.vertices.row(tri(0)), b = mesh.vertices.row(tri(1)),
                        c = mesh.vertices.row(tri(2));
  return 0.5 * (b - a).cross(c - a).norm();
}

// The surface triangle t laid out in its own plane, scaled so that a map of the whole surface
// onto the unit sphere with no area distortion has Jacobians of determinant 1: the inverse of
// its edge matrix [x1 - x0, x2 - x0], and its share of the surface area.
struct Reference {
  Eigen::Matrix2d inverse_edges;
  double weight;
};

std::vector<Reference> references(const TriangleMesh& mesh, const std::vector<double>& area) {
  double total = 0.0;
  for (double a : area) total += a;
  const double scale = std::sqrt(4.0 * std::acos(-1.0) / total);
  std::vector<Reference> r(mesh.triangleCount());
  for (int t = 0; t < mesh.triangleCount(); ++t) {
    const auto tri = mesh.triangles.row(t);
    const Eigen::Vector3d a = mesh.vertices.row(tri(0)), b = mesh.vertices.row(tri(1)),
                          c = mesh.vertices.row(tri(2));
    const Eigen::Vector3d e = b - a, f = c - a;
    const double len = e.norm();
    Eigen::Matrix2d edges;
    edges << len, e.dot(f) / len, 0.0, 2.0 * area[t] / len;
    edges *= scale;
    r[t].weight = area[t] / total;
    r[t].inverse_edges = std::abs(edges.determinant()) > 0.0 ? edges.inverse().eval()
                                                             : Eigen::Matrix2d::Zero().eval();
  }
  return r;
}

// Symmetric Dirichlet energy |J|^2 + |J^-1|^2 of the map of triangle t onto the image
// corners x0, x1, x2: it grows without bound as the image shrinks, stretches, shears or
// flattens, so it corrects the conformal map's shrinkage without trading it for shear, and it
// is infinite for an inverted image.
double triangleEnergy(const Reference& r, const Eigen::Vector2d& x0, const Eigen::Vector2d& x1,
                      const Eigen::Vector2d& x2) {
  if (r.weight <= 0.0) return 0.0;
  Eigen::Matrix2d image;
  image.col(0) = x1 - x0;
  image.col(1) = x2 - x0;
  const Eigen::Matrix2d j = image * r.inverse_edges;
  const double det = j.determinant();
  if (!(det > 0.0)) return std::numeric_limits<double>::infinity();
  const double f = j.squaredNorm();
  return r.weight * (f + f / (det * det));
}

// Vertex i's star in the tangent plane at its image u (gnomonic projection, which keeps
// orientation): for each star triangle, the 2D images of its corners, and which corner is
// vertex i (`free_corner`, at the origin).
struct Star {
  std::vector<std::array<Eigen::Vector2d, 3>> corners;
  std::vector<int> free_corner, triangle;
  double radius = std::numeric_limits<double>::infinity();  // nearest ring vertex
};

bool layOutStar(const TriangleMesh& mesh, const Points& u_all, const VertexTriangles& vt, int i,
                const Eigen::Vector3d& e1, const Eigen::Vector3d& e2, Star& star) {
  const Eigen::Vector3d u = u_all.row(i);
  star.corners.clear();
  star.free_corner.clear();
  star.triangle.clear();
  star.radius = std::numeric_limits<double>::infinity();
  for (int r = vt.begin[i]; r < vt.begin[i + 1]; ++r) {
    const int t = vt.triangles[r];
    std::array<Eigen::Vector2d, 3> c;
    int free = -1;
    for (int k = 0; k < 3; ++k) {
      const int w = mesh.triangles(t, k);
      if (w == i) {
        free = k;
        c[k].setZero();
        continue;
      }
      const Eigen::Vector3d a = u_all.row(w);
      const double d = a.dot(u);
      if (d <= 1e-3) return false;
      c[k] = Eigen::Vector2d((a / d).dot(e1), (a / d).dot(e2));
      star.radius = std::min(star.radius, c[k].norm());
    }
    star.corners.push_back(c);
    star.free_corner.push_back(free);
    star.triangle.push_back(t);
  }
  return star.radius > 0.0 && std::isfinite(star.radius);
}

double starEnergy(const std::vector<Reference>& ref, const Star& star, const Eigen::Vector2d& p) {
  double e = 0.0;
  for (size_t s = 0; s < star.corners.size(); ++s) {
    std::array<Eigen::Vector2d, 3> c = star.corners[s];
    c[star.free_corner[s]] = p;
    e += triangleEnergy(ref[star.triangle[s]], c[0], c[1], c[2]);
  }
  return e;
}

// A damped Newton step of the star's energy in p, its derivatives by central differences
// (two unknowns: nine evaluations), then backtracking until the energy falls. Returns the
// move, zero if none lowers the energy.
Eigen::Vector2d lowerStarEnergy(const std::vector<Reference>& ref, const Star& star, int halvings) {
  const double h = 1e-3 * star.radius;
  const double e0 = starEnergy(ref, star, Eigen::Vector2d::Zero());
  if (!std::isfinite(e0)) return Eigen::Vector2d::Zero();
  auto e = [&](double x, double y) { return starEnergy(ref, star, Eigen::Vector2d(x, y)); };
  const double xp = e(h, 0), xm = e(-h, 0), yp = e(0, h), ym = e(0, -h);
  const double pp = e(h, h), pm = e(h, -h), mp = e(-h, h), mm = e(-h, -h);
  for (double v : {xp, xm, yp, ym, pp, pm, mp, mm})
    if (!std::isfinite(v)) return Eigen::Vector2d::Zero();  // a probe inverted a triangle
  const Eigen::Vector2d g((xp - xm) / (2 * h), (yp - ym) / (2 * h));
  Eigen::Matrix2d hess;
  hess(0, 0) = (xp - 2 * e0 + xm) / (h * h);
  hess(1, 1) = (yp - 2 * e0 + ym) / (h * h);
  hess(0, 1) = hess(1, 0) = (pp - pm - mp + mm) / (4 * h * h);
  // Newton where the energy is convex in p, else a short step down the gradient.
  Eigen::Vector2d d;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(hess);
  if (eig.eigenvalues().minCoeff() > 1e-12 * std::abs(eig.eigenvalues().maxCoeff()))
    d = -hess.ldlt().solve(g);
  else
    d = -g * (0.1 * star.radius / std::max(g.norm(), 1e-300));
  // Never farther than half the distance to the nearest ring vertex in one step.
  if (d.norm() > 0.5 * star.radius) d *= 0.5 * star.radius / d.norm();
  for (int k = 0; k <= halvings; ++k, d *= 0.5)
    if (starEnergy(ref, star, d) < e0) return d;
  return Eigen::Vector2d::Zero();
}

// The first phase's move of the free vertex: the place in the star's plane that best gives
// each of its triangles its share of the star's surface area. A triangle's area is affine in
// the vertex's position p, area(p) = (cross(a, b) + cross(b - a, p)) / 2 with a, b its other
// corners in order, so this is a 2 x 2 least-squares problem; the residuals are relative
// (divided by the target), as the shrunk images differ from the others by orders of
// magnitude. Fast to grow shrunk regions back, but blind to shape: alone it trades the
// shrinkage for shear (see lowerStarEnergy).
Eigen::Vector2d areaBalancingMove(const std::vector<double>& area, const Star& star) {
  double star_surface = 0.0, star_image = 0.0;
  for (size_t s = 0; s < star.corners.size(); ++s) {
    const auto& c = star.corners[s];
    star_image += 0.5 * cross2(c[1] - c[0], c[2] - c[0]);
    star_surface += area[star.triangle[s]];
  }
  if (!(star_image > 0.0) || !(star_surface > 0.0)) return Eigen::Vector2d::Zero();
  Eigen::Matrix2d h = Eigen::Matrix2d::Zero();
  Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
  for (size_t s = 0; s < star.corners.size(); ++s) {
    const double target = star_image * area[star.triangle[s]] / star_surface;
    if (!(target > 0.0)) continue;
    const int k = star.free_corner[s];
    const Eigen::Vector2d a = star.corners[s][(k + 1) % 3], b = star.corners[s][(k + 2) % 3];
    const Eigen::Vector2d d = b - a;
    const Eigen::Vector2d g(-d.y(), d.x());
    const double w = 1.0 / (target * target);
    h += w * 0.25 * g * g.transpose();
    rhs += w * 0.5 * g * (target - 0.5 * cross2(a, b));
  }
  const double trace = h.trace();
  if (!(trace > 0.0)) return Eigen::Vector2d::Zero();
  h += 1e-9 * trace * Eigen::Matrix2d::Identity();
  Eigen::Vector2d move = h.ldlt().solve(rhs);
  if (!move.allFinite()) return Eigen::Vector2d::Zero();
  return move;
}

}  // namespace

AreaEqualizationReport equalizeSphereAreas(const TriangleMesh& mesh, Points& u,
                                           const AreaEqualizationOptions& o) {
  AreaEqualizationReport report;
  report.distortion_before = areaDistortion(mesh, u);
  const int v = static_cast<int>(u.rows());
  const VertexTriangles vt = vertexTriangles(mesh.triangles, v);
  std::vector<double> area(mesh.triangleCount());
  for (int t = 0; t < mesh.triangleCount(); ++t) area[t] = surfaceArea(mesh, t);
  const std::vector<Reference> ref = references(mesh, area);
  Star star;
  // Only vertices whose star changed in the last sweep are visited: most of the map settles
  // in a few sweeps, the shrunk protrusions take hundreds.
  std::vector<char> active(v, 1), next(v, 0);
  const int sweeps = o.balance_sweeps + o.energy_sweeps;
  for (int sweep = 0; sweep < sweeps && report.updates < o.max_updates; ++sweep) {
    const bool balancing = sweep < o.balance_sweeps;
    if (sweep == o.balance_sweeps) std::fill(active.begin(), active.end(), 1);
    std::fill(next.begin(), next.end(), 0);
    bool any = false;
    for (int i = 0; i < v; ++i) {  // Gauss-Seidel in index order: deterministic
      if (!active[i]) continue;
      ++report.updates;
      const Eigen::Vector3d from = u.row(i);
      const Eigen::Vector3d e1 = from.unitOrthogonal(), e2 = from.cross(e1);
      if (!layOutStar(mesh, u, vt, i, e1, e2, star)) continue;
      Eigen::Vector2d move =
          balancing ? areaBalancingMove(area, star) : lowerStarEnergy(ref, star, o.halvings);
      // The energy step already kept its triangles positive in the plane; the check on the
      // sphere guards both phases against rounding.
      bool moved = false;
      for (int k = 0; k <= o.halvings && !move.isZero() && !moved; ++k) {
        u.row(i) = (from + move.x() * e1 + move.y() * e2).normalized();
        moved = starPositive(mesh.triangles, u, vt, i);
        if (!moved) move *= 0.5;
      }
      if (!moved) {
        u.row(i) = from;
        continue;
      }
      if (move.norm() <= o.tolerance * star.radius) continue;
      any = true;
      next[i] = 1;
      for (int r = vt.begin[i]; r < vt.begin[i + 1]; ++r)
        for (int k = 0; k < 3; ++k) next[mesh.triangles(vt.triangles[r], k)] = 1;
    }
    report.sweeps = sweep + 1;
    active.swap(next);
    if (!any && !balancing) break;
    if (!any) sweep = o.balance_sweeps - 1;  // the first phase has settled: go on to the second
  }
  report.distortion_after = areaDistortion(mesh, u);
  return report;
}

}  // namespace dk
