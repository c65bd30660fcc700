#include "core/model/chart/spherical_parameterization.h"

#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/mesh/mesh_topology.h"
#include "core/mesh/vertex_triangles.h"
#include "core/util/errors.h"
#include "core/util/number_text.h"

// KSB12 below: Kazhdan, Solomon and Ben-Chen, "Can mean-curvature flow be modified to be
// non-singular?", SGP 2012.

namespace dk {
namespace {

// Column-major, so that the three coordinates are three contiguous right-hand sides.
using Embedding = Eigen::Matrix<double, Eigen::Dynamic, 3>;
using SparseMatrix = Eigen::SparseMatrix<double>;

// A triangle whose largest |cot| exceeds this (an angle below ~0.006 degrees, or zero area) has
// its three cotangents scaled down together; see cotangents() for why together.
constexpr double kMaxCotangent = 1e4;
// Edges whose opposite cotangents sum to more than minus this count as Delaunay (rounding).
constexpr double kDelaunayTolerance = 1e-10;
// Vertex masses are kept above this fraction of the mean mass, so that M + dt S stays definite
// even where a vertex's area has collapsed and its triangles carry no stiffness.
constexpr double kMassFloor = 1e-14;
// The flow has stalled when this many steps have not made the roundest embedding rounder by
// the fraction kStallImprovement.
constexpr int kStallSteps = 8;
constexpr double kStallImprovement = 0.01;
// Sweeps of untangle() before the inverted triangles left are reported.
constexpr int kUntangleSweeps = 10;
// Moebius centring stops once the weighted centroid of the image is this close to the origin.
constexpr double kCentroidTolerance = 1e-6;
// Largest |c| of one centring step, so that the inversion centre stays well inside the ball.
constexpr double kMaxMobiusStep = 0.5;
// Step halvings tried before a centring step is given up.
constexpr int kMobiusBacktracks = 10;

Eigen::Vector3d point(const Embedding& x, int i) { return x.row(i).transpose(); }

// The input surface as an intrinsic triangulation: edge lengths only, so that edges can be
// flipped without moving a vertex. Half-edge h runs from vertex from[h] to from[next[h]];
// twin[h] runs the other way in the neighbouring triangle; length[h] == length[twin[h]].
struct IntrinsicTriangulation {
  std::vector<int> from, next, twin;
  std::vector<double> length;
};

// Closed, edge-manifold and consistently oriented (checked before), so every half-edge has a
// twin.
IntrinsicTriangulation intrinsicTriangulation(const Embedding& x, const Triangles& triangles) {
  const int count = 3 * static_cast<int>(triangles.rows());
  IntrinsicTriangulation mesh;
  mesh.from.resize(count);
  mesh.next.resize(count);
  mesh.twin.assign(count, -1);
  mesh.length.resize(count);
  std::vector<std::pair<std::pair<int, int>, int>> directed(count);
  for (int f = 0; f < triangles.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int h = 3 * f + k;
      const int a = triangles(f, k);
      const int b = triangles(f, (k + 1) % 3);
      mesh.from[h] = a;
      mesh.next[h] = 3 * f + (k + 1) % 3;
      mesh.length[h] = (point(x, b) - point(x, a)).norm();
      directed[h] = {{a, b}, h};
    }
  }
  std::sort(directed.begin(), directed.end());
  for (int h = 0; h < count; ++h) {
    const int a = mesh.from[h];
    const int b = mesh.from[mesh.next[h]];
    const auto it = std::lower_bound(directed.begin(), directed.end(),
                                     std::make_pair(std::make_pair(b, a), -1));
    mesh.twin[h] = it->second;
  }
  return mesh;
}

// Twice the area of a triangle with these side lengths, by Kahan's rearrangement of Heron's
// formula, which stays accurate for needles; 0 where rounding breaks the triangle inequality.
double doubleArea(double a, double b, double c) {
  if (a < b) std::swap(a, b);
  if (b < c) std::swap(b, c);
  if (a < b) std::swap(a, b);
  const double product = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
  return product > 0.0 ? 0.5 * std::sqrt(product) : 0.0;
}

// The cotangents at the three corners of the triangle of half-edge h, corner k opposite
// half-edge k of (h, next h, next next h).
//
// cot(theta_k) = d_k / 2A with d_k the dot product of the two sides at the corner: all three
// share the denominator. Clamping them one by one would break the identity
// cot a cot b + cot b cot c + cot c cot a = 1 that keeps the triangle's stiffness positive
// semi-definite, so a near-degenerate triangle gets a larger common denominator instead: its
// three cotangents shrink by one factor, stay semi-definite and are finite even at zero area.
std::array<double, 3> cotangents(const IntrinsicTriangulation& mesh, int h) {
  const int hs[3] = {h, mesh.next[h], mesh.next[mesh.next[h]]};
  const double l[3] = {mesh.length[hs[0]], mesh.length[hs[1]], mesh.length[hs[2]]};
  std::array<double, 3> d;
  for (int k = 0; k < 3; ++k) {
    const double o = l[k], p = l[(k + 1) % 3], q = l[(k + 2) % 3];
    d[k] = 0.5 * (p * p + q * q - o * o);
  }
  const double largest = std::max({std::abs(d[0]), std::abs(d[1]), std::abs(d[2])});
  const double denominator = std::max(doubleArea(l[0], l[1], l[2]), largest / kMaxCotangent);
  std::array<double, 3> cot{0.0, 0.0, 0.0};
  if (denominator > 0.0) {  // else all three corners coincide: no stiffness at all
    for (int k = 0; k < 3; ++k) cot[k] = d[k] / denominator;
  }
  return cot;
}

double oppositeCotangent(const IntrinsicTriangulation& mesh, int h) {
  return cotangents(mesh, h)[0];
}

// Flips the edge of h and twin[h]: triangles (a, b, c) and (b, a, d) become (c, a, d) and
// (d, b, c). The new length comes from laying the two triangles out flat in the plane, which
// is what the intrinsic metric says the quadrilateral is. False if the edge cannot be flipped.
bool flipEdge(IntrinsicTriangulation& mesh, int h) {
  const int t = mesh.twin[h];
  const int h1 = mesh.next[h], h2 = mesh.next[h1];
  const int t1 = mesh.next[t], t2 = mesh.next[t1];
  if (t == h1 || t == h2) return false;  // both sides of the edge are one triangle
  const int c = mesh.from[h2], d = mesh.from[t2];
  if (c == d) return false;  // the new edge would be a loop
  const double ab = mesh.length[h];
  if (!(ab > 0.0)) return false;
  // a at the origin, b on the positive x axis, c above it and d below.
  const auto layout = [ab](double to_a, double to_b) {
    const double along = (ab * ab + to_a * to_a - to_b * to_b) / (2.0 * ab);
    return Eigen::Vector2d(along, std::sqrt(std::max(to_a * to_a - along * along, 0.0)));
  };
  const Eigen::Vector2d pc = layout(mesh.length[h2], mesh.length[h1]);
  Eigen::Vector2d pd = layout(mesh.length[t1], mesh.length[t2]);
  pd.y() = -pd.y();
  const double cd = (pc - pd).norm();

  mesh.from[h] = d;
  mesh.from[t] = c;
  mesh.length[h] = mesh.length[t] = cd;
  mesh.next[h2] = t1;  // c -> a -> d -> c
  mesh.next[t1] = h;
  mesh.next[h] = h2;
  mesh.next[t2] = h1;  // d -> b -> c -> d
  mesh.next[h1] = t;
  mesh.next[t] = t2;
  return true;
}

// Flips edges until every edge is locally Delaunay (opposite cotangents sum to >= 0), which
// Bobenko and Springborn (Discrete Comput. Geom. 2007) show terminates in the intrinsic
// Delaunay triangulation of the same surface. Its cotangent weights are all non-negative, so
// the flow obeys a discrete maximum principle and the exponentially shrunk images of thin
// protrusions rarely fold. With the input's own weights, 16% of them negative on dino.off,
// its feet come out with two folded triangles; with these, one cap, which untangle() mends.
void makeDelaunay(IntrinsicTriangulation& mesh) {
  const int count = static_cast<int>(mesh.from.size());
  std::vector<int> queue;
  std::vector<char> queued(count, 0);
  for (int h = 0; h < count; ++h) {
    if (h < mesh.twin[h]) {
      queue.push_back(h);
      queued[h] = 1;
    }
  }
  // A guard for rounding: far more flips than any real mesh needs.
  long budget = 100L * count;
  std::size_t head = 0;
  while (head < queue.size() && budget-- > 0) {
    const int h = queue[head++];
    queued[h] = 0;
    if (oppositeCotangent(mesh, h) + oppositeCotangent(mesh, mesh.twin[h]) >= -kDelaunayTolerance) {
      continue;
    }
    const int t = mesh.twin[h];
    const int sides[4] = {mesh.next[h], mesh.next[mesh.next[h]], mesh.next[t],
                          mesh.next[mesh.next[t]]};
    if (!flipEdge(mesh, h)) continue;
    for (int side : sides) {
      const int e = std::min(side, mesh.twin[side]);
      if (!queued[e]) {
        queue.push_back(e);
        queued[e] = 1;
      }
    }
    if (head > static_cast<std::size_t>(count)) {  // keep the queue's storage bounded
      queue.erase(queue.begin(), queue.begin() + static_cast<std::ptrdiff_t>(head));
      head = 0;
    }
  }
}

// Cotangent stiffness S = -L (Pinkall and Polthier 1993) of the intrinsic Delaunay
// triangulation of the input surface (Bobenko and Springborn 2007): the same surface and the
// same vertices, so S is V x V like the input's own. KSB12 freeze S at t = 0 and let only the
// mass matrix follow the flow, which removes the division by vanishing areas that makes
// ordinary mean curvature flow pinch.
SparseMatrix cotangentStiffness(const Embedding& x, const Triangles& triangles) {
  IntrinsicTriangulation mesh = intrinsicTriangulation(x, triangles);
  makeDelaunay(mesh);
  const int vertex_count = static_cast<int>(x.rows());
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(4 * mesh.from.size() + vertex_count);
  // Every diagonal entry exists, so the mass can always be added in place.
  for (int i = 0; i < vertex_count; ++i) entries.emplace_back(i, i, 0.0);
  std::vector<char> done(mesh.from.size(), 0);
  for (int h = 0; h < static_cast<int>(mesh.from.size()); ++h) {
    if (done[h]) continue;
    const int hs[3] = {h, mesh.next[h], mesh.next[mesh.next[h]]};
    const std::array<double, 3> cot = cotangents(mesh, h);
    for (int k = 0; k < 3; ++k) {
      done[hs[k]] = 1;
      // Edge of half-edge k, weight cot(theta_k) / 2.
      const int i = mesh.from[hs[k]];
      const int j = mesh.from[mesh.next[hs[k]]];
      const double w = 0.5 * cot[k];
      entries.emplace_back(i, j, -w);
      entries.emplace_back(j, i, -w);
      entries.emplace_back(i, i, w);
      entries.emplace_back(j, j, w);
    }
  }
  SparseMatrix stiffness(vertex_count, vertex_count);
  stiffness.setFromTriplets(entries.begin(), entries.end());
  return stiffness;
}

// Barycentric lumped mass: a third of the area of every incident triangle (KSB12 use the lumped
// mass of the current surface).
Eigen::VectorXd vertexMasses(const Embedding& x, const Triangles& triangles) {
  Eigen::VectorXd mass = Eigen::VectorXd::Zero(x.rows());
  for (int f = 0; f < triangles.rows(); ++f) {
    const Eigen::Vector3d a = point(x, triangles(f, 0));
    const double third =
        (point(x, triangles(f, 1)) - a).cross(point(x, triangles(f, 2)) - a).norm() / 6.0;
    for (int k = 0; k < 3; ++k) mass[triangles(f, k)] += third;
  }
  return mass;
}

// Moves the area centroid (= mass-weighted vertex mean for the barycentric mass) to the origin
// and scales to unit area; `mass` is rescaled with it. Working about the origin keeps the
// precision for the coordinates rather than for a drift. False if the area is not positive.
bool centreToUnitArea(Embedding& x, Eigen::VectorXd& mass) {
  const double area = mass.sum();
  if (!(area > 0.0) || !std::isfinite(area)) return false;
  const Eigen::RowVector3d centroid = (mass.transpose() * x) / area;
  x = (x.rowwise() - centroid) / std::sqrt(area);
  mass /= area;
  return true;
}

// (max - min) / mean of the vertices' distances from the origin (the area centroid).
double sphericity(const Embedding& x) {
  const Eigen::VectorXd r = x.rowwise().norm();
  const double mean = r.mean();
  return mean > 0.0 ? (r.maxCoeff() - r.minCoeff()) / mean
                    : std::numeric_limits<double>::infinity();
}

// det(a, b, c) written as a . ((b - a) x (c - a)), which keeps its precision when the three
// points nearly coincide (the tiny images of thin protrusions).
double orientation(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  return a.dot((b - a).cross(c - a));
}

int countInverted(const Embedding& u, const Triangles& triangles) {
  int inverted = 0;
  for (int f = 0; f < triangles.rows(); ++f) {
    const double det = orientation(point(u, triangles(f, 0)), point(u, triangles(f, 1)),
                                   point(u, triangles(f, 2)));
    if (!(det > 0.0)) ++inverted;  // NaN counts as inverted
  }
  return inverted;
}

// The hyperbolic translation of the Poincare ball taking c (|c| < 1) to the origin, restricted
// to the unit sphere: a Moebius map, so the composition stays conformal and orientation
// preserving. It fixes +-c/|c| and expands the neighbourhood of c/|c| by (1 + |c|) / (1 - |c|).
Eigen::Vector3d mobius(const Eigen::Vector3d& u, const Eigen::Vector3d& c) {
  const Eigen::Vector3d d = u - c;
  return ((1.0 - c.squaredNorm()) / d.squaredNorm() * d - c).normalized();
}

Eigen::Vector3d weightedCentroid(const Embedding& u, const Eigen::VectorXd& weights) {
  return (weights.transpose() * u).transpose();
}

// Moebius centring. The conformal map is unique only up to the Moebius maps of the sphere; the
// canonical one puts the centroid of the image, weighted by input area, at the origin (the
// conformal barycentre of Douady and Earle, Acta Math. 1986; the normalisation of Gu et al.,
// IEEE TMI 2004). It balances the surface over the sphere and usually lowers the area
// distortion, but not always: on a dumbbell (spool.off) it shares the sphere between the two
// ends at the expense of the neck.
// Near the identity, phi_c moves u by -2 (c - (c.u) u), so the centroid g moves by -2 (I - C) c
// with C = sum w u u^T: each (Newton) step solves for the c that cancels g, then halves it
// until the centroid shrinks without new inverted triangles. Returns |g| at the end.
double centreByMobius(Embedding& u, const Eigen::VectorXd& weights, const Triangles& triangles,
                      int max_steps) {
  Eigen::Vector3d g = weightedCentroid(u, weights);
  int inverted = countInverted(u, triangles);
  Embedding trial(u.rows(), 3);
  for (int step = 0; step < max_steps && g.norm() > kCentroidTolerance; ++step) {
    Eigen::Matrix3d jacobian = 2.0 * Eigen::Matrix3d::Identity();
    for (int i = 0; i < u.rows(); ++i) {
      const Eigen::Vector3d p = point(u, i);
      jacobian -= 2.0 * weights[i] * p * p.transpose();
    }
    // I - C is semi-definite; it is singular only if all the weight lies on one line.
    jacobian += 1e-12 * Eigen::Matrix3d::Identity();
    Eigen::Vector3d c = jacobian.ldlt().solve(g);
    if (!c.allFinite()) break;
    if (c.norm() > kMaxMobiusStep) c *= kMaxMobiusStep / c.norm();
    bool accepted = false;
    for (int halving = 0; halving < kMobiusBacktracks && !accepted; ++halving, c *= 0.5) {
      for (int i = 0; i < u.rows(); ++i) trial.row(i) = mobius(point(u, i), c).transpose();
      const Eigen::Vector3d g_trial = weightedCentroid(trial, weights);
      if (!(g_trial.norm() < g.norm())) continue;
      const int inverted_trial = countInverted(trial, triangles);
      if (inverted_trial > inverted) continue;
      u = trial;
      g = g_trial;
      inverted = inverted_trial;
      accepted = true;
    }
    if (!accepted) break;
  }
  return g.norm();
}

void checkIndices(const TriangleMesh& mesh, const char* caller) {
  const int vertex_count = mesh.vertexCount();
  if ((mesh.triangles.array() < 0).any() || (mesh.triangles.array() >= vertex_count).any()) {
    throw std::invalid_argument(std::string(caller) + ": a triangle index is out of range");
  }
}

// Why `mesh` is not a closed, outward-oriented, genus-0 surface without unused vertices; empty
// if it is one.
std::string topologyProblem(const TriangleMesh& mesh) {
  for (int f = 0; f < mesh.triangleCount(); ++f) {
    const auto t = mesh.triangles.row(f);
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) {
      return "triangle " + std::to_string(f) + " repeats a vertex";
    }
  }
  std::vector<char> used(mesh.vertexCount(), 0);
  for (int f = 0; f < mesh.triangleCount(); ++f)
    for (int k = 0; k < 3; ++k) used[mesh.triangles(f, k)] = 1;
  const auto unused = std::count(used.begin(), used.end(), 0);
  if (unused > 0) {
    return std::to_string(unused) + " vertices are used by no triangle (their mass would be zero)";
  }

  const MeshTopology topology = analyzeTopology(mesh);
  if (!topology.watertight || topology.components != 1 || topology.genus != 0) {
    std::string reason;
    for (const std::string& warning : topologyWarnings(topology)) {
      reason += (reason.empty() ? "" : "; ") + warning;
    }
    if (reason.empty()) reason = "not a closed, orientable 2-manifold";
    return "not a closed genus-0 surface: " + reason;
  }

  // Signed volume about a vertex of the mesh, for precision far from the origin.
  const Eigen::Vector3d r = mesh.vertices.row(mesh.triangles(0, 0)).transpose();
  double volume = 0.0;
  for (int f = 0; f < mesh.triangleCount(); ++f) {
    volume += (mesh.vertices.row(mesh.triangles(f, 0)).transpose() - r)
                  .dot((mesh.vertices.row(mesh.triangles(f, 1)).transpose() - r)
                           .cross(mesh.vertices.row(mesh.triangles(f, 2)).transpose() - r));
  }
  if (!(volume > 0.0)) {
    return "the triangles face inward (enclosed volume " + significantDigits(volume / 6.0) +
           "); the map would come out inverted";
  }
  return {};
}

void checkOptions(const SphericalParameterizationOptions& options) {
  if (options.max_iterations < 0) {
    throw OptionError("spherical_parameterization.max_iterations", "must be >= 0");
  }
  if (!(options.time_step > 0.0) || !std::isfinite(options.time_step)) {
    throw OptionError("spherical_parameterization.time_step", "must be positive and finite");
  }
  if (!(options.sphericity_tolerance >= 0.0) || !std::isfinite(options.sphericity_tolerance)) {
    throw OptionError("spherical_parameterization.sphericity_tolerance", "must be >= 0 and finite");
  }
  if (options.mobius_iterations < 0) {
    throw OptionError("spherical_parameterization.mobius_iterations", "must be >= 0");
  }
}

// Where the flow stopped: the roundest embedding it reached, centred, at unit area.
struct FlowOutcome {
  Embedding x;
  int iterations = 0;
  double sphericity = 0.0;
  bool converged = false;
  std::string failure;  // a numerical failure: no map then
};

// Conformalized mean curvature flow (KSB12): semi-implicit steps
// (M_t + dt S) x_{t+1} = M_t x_t with S the stiffness of the input and M_t the lumped mass of
// the current surface, re-centred and rescaled to unit area after every step.
//
// The discrete flow does not end on an exact sphere: it stalls at a spread set by the mesh
// (2.5e-3 on the mustard bottle scan; a 12-vertex L prism never gets rounder than its input's
// 0.8), and then drifts along the Moebius maps of
// the sphere, to which it is blind, until the surface degenerates. So it stops at
// the tolerance, or once kStallSteps steps have not improved the roundest embedding by 1%,
// and returns that roundest embedding. Steps of 0.1 to 1 (of the unit area) end alike on the
// test meshes in 15 to 30 steps; at 0.05 spool.off stalls at sphericity 0.6 instead of 0.03.
FlowOutcome flowToSphere(Embedding x, Eigen::VectorXd mass, const Triangles& triangles,
                         const SphericalParameterizationOptions& options) {
  const int vertex_count = static_cast<int>(x.rows());
  // At unit area the time step is a fraction of the area, whatever the input's size.
  SparseMatrix system = options.time_step * cotangentStiffness(x, triangles);
  system.makeCompressed();
  std::vector<Eigen::Index> diagonal(vertex_count, -1);
  for (int j = 0; j < vertex_count; ++j) {
    for (auto p = system.outerIndexPtr()[j]; p < system.outerIndexPtr()[j + 1]; ++p) {
      if (system.innerIndexPtr()[p] == j) diagonal[j] = p;
    }
  }
  const Eigen::VectorXd stiffness_values =
      Eigen::Map<const Eigen::VectorXd>(system.valuePtr(), system.nonZeros());

  FlowOutcome outcome;
  outcome.sphericity = sphericity(x);
  outcome.converged = outcome.sphericity < options.sphericity_tolerance;
  outcome.x = x;
  if (outcome.converged) return outcome;

  // The pattern of M + dt S never changes: order and analyse it once, factorise every step.
  Eigen::SimplicialLDLT<SparseMatrix> solver;
  solver.analyzePattern(system);
  if (solver.info() != Eigen::Success) {
    outcome.failure = "the symbolic analysis of the flow matrix failed";
    return outcome;
  }
  const double mass_floor = kMassFloor / vertex_count;
  int best_step = 0;
  for (int step = 1; step <= options.max_iterations; ++step) {
    outcome.iterations = step;
    mass = mass.cwiseMax(mass_floor);
    Eigen::Map<Eigen::VectorXd>(system.valuePtr(), system.nonZeros()) = stiffness_values;
    for (int i = 0; i < vertex_count; ++i) system.valuePtr()[diagonal[i]] += mass[i];
    solver.factorize(system);
    // M + dt S is symmetric positive definite in exact arithmetic (S semi-definite, M > 0);
    // a failed or indefinite factorisation means the input defeated the clamp.
    if (solver.info() != Eigen::Success || !(solver.vectorD().minCoeff() > 0.0)) {
      outcome.failure =
          "flow step " + std::to_string(step) + ": the system matrix is not positive definite";
      return outcome;
    }
    const Embedding rhs = mass.asDiagonal() * x;
    x = solver.solve(rhs);
    mass = vertexMasses(x, triangles);
    if (!x.allFinite() || !centreToUnitArea(x, mass)) {
      outcome.failure = "flow step " + std::to_string(step) + ": the surface degenerated";
      return outcome;
    }
    const double spread = sphericity(x);
    if (spread < (1.0 - kStallImprovement) * outcome.sphericity) {
      outcome.sphericity = spread;
      outcome.x = x;
      best_step = step;
    }
    if (outcome.sphericity < options.sphericity_tolerance) break;
    if (step - best_step >= kStallSteps) break;
  }
  outcome.converged = outcome.sphericity < options.sphericity_tolerance ||
                      outcome.iterations - best_step >= kStallSteps;
  return outcome;
}

int countInvertedAround(const Embedding& u, const Triangles& triangles,
                        const VertexTriangles& around, int v) {
  int inverted = 0;
  for (int i = around.begin[v]; i < around.begin[v + 1]; ++i) {
    const int f = around.triangles[i];
    const double det = orientation(point(u, triangles(f, 0)), point(u, triangles(f, 1)),
                                   point(u, triangles(f, 2)));
    if (!(det > 0.0)) ++inverted;
  }
  return inverted;
}

// The discrete flow is conformal only approximately, triangle by triangle, and a cap (an
// angle near 180 degrees: dino.off has one of 162 degrees in a foot that the flow shrinks by
// 1e-11) can come out inverted with its apex just across the opposite edge. Each vertex of an
// inverted triangle moves to the normalised mean of its neighbours (a Tutte step on the
// sphere) when that lowers the inverted count around it. The mean is taken over offsets from
// the vertex, which are exact for nearby points, so that it stays accurate in such clusters.
// Returns the number of vertices moved.
int untangle(Embedding& u, const Triangles& triangles) {
  const VertexTriangles around = vertexTriangles(triangles, static_cast<int>(u.rows()));
  int moved = 0;
  for (int sweep = 0; sweep < kUntangleSweeps; ++sweep) {
    std::vector<int> suspects;
    for (int f = 0; f < triangles.rows(); ++f) {
      const double det = orientation(point(u, triangles(f, 0)), point(u, triangles(f, 1)),
                                     point(u, triangles(f, 2)));
      if (!(det > 0.0))
        suspects.insert(suspects.end(), {triangles(f, 0), triangles(f, 1), triangles(f, 2)});
    }
    if (suspects.empty()) break;
    std::sort(suspects.begin(), suspects.end());
    suspects.erase(std::unique(suspects.begin(), suspects.end()), suspects.end());
    bool changed = false;
    for (int v : suspects) {
      const Eigen::Vector3d p = point(u, v);
      Eigen::Vector3d offset = Eigen::Vector3d::Zero();
      int neighbours = 0;
      for (int i = around.begin[v]; i < around.begin[v + 1]; ++i) {
        const int f = around.triangles[i];
        // The vertex after v in each incident triangle: every neighbour once on a closed mesh.
        const int k = triangles(f, 0) == v ? 0 : triangles(f, 1) == v ? 1 : 2;
        offset += point(u, triangles(f, (k + 1) % 3)) - p;
        ++neighbours;
      }
      const Eigen::Vector3d candidate = (p + offset / neighbours).normalized();
      const int before = countInvertedAround(u, triangles, around, v);
      u.row(v) = candidate.transpose();
      if (countInvertedAround(u, triangles, around, v) < before) {
        ++moved;
        changed = true;
      } else {
        u.row(v) = p.transpose();
      }
    }
    if (!changed) break;
  }
  return moved;
}

}  // namespace

SphericalParameterization parameterizeOnSphere(const TriangleMesh& mesh_unit,
                                               const SphericalParameterizationOptions& options) {
  if (mesh_unit.vertexCount() == 0 || mesh_unit.triangleCount() == 0) {
    throw std::invalid_argument("parameterizeOnSphere: the mesh is empty");
  }
  checkIndices(mesh_unit, "parameterizeOnSphere");
  if (!mesh_unit.vertices.allFinite()) {
    throw std::invalid_argument("parameterizeOnSphere: a vertex coordinate is not finite");
  }
  checkOptions(options);

  SphericalParameterization result;
  result.failure = topologyProblem(mesh_unit);
  if (!result.failure.empty()) return result;

  const Triangles& triangles = mesh_unit.triangles;
  Embedding x = mesh_unit.vertices;
  Eigen::VectorXd mass = vertexMasses(x, triangles);
  if (!centreToUnitArea(x, mass)) {
    result.failure = "the surface has zero area";
    return result;
  }
  // The input's share of area per vertex: the weights of the Moebius centring.
  const Eigen::VectorXd input_weights = mass;

  FlowOutcome flow = flowToSphere(std::move(x), std::move(mass), triangles, options);
  result.iterations = flow.iterations;
  result.sphericity = flow.sphericity;
  if (!flow.failure.empty()) {
    result.failure = flow.failure;
    return result;
  }

  // Radial projection from the area centroid, which sits at the origin.
  const Eigen::VectorXd radius = flow.x.rowwise().norm();
  if (!(radius.minCoeff() > 0.0)) {
    result.failure = "a vertex sits at the centroid: the surface is not star-shaped";
    return result;
  }
  Embedding u = radius.cwiseInverse().asDiagonal() * flow.x;

  result.centroid_offset = centreByMobius(u, input_weights, triangles, options.mobius_iterations);
  result.untangled_vertices = untangle(u, triangles);
  result.inverted_triangles = countInverted(u, triangles);
  result.sphere_positions = u;
  result.valid = flow.converged && result.inverted_triangles == 0;
  if (!flow.converged) {
    result.failure = "the flow had not settled after " + std::to_string(options.max_iterations) +
                     " steps (sphericity " + significantDigits(result.sphericity) + ", tolerance " +
                     significantDigits(options.sphericity_tolerance) + ")";
  } else if (result.inverted_triangles > 0) {
    result.failure = std::to_string(result.inverted_triangles) +
                     " triangles are inverted on the sphere (the map folds)";
  }
  return result;
}

double areaDistortion(const TriangleMesh& mesh, const Points& sphere_positions) {
  if (sphere_positions.rows() != mesh.vertexCount() || mesh.triangleCount() == 0) {
    throw std::invalid_argument(
        "areaDistortion: need one sphere position per vertex and at least one triangle");
  }
  checkIndices(mesh, "areaDistortion");
  const int face_count = mesh.triangleCount();
  std::vector<double> surface(face_count), sphere(face_count);
  double surface_total = 0.0, sphere_total = 0.0;
  for (int f = 0; f < face_count; ++f) {
    Eigen::Vector3d p[3], u[3];
    for (int k = 0; k < 3; ++k) {
      p[k] = mesh.vertices.row(mesh.triangles(f, k)).transpose();
      u[k] = sphere_positions.row(mesh.triangles(f, k)).transpose().normalized();
    }
    surface[f] = 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
    // Signed solid angle (Van Oosterom and Strackee 1983): the exact spherical area.
    sphere[f] = 2.0 * std::atan2(orientation(u[0], u[1], u[2]),
                                 1.0 + u[0].dot(u[1]) + u[1].dot(u[2]) + u[2].dot(u[0]));
    surface_total += surface[f];
    sphere_total += sphere[f];
  }
  if (!(surface_total > 0.0) || !(sphere_total > 0.0)) {
    return std::numeric_limits<double>::infinity();
  }
  // (ratio, share of the surface) per triangle of positive area, sorted by ratio.
  std::vector<std::pair<double, double>> ratio;
  ratio.reserve(face_count);
  for (int f = 0; f < face_count; ++f) {
    if (surface[f] > 0.0) {
      ratio.emplace_back((sphere[f] / sphere_total) / (surface[f] / surface_total),
                         surface[f] / surface_total);
    }
  }
  std::sort(ratio.begin(), ratio.end());
  // Percentiles of the surface area, not of the triangle count, so that the figure describes
  // the map and not how finely each region happens to be meshed.
  auto percentile = [&ratio](double q) {
    double share = 0.0;
    for (const auto& [value, weight] : ratio) {
      share += weight;
      if (share >= q) return value;
    }
    return ratio.back().first;
  };
  const double low = percentile(0.1);
  const double high = percentile(0.9);
  return low > 0.0 ? high / low : std::numeric_limits<double>::infinity();
}

}  // namespace dk
