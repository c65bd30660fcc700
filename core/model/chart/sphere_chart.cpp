#include "core/model/chart/sphere_chart.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace dk {

namespace {

// Weights of u on the spherical triangle (a, b, c): the signed volumes det(u, b, c),
// det(a, u, c), det(a, b, u), each written about u so that they keep their precision when the
// four points nearly coincide. All non-negative iff u lies in the cone of the triangle.
Eigen::Vector3d coneWeights(const Eigen::Vector3d& u, const Eigen::Vector3d& a,
                            const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d da = a - u, db = b - u, dc = c - u;
  return {u.dot(db.cross(dc)), u.dot(dc.cross(da)), u.dot(da.cross(db))};
}

// The barycentric weights of x's projection onto the plane of triangle (a, b, c), clamped to
// the triangle; the centroid for a degenerate triangle.
Eigen::Vector3d clampedBarycentric(const Eigen::Vector3d& x, const Eigen::Vector3d& a,
                                   const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double area2 = n.squaredNorm();
  if (!(area2 > 0.0)) return Eigen::Vector3d::Constant(1.0 / 3.0);
  const double wa = (c - b).cross(x - b).dot(n) / area2;
  const double wb = (a - c).cross(x - c).dot(n) / area2;
  Eigen::Vector3d w = Eigen::Vector3d(wa, wb, 1.0 - wa - wb).cwiseMax(0.0);
  const double sum = w.sum();
  return sum > 0.0 ? Eigen::Vector3d(w / sum) : Eigen::Vector3d::Constant(1.0 / 3.0);
}

}  // namespace

double sphereOrientation(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         const Eigen::Vector3d& c) {
  return a.dot((b - a).cross(c - a));
}

bool starPositive(const Triangles& triangles, const Points& sphere, const VertexTriangles& star,
                  int i) {
  for (int r = star.begin[i]; r < star.begin[i + 1]; ++r) {
    const int t = star.triangles[r];
    if (!(sphereOrientation(sphere.row(triangles(t, 0)), sphere.row(triangles(t, 1)),
                            sphere.row(triangles(t, 2))) > 0.0))
      return false;
  }
  return true;
}

std::vector<std::array<int, 3>> triangleAdjacency(const Triangles& triangles) {
  const int nt = static_cast<int>(triangles.rows());
  std::vector<std::pair<std::pair<int, int>, int>> directed(3 * nt);
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k)
      directed[3 * t + k] = {{triangles(t, k), triangles(t, (k + 1) % 3)}, 3 * t + k};
  std::sort(directed.begin(), directed.end());
  std::vector<std::array<int, 3>> across(nt, {-1, -1, -1});
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      const std::pair<int, int> twin{triangles(t, (k + 1) % 3), triangles(t, k)};
      const auto it = std::lower_bound(directed.begin(), directed.end(), std::make_pair(twin, -1));
      if (it == directed.end() || it->first != twin)
        throw std::invalid_argument(
            "triangleAdjacency: the mesh is not closed and consistently oriented");
      across[t][k] = it->second / 3;
    }
  return across;
}

int walkOnSphere(const Points& sphere, const Triangles& triangles,
                 const std::vector<std::array<int, 3>>& across, const Eigen::Vector3d& u, int start,
                 Eigen::Vector3d* weights) {
  // Leave the triangle across the edge whose weight is most negative, never straight back.
  // Short from a nearby start; the step limit guards against the rare cycle of such walks on
  // non-Delaunay triangulations.
  const int limit = 64 + 4 * static_cast<int>(std::sqrt(static_cast<double>(across.size())));
  int t = start, previous = -1;
  for (int step = 0; step < limit; ++step) {
    const auto tri = triangles.row(t);
    const Eigen::Vector3d a = sphere.row(tri(0)), b = sphere.row(tri(1)), c = sphere.row(tri(2));
    if (u.dot(a + b + c) <= 0.0) return -1;  // the far hemisphere: the weights mean nothing
    const Eigen::Vector3d w = coneWeights(u, a, b, c);
    int order[3] = {0, 1, 2};
    std::sort(order, order + 3, [&w](int i, int j) { return w(i) < w(j); });
    if (w(order[0]) >= 0.0) {
      if (weights) *weights = w / w.sum();
      return t;
    }
    // The edge opposite corner k is edge k + 1 (corner k + 1 to corner k + 2).
    int next = across[t][(order[0] + 1) % 3];
    if (next == previous && w(order[1]) < 0.0) next = across[t][(order[1] + 1) % 3];
    previous = t;
    t = next;
  }
  return -1;
}

SphereChart::SphereChart(const TriangleMesh& mesh, const Points& sphere_positions)
    : mesh_(mesh), sphere_(sphere_positions) {
  if (sphere_.rows() != mesh_.vertexCount() || mesh_.triangleCount() == 0)
    throw std::invalid_argument("SphereChart: need one sphere position per vertex");
  across_ = triangleAdjacency(mesh_.triangles);
  TriangleMesh image = mesh_;
  image.vertices = sphere_;
  image_ = std::make_unique<SurfaceQuery>(image);
}

SphereChart::~SphereChart() = default;
SphereChart::SphereChart(SphereChart&&) noexcept = default;
SphereChart& SphereChart::operator=(SphereChart&&) noexcept = default;

ChartPoint SphereChart::locate(const Eigen::Vector3d& u, int hint) const {
  ChartPoint p;
  if (hint >= 0 && hint < static_cast<int>(across_.size())) {
    p.triangle = walkOnSphere(sphere_, mesh_.triangles, across_, u, hint, &p.barycentric);
    if (p.triangle >= 0) return p;
  }
  const RayHit hit = image_->castRay(Eigen::Vector3d::Zero(), u, 0.0, 2.0);
  const int start = hit.hit ? hit.triangle : image_->closestPoint(u).triangle;
  p.triangle = walkOnSphere(sphere_, mesh_.triangles, across_, u, start, &p.barycentric);
  if (p.triangle >= 0) return p;
  // Last resort, exact: the triangle whose cone holds u best.
  double best = -std::numeric_limits<double>::infinity();
  for (int t = 0; t < static_cast<int>(across_.size()); ++t) {
    const auto tri = mesh_.triangles.row(t);
    const Eigen::Vector3d a = sphere_.row(tri(0)), b = sphere_.row(tri(1)), c = sphere_.row(tri(2));
    if (u.dot(a + b + c) <= 0.0) continue;
    const Eigen::Vector3d w = coneWeights(u, a, b, c);
    const double sum = w.sum();
    if (!(sum > 0.0)) continue;
    const double worst = w.minCoeff() / sum;
    if (worst > best) {
      best = worst;
      p = {t, w.cwiseMax(0.0) / w.cwiseMax(0.0).sum()};
    }
  }
  if (p.triangle >= 0) return p;
  // No cone holds u: the image does not tile the sphere (a poor parameterisation of a coarse
  // mesh: fuzzer finding cube_vertex_pulled_far.obj). The nearest image triangle still names a
  // point of the surface, which the fit's measures then judge.
  const ClosestPoint nearest = image_->closestPoint(u);
  p.triangle = nearest.triangle >= 0 ? nearest.triangle : 0;
  const auto tri = mesh_.triangles.row(p.triangle);
  p.barycentric =
      clampedBarycentric(nearest.point, sphere_.row(tri(0)).transpose(),
                         sphere_.row(tri(1)).transpose(), sphere_.row(tri(2)).transpose());
  return p;
}

Eigen::Vector3d SphereChart::toSurface(const ChartPoint& p) const {
  const auto tri = mesh_.triangles.row(p.triangle);
  return p.barycentric(0) * mesh_.vertices.row(tri(0)).transpose() +
         p.barycentric(1) * mesh_.vertices.row(tri(1)).transpose() +
         p.barycentric(2) * mesh_.vertices.row(tri(2)).transpose();
}

Eigen::Vector3d SphereChart::toSphere(const ChartPoint& p) const {
  const auto tri = mesh_.triangles.row(p.triangle);
  return (p.barycentric(0) * sphere_.row(tri(0)) + p.barycentric(1) * sphere_.row(tri(1)) +
          p.barycentric(2) * sphere_.row(tri(2)))
      .transpose()
      .normalized();
}

ChartPoint SphereChart::onTriangle(int triangle, const Eigen::Vector3d& x) const {
  const auto tri = mesh_.triangles.row(triangle);
  return {triangle, clampedBarycentric(x, mesh_.vertices.row(tri(0)).transpose(),
                                       mesh_.vertices.row(tri(1)).transpose(),
                                       mesh_.vertices.row(tri(2)).transpose())};
}

}  // namespace dk
