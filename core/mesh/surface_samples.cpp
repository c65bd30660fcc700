#include "core/mesh/surface_samples.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

namespace dk {

SurfaceSamples sampleSurface(const TriangleMesh& mesh, int count, uint32_t seed) {
  const int nt = mesh.triangleCount();
  std::vector<double> cumulative(nt);
  double total = 0.0;
  for (int t = 0; t < nt; ++t) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(t, 0));
    const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(t, 1));
    const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(t, 2));
    total += 0.5 * (b - a).cross(c - a).norm();
    cumulative[t] = total;
  }
  SurfaceSamples s;
  s.points.resize(count, 3);
  s.normals.resize(count, 3);
  s.triangles.resize(count);
  s.barycentric.resize(count, 3);
  s.weights = Eigen::VectorXd::Constant(count, count > 0 ? total / count : 0.0);
  std::mt19937 rng(seed);  // mt19937's output sequence is fixed by the standard
  auto uniform = [&rng] { return static_cast<double>(rng()) / 4294967296.0; };
  for (int k = 0; k < count; ++k) {
    const double pick = uniform() * total;
    const int t = std::min<int>(
        nt - 1, static_cast<int>(std::upper_bound(cumulative.begin(), cumulative.end(), pick) -
                                 cumulative.begin()));
    double u = uniform(), v = uniform();
    if (u + v > 1.0) {  // fold the unit square onto the triangle
      u = 1.0 - u;
      v = 1.0 - v;
    }
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(t, 0));
    const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(t, 1));
    const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(t, 2));
    s.points.row(k) = a + u * (b - a) + v * (c - a);
    s.triangles(k) = t;
    s.barycentric.row(k) << 1.0 - u - v, u, v;
    const Eigen::Vector3d n = (b - a).cross(c - a);
    s.normals.row(k) = n.norm() > 0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::Zero();
  }
  return s;
}

namespace {

// Interleaves the low 10 bits of x, y, z.
uint32_t mortonCode(uint32_t x, uint32_t y, uint32_t z) {
  auto spread = [](uint32_t v) {
    v &= 0x3ffu;
    v = (v | (v << 16)) & 0x030000ffu;
    v = (v | (v << 8)) & 0x0300f00fu;
    v = (v | (v << 4)) & 0x030c30c3u;
    v = (v | (v << 2)) & 0x09249249u;
    return v;
  };
  return spread(x) | (spread(y) << 1) | (spread(z) << 2);
}

}  // namespace

EvenSampler::EvenSampler(const TriangleMesh& mesh) : mesh_(mesh) {
  const int nt = mesh.triangleCount();
  areas_.resize(nt);
  Points centroids(nt, 3);
  for (int t = 0; t < nt; ++t) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(t, 0));
    const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(t, 1));
    const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(t, 2));
    areas_[t] = 0.5 * (b - a).cross(c - a).norm();
    centroids.row(t) = (a + b + c) / 3.0;
    total_ += areas_[t];
  }
  if (nt == 0) return;
  const Eigen::RowVector3d low = centroids.colwise().minCoeff();
  const Eigen::RowVector3d extent = (centroids.colwise().maxCoeff() - low).cwiseMax(1e-300);
  std::vector<std::pair<uint32_t, int>> keyed;
  keyed.reserve(nt);
  for (int t = 0; t < nt; ++t) {
    if (!(areas_[t] > 0.0)) continue;
    const Eigen::RowVector3d q = (centroids.row(t) - low).cwiseQuotient(extent) * 1023.0;
    keyed.emplace_back(mortonCode(static_cast<uint32_t>(q.x()), static_cast<uint32_t>(q.y()),
                                  static_cast<uint32_t>(q.z())),
                       t);
  }
  std::sort(keyed.begin(), keyed.end());
  order_.reserve(keyed.size());
  for (const auto& [code, t] : keyed) order_.push_back(t);
}

SurfaceSamples evenSamples(const TriangleMesh& mesh, int count) {
  return EvenSampler(mesh).sample(count);
}

SurfaceSamples EvenSampler::sample(int count) const {
  if (count <= 0) throw std::invalid_argument("evenSamples: count must be positive");
  const TriangleMesh& mesh = mesh_;
  const double unit = total_ / count;      // the area one sample stands for
  std::vector<std::pair<int, int>> picks;  // (triangle, k): a k x k grid, or k = 0: centroid
  double accumulated = 0.5;                // the systematic picks sit half a step in
  long rows = 0;
  for (int t : order_) {
    const double share = areas_[t] / unit;
    if (share >= 0.5) {
      const int k = static_cast<int>(std::ceil(std::sqrt(share)));
      picks.emplace_back(t, k);
      rows += static_cast<long>(k) * k;
    } else {
      const double before = accumulated;
      accumulated += share;
      if (std::floor(accumulated) > std::floor(before)) {
        picks.emplace_back(t, 0);
        ++rows;
      }
    }
  }
  SurfaceSamples s;
  s.points.resize(rows, 3);
  s.normals.resize(rows, 3);
  s.triangles.resize(rows);
  s.barycentric.resize(rows, 3);
  s.weights.resize(rows);
  long row = 0;
  for (const auto& pick : picks) {
    // Named copies, not a structured binding: the lambda below captures them (clang 14, the
    // fuzzer's compiler, cannot capture bindings).
    const int t = pick.first, k = pick.second;
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(t, 0));
    const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(t, 1));
    const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(t, 2));
    const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
    auto emit = [&](double u, double v, double w) {
      s.points.row(row) = a + u * (b - a) + v * (c - a);
      s.normals.row(row) = n;
      s.triangles(row) = t;
      s.barycentric.row(row) << 1.0 - u - v, u, v;
      s.weights(row) = w;
      ++row;
    };
    if (k == 0) {
      emit(1.0 / 3.0, 1.0 / 3.0, unit);
      continue;
    }
    const double w = areas_[t] / (static_cast<double>(k) * k);
    for (int i = 0; i < k; ++i)
      for (int j = 0; i + j < k; ++j) {
        emit((i + 1.0 / 3.0) / k, (j + 1.0 / 3.0) / k, w);
        if (i + j + 2 <= k) emit((i + 2.0 / 3.0) / k, (j + 2.0 / 3.0) / k, w);
      }
  }
  return s;
}

}  // namespace dk
