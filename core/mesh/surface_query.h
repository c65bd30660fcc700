// Closest-point and ray queries on a triangle mesh, accelerated by Embree 3's BVH.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <memory>

#include "core/mesh/triangle_mesh.h"

namespace dk {

/// The point of a mesh nearest to a query point.
struct ClosestPoint {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   ///< nearest point, frame of the mesh
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< unit normal of the triangle holding it
  double distance = 0.0;                             ///< |query - point|
  int triangle = -1;                                 ///< index of that triangle
};

/// The first intersection of a ray with a mesh.
struct RayHit {
  bool hit = false;                                  ///< false: the ray leaves the mesh's bounds
  double t = 0.0;                                    ///< ray parameter (direction is unit length)
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   ///< hit point
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< unit normal of the hit triangle
  int triangle = -1;                                 ///< index of the hit triangle
};

/// Spatial queries on one immutable triangle mesh. Embree culls with its float BVH; the
/// distances themselves are computed in double on the mesh's own vertices, so a point on a
/// face is found at distance ~1e-16, not ~1e-7. Queries are thread-safe; the object is
/// move-only (it owns the Embree device and scene).
class SurfaceQuery {
 public:
  /// Builds the BVH over `mesh` (copied). The mesh must have at least one triangle.
  explicit SurfaceQuery(const TriangleMesh& mesh);
  ~SurfaceQuery();
  SurfaceQuery(SurfaceQuery&&) noexcept;
  SurfaceQuery& operator=(SurfaceQuery&&) noexcept;
  SurfaceQuery(const SurfaceQuery&) = delete;
  SurfaceQuery& operator=(const SurfaceQuery&) = delete;

  /// The nearest point of the mesh to `p` (ties: the lowest triangle index).
  ClosestPoint closestPoint(const Eigen::Vector3d& p) const;

  /// The nearest point to `p`; where it lies on an edge or vertex shared by several triangles
  /// (equally near within 1e-12), the triangle whose normal agrees best with `normal` is the
  /// one reported. At a sharp edge the surface normal is a cone, not one vector: a node
  /// there opposes the surface only if it opposes every face meeting at its closest point.
  ClosestPoint closestPoint(const Eigen::Vector3d& p, const Eigen::Vector3d& normal) const;

  /// The same answer, faster when `radius` is at least the distance from p to the mesh (a
  /// bound such as p's distance to any point known to lie on the mesh): only triangles
  /// within it are visited. A radius too small costs a second, unbounded query.
  ClosestPoint closestPoint(const Eigen::Vector3d& p, const Eigen::Vector3d& normal,
                            double radius) const;

  /// The first hit of the ray origin + t * direction with t in (t_min, t_max]. `direction` is
  /// normalised first, so t is a distance.
  RayHit castRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                 double t_min = 0.0, double t_max = 1e30) const;

  /// The mesh the queries run on.
  const TriangleMesh& mesh() const;

 private:
  ClosestPoint closestPointImpl(const Eigen::Vector3d& p, const Eigen::Vector3d* normal,
                                double radius = std::numeric_limits<double>::infinity()) const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Nearest point to p on triangle (a, b, c), in double (Ericson, Real-Time Collision
/// Detection, §5.1.5).
Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c);

}  // namespace dk
