#include "core/quality/ferrari_canny.h"

#include <libqhull_r/qhull_ra.h>  // has its own extern "C"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>
#include <string>

#include "core/util/errors.h"

namespace dk {

namespace {

// An orthonormal tangent basis of unit n without a branch cut in the open upper and lower
// half-spaces (Duff et al. 2017, "Building an orthonormal basis, revisited"). Deterministic,
// and axis-aligned for axis-aligned normals.
void tangentBasis(const Eigen::Vector3d& n, Eigen::Vector3d& t1, Eigen::Vector3d& t2) {
  const double sign = std::copysign(1.0, n.z());
  const double a = -1.0 / (sign + n.z());
  const double b = n.x() * n.y() * a;
  t1 = {1.0 + sign * n.x() * n.x() * a, sign * b, -sign * n.x()};
  t2 = {b, sign + n.y() * n.y() * a, -n.y()};
}

// Qhull writes warnings and errors to a FILE*; they go to /dev/null (one per thread, kept
// open) so that nothing reaches the user's terminal.
struct NullSink {
  FILE* file = std::fopen("/dev/null", "w");
  NullSink() {
    if (!file) file = std::tmpfile();
  }
  ~NullSink() {
    if (file) std::fclose(file);
  }
  NullSink(const NullSink&) = delete;
  NullSink& operator=(const NullSink&) = delete;
};

FILE* qhullMessages() {
  thread_local NullSink sink;
  return sink.file;
}

// The smallest distance from the origin to a facet plane of the hull of `wrenches` (negative
// if the origin is outside some facet), or nothing when Qhull fails.
std::optional<double> smallestFacetOffset(const Wrenches& wrenches, const char* options) {
  // Qhull may scale or reorder its input in place: give it a copy (one point per column of a
  // column-major 6 x n matrix, so contiguous).
  const int count = static_cast<int>(wrenches.cols());
  std::vector<coordT> points(wrenches.data(), wrenches.data() + 6 * count);
  std::string command = options;
  FILE* messages = qhullMessages();
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, messages);
  const int exit_code =
      qh_new_qhull(qh, 6, count, points.data(), False, command.data(), nullptr, messages);
  std::optional<double> result;
  if (exit_code == 0) {
    // Facet hyperplanes are normal·x + offset = 0 with outward unit normals: the origin is
    // inside every facet iff every offset is negative, at distance -offset from each.
    double smallest = std::numeric_limits<double>::infinity();
    facetT* facet;
    FORALLfacets { smallest = std::min(smallest, -facet->offset); }
    result = smallest;
  }
  qh_freeqhull(qh, !qh_ALL);
  int short_memory = 0, long_memory = 0;
  qh_memfreeshort(qh, &short_memory, &long_memory);
  return result;
}

}  // namespace

void validate(const EpsilonOptions& o) {
  if (!(o.mu >= 0.0 && o.mu <= 10.0)) throw OptionError("epsilon.mu", "must be in [0, 10]");
  if (!(o.torsion >= 0.0 && o.torsion <= 10.0))
    throw OptionError("epsilon.torsion", "must be in [0, 10]");
  if (o.cone_edges < 3 || o.cone_edges > 64)
    throw OptionError("epsilon.cone_edges", "must be in 3..64");
}

Eigen::Matrix<double, 3, Eigen::Dynamic> frictionConeEdges(const Eigen::Vector3d& n,
                                                           const EpsilonOptions& o) {
  Eigen::Vector3d t1, t2;
  tangentBasis(n, t1, t2);
  Eigen::Matrix<double, 3, Eigen::Dynamic> edges(3, o.cone_edges);
  for (int j = 0; j < o.cone_edges; ++j) {
    const double phi = 2.0 * std::numbers::pi * j / o.cone_edges;
    edges.col(j) = n + o.mu * (std::cos(phi) * t1 + std::sin(phi) * t2);
  }
  return edges;
}

Wrenches contactWrenches(const std::vector<Contact>& contacts, const Eigen::Vector3d& reference,
                         double r_max, const EpsilonOptions& o) {
  const int m = o.cone_edges;
  Wrenches w(6, static_cast<Eigen::Index>(contacts.size()) * (m + 2));
  Eigen::Index column = 0;
  auto add = [&](const Eigen::Vector3d& force, const Eigen::Vector3d& torque) {
    w.col(column).head<3>() = force;
    w.col(column).tail<3>() = torque;
    ++column;
  };
  for (const Contact& c : contacts) {
    const Eigen::Vector3d n = -c.normal.normalized();  // the finger pushes inwards
    const Eigen::Vector3d arm = (c.point - reference) / r_max;
    const Eigen::Matrix<double, 3, Eigen::Dynamic> edges = frictionConeEdges(n, o);
    for (int j = 0; j < m; ++j) add(edges.col(j), arm.cross(edges.col(j)));
    // The torsional moment needs the normal force that carries it: (n, ±γ n) on top of the
    // normal force's own torque, i.e. |τ_n| <= γ R_max f_n coupled linearly with friction.
    add(n, arm.cross(n) + o.torsion * n);
    add(n, arm.cross(n) - o.torsion * n);
  }
  return w;
}

double hullEpsilon(const Wrenches& wrenches) {
  const int count = static_cast<int>(wrenches.cols());
  if (count <= 6 || !wrenches.allFinite()) return 0.0;
  // If every wrench lies within σ_min of a hyperplane through the origin then ε <= σ_min
  // (the hull's support in that direction is at most max_k |u·w_k| <= σ_min). This is also
  // the exact degenerate case (hard fingers on a line), which Qhull would reject as flat.
  const Eigen::JacobiSVD<Eigen::Matrix<double, Eigen::Dynamic, 6>> svd(wrenches.transpose());
  if (svd.singularValues()(5) <= kEpsilonZero) return 0.0;

  // Without facet merging Qhull is three times faster (coplanar wrenches, as in symmetric
  // grasps, are then triangulated: the facet planes and offsets are the same). Should it
  // report a precision error, retry with its default merging, which resolves those.
  std::optional<double> epsilon = smallestFacetOffset(wrenches, "qhull Pp Q0");
  if (!epsilon) epsilon = smallestFacetOffset(wrenches, "qhull Pp");
  if (!epsilon) return 0.0;  // a flat hull (all wrenches in an affine subspace)
  return *epsilon > kEpsilonZero && std::isfinite(*epsilon) ? *epsilon : 0.0;
}

double ferrariCannyEpsilon(const std::vector<Contact>& contacts, const Eigen::Vector3d& reference,
                           double r_max, const EpsilonOptions& options) {
  return hullEpsilon(contactWrenches(contacts, reference, r_max, options));
}

}  // namespace dk
