// Patches of a surface S around a point of it: the geodesic radius of the patch within which
// S's normal stays within an angle of a reference (the surface safety distance of spec §8 (vi),
// amended), and S's normal averaged over a small disc (the contact normals of τ and α).
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "core/mesh/triangle_mesh.h"

namespace dk {

/// A point on a triangle of the mesh (as SurfaceQuery::closestPoint finds it).
struct SurfacePoint {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< on the triangle, frame of the mesh
  int triangle = -1;                                ///< index of that triangle
};

/// Scratch space of one thread's queries; reused across queries, never shared.
class PatchWorkspace {
 public:
  PatchWorkspace() = default;

 private:
  friend class SurfacePatches;
  struct Front {
    double bound;  // a lower bound of the distance to every point of the triangle
    int triangle;
    Eigen::Vector2d source;  // the contact, unfolded into the triangle's plane
  };
  std::vector<Front> heap_;
  std::vector<double> reached_;      // per triangle: the best bound queued, valid where stamped
  std::vector<unsigned> stamp_;      // per triangle: the query that wrote reached_ and done_
  std::vector<char> done_;           // per triangle: swept (from its best source)
  std::vector<int> open_;            // triangles to visit (smoothedNormal)
  unsigned query_ = 0;
};

/// What the queries need of one immutable, consistently oriented mesh, built once: each
/// triangle's own plane coordinates, its neighbours across its edges, the maps that unfold one
/// triangle's plane onto its neighbour's, and crease-aware corner normals. Thread-safe queries
/// (one PatchWorkspace per thread).
class SurfacePatches {
 public:
  /// `crease_degrees`: corners average the normals of the triangles around their vertex that
  /// turn less than this from their own (a box's corners keep their face's normal).
  explicit SurfacePatches(const TriangleMesh& mesh, double crease_degrees = 30.0);

  /// The geodesic distance from `p` to the nearest point of S where S's normal is more than
  /// acos(cos_angle) from `reference` (unit) or where S ends (a rim), at most `max_radius`; 0
  /// when the normal at `p` is already outside. S's normal inside a triangle interpolates its
  /// corner normals' cosines linearly; distances are measured by unfolding triangles into one
  /// another's planes from the triangle of `p` (exact on developable parts, a lower bound where
  /// shortest paths bend round a vertex). Deterministic. Under a rigid motion of the mesh, `p`
  /// and `reference` it moves by up to ~0.5 %, not by rounding only: which unfolded path
  /// reaches a triangle first is a discrete choice that rounding can flip
  /// (docs/safety-distance.md).
  double normalConeRadius(const SurfacePoint& p, const Eigen::Vector3d& reference, double cos_angle,
                          double max_radius, PatchWorkspace& workspace) const;

  /// S's unit normal averaged over the triangles within `radius` of `p` (connected to its
  /// triangle), each weighted by min(area, π radius²) · (1 − d/radius) with d its distance to
  /// `p`: continuous in `p`, and a noisy scan's single triangles do not rule.
  Eigen::Vector3d smoothedNormal(const SurfacePoint& p, double radius,
                                 PatchWorkspace& workspace) const;

  /// The unit normal of triangle t.
  Eigen::Vector3d triangleNormal(int t) const { return normals_.row(t).transpose(); }

  int triangleCount() const { return static_cast<int>(corners_.size()); }

 private:
  struct Corner2 {
    Eigen::Vector2d p[3];  // the triangle's corners in its own plane frame (p[0] = 0)
  };
  struct Unfold {
    int neighbour = -1;        // the triangle across the edge, -1 at a rim or non-manifold edge
    Eigen::Matrix2d rotation;  // this triangle's plane coordinates to the neighbour's ...
    Eigen::Vector2d shift;     // ... x' = rotation x + shift
  };
  Eigen::Vector2d toPlane(int t, const Eigen::Vector3d& x) const;
  void beginQuery(PatchWorkspace& w) const;

  TriangleMesh mesh_;
  Points normals_;                                   // F x 3 unit triangle normals
  std::vector<double> areas_;                        // F
  std::vector<Eigen::Matrix<double, 3, 2>> frames_;  // F: plane axes (columns) of each triangle
  std::vector<Corner2> corners_;                     // F
  std::vector<std::array<Unfold, 3>> unfold_;        // F x 3: edge k runs from corner k to k + 1
  Points corner_normals_;                            // 3F x 3: row 3t + k, corner k of triangle t
};

}  // namespace dk
