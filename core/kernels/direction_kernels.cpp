#include "core/kernels/direction_kernels.h"

#include <algorithm>
#include <cmath>
#include <nanoflann.hpp>
#include <numbers>
#include <numeric>

namespace dk {

namespace {

using DirectionTree = nanoflann::KDTreeEigenMatrixAdaptor<Points, 3, nanoflann::metric_L2_Simple>;

// For unit vectors the nearest direction in Euclidean distance is the one of largest dot
// product; the k-d tree proposes, the exact dot products decide (ties: lowest index).
std::vector<int> vote(const Points& directions, const Points& normals) {
  const DirectionTree tree(3, std::cref(directions), 16);
  const int n = static_cast<int>(normals.rows());
  std::vector<int> node_vote(n, 0);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d u = normals.row(i);
    if (u.isZero()) continue;  // a degenerate normal votes for node 0, deterministically
    const double query[3] = {u.x(), u.y(), u.z()};
    Eigen::Index index[6];
    double d2[6];
    const size_t found = tree.index->knnSearch(query, 6, index, d2);
    int best = -1;
    double best_dot = -2.0;
    for (size_t r = 0; r < found; ++r) {
      const int j = static_cast<int>(index[r]);
      const double dot = directions.row(j).dot(u);
      if (dot > best_dot || (dot == best_dot && j < best)) {
        best_dot = dot;
        best = j;
      }
    }
    node_vote[i] = best;
  }
  return node_vote;
}

// The densest direction among the region's TR normals: a few mean-shift steps on the sphere
// from the eq. 4 normal, Gaussian weights of width `width` radians. A plain mean would be
// tilted by the edge nodes a region also holds (their normals bisect two faces).
Eigen::Vector3d dominantNormal(const Points& normals, const std::vector<int>& region,
                               const Eigen::Vector3d& start, double width) {
  Eigen::Vector3d current = start;
  for (int step = 0; step < 8; ++step) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int i : region) {
      const Eigen::Vector3d u = normals.row(i);
      const double angle = std::atan2(u.cross(current).norm(), u.dot(current));
      sum += std::exp(-(angle * angle) / (width * width)) * u;
    }
    if (!(sum.norm() > 1e-12)) break;
    current = sum.normalized();
  }
  return current;
}

bool isCandidate(int voted_nodes, int votes, const KernelOptions& o, double lambda) {
  return voted_nodes >= o.min_voted_nodes || static_cast<double>(votes) >= lambda;
}

}  // namespace

double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

SimplifiedNormalRepresentation computeDirectionKernels(const TessellatedSphere& sphere,
                                                       const Points& node_normals,
                                                       const KernelOptions& o) {
  const int n = sphere.nodeCount();
  const double lambda = o.lambda_fraction * n;
  SimplifiedNormalRepresentation snr;
  snr.node_vote = vote(sphere.directions, node_normals);
  snr.votes.assign(n, 0);
  for (int j : snr.node_vote) ++snr.votes[j];

  // Candidates by (I) or (II) on the whole patch, strongest first (ties: patch index).
  struct Candidate {
    int patch, votes;
  };
  std::vector<Candidate> candidates;
  for (int k = 0; k < sphere.patchCount(); ++k) {
    int voted = 0, votes = 0;
    for (int s : sphere.patches[k]) {
      voted += snr.votes[s] > 0;
      votes += snr.votes[s];
    }
    if (isCandidate(voted, votes, o, lambda)) candidates.push_back({k, votes});
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    return a.votes != b.votes ? a.votes > b.votes : a.patch < b.patch;
  });

  // Disjoint kernels: a candidate is accepted if what no earlier kernel took still meets (I)
  // or (II); it takes those nodes (spec §6, Decision).
  snr.ti_node_kernel.assign(n, -1);
  for (const Candidate& c : candidates) {
    DirectionKernel kernel;
    kernel.patch = c.patch;
    for (int s : sphere.patches[c.patch])
      if (snr.votes[s] > 0 && snr.ti_node_kernel[s] < 0) {
        kernel.ti_nodes.push_back(s);
        kernel.votes += snr.votes[s];
      }
    if (!isCandidate(static_cast<int>(kernel.ti_nodes.size()), kernel.votes, o, lambda)) continue;
    kernel.id = static_cast<int>(snr.kernels.size());
    std::sort(kernel.ti_nodes.begin(), kernel.ti_nodes.end());
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int s : kernel.ti_nodes) {
      snr.ti_node_kernel[s] = kernel.id;
      sum += snr.votes[s] * sphere.directions.row(s).transpose();
    }
    kernel.normal = sum.normalized();  // eq. 4, then unit length (Decision)
    kernel.amplitude_percent = 100.0 * kernel.votes / n;
    snr.kernels.push_back(std::move(kernel));
  }

  snr.node_kernel.assign(n, -1);
  for (int i = 0; i < n; ++i) {
    const int k = snr.ti_node_kernel[snr.node_vote[i]];
    snr.node_kernel[i] = k;
    if (k >= 0) snr.kernels[k].region.push_back(i);
  }
  // TI's cells are this wide: the resolution of eq. 4 and the width of the mean shift.
  const double cell = std::sqrt(4.0 * std::numbers::pi / n);
  for (DirectionKernel& k : snr.kernels)
    k.normal_refined = dominantNormal(node_normals, k.region, k.normal, cell);
  return snr;
}

}  // namespace dk
