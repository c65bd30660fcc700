// A closed genus-0 mesh and its spherical parameterisation used as a chart: points of the
// surface go to the unit sphere and back, both ways piecewise linear on the mesh's triangles.
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <vector>

#include "core/mesh/surface_query.h"
#include "core/mesh/triangle_mesh.h"
#include "core/mesh/vertex_triangles.h"

namespace dk {

/// A point of the chart: a triangle of the mesh and barycentric weights on its corners (the
/// same weights name the point on the surface and its image on the sphere's chord triangle).
struct ChartPoint {
  int triangle = -1;                                                   ///< triangle of the mesh
  Eigen::Vector3d barycentric = Eigen::Vector3d::Constant(1.0 / 3.0);  ///< sums to 1
};

/// The bijection between a closed, consistently oriented mesh and the unit sphere given by a
/// spherical parameterisation without inverted triangles. Point location runs in double by a
/// walk over the triangles (the conformal images of thin parts are far smaller than the float
/// precision of a BVH), so it stays exact where the map shrinks a foot by 1e-10.
class SphereChart {
 public:
  /// `sphere_positions`: V x 3 unit vectors, row i the image of vertex i of `mesh`. Throws
  /// std::invalid_argument if the sizes differ or an edge is not shared by exactly two
  /// triangles.
  SphereChart(const TriangleMesh& mesh, const Points& sphere_positions);
  ~SphereChart();
  SphereChart(SphereChart&&) noexcept;
  SphereChart& operator=(SphereChart&&) noexcept;

  /// The chart point whose image is the direction `u` (unit). `hint`, if a triangle index,
  /// starts the walk there (cheap for small moves); else a ray query finds a start. Always a
  /// triangle of the mesh: where no image triangle's cone holds u (an image that does not
  /// tile the sphere), the nearest image triangle.
  ChartPoint locate(const Eigen::Vector3d& u, int hint = -1) const;

  /// The point of the surface (frame of the mesh).
  Eigen::Vector3d toSurface(const ChartPoint& p) const;

  /// The unit image on the sphere.
  Eigen::Vector3d toSphere(const ChartPoint& p) const;

  /// The chart point of a point `x` lying on triangle `triangle` of the mesh.
  ChartPoint onTriangle(int triangle, const Eigen::Vector3d& x) const;

  /// The mesh the chart maps.
  const TriangleMesh& mesh() const { return mesh_; }

 private:
  TriangleMesh mesh_;
  Points sphere_;
  /// Triangle across edge k (corner k to corner k + 1) of each triangle.
  std::vector<std::array<int, 3>> across_;
  std::unique_ptr<SurfaceQuery> image_;  ///< BVH of the image, for starting walks
};

/// Triangle adjacency of a closed, consistently oriented triangle mesh: entry [t][k] is the
/// triangle across edge k (corner k to corner k + 1) of triangle t. Throws
/// std::invalid_argument if an edge is not shared by exactly two triangles in opposite order.
std::vector<std::array<int, 3>> triangleAdjacency(const Triangles& triangles);

/// The triangle of a spherical triangulation (unit vertices `sphere`, positively oriented
/// `triangles`, adjacency `across`) whose cone holds the direction `u`, by a visibility walk
/// from triangle `start`; -1 if the walk does not arrive within its step limit. `weights`, if
/// given, receives u's barycentric weights on the triangle's chord.
int walkOnSphere(const Points& sphere, const Triangles& triangles,
                 const std::vector<std::array<int, 3>>& across, const Eigen::Vector3d& u, int start,
                 Eigen::Vector3d* weights = nullptr);

/// det(a, b, c) written as a . ((b - a) x (c - a)), which keeps its precision when the three
/// points nearly coincide: positive when a, b, c turn counter-clockwise seen from outside.
double sphereOrientation(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         const Eigen::Vector3d& c);

/// Whether every triangle of vertex i's star (`star`, over `triangles`) has a positively
/// oriented image among the unit vectors `sphere`: the test every move on the sphere must pass.
bool starPositive(const Triangles& triangles, const Points& sphere, const VertexTriangles& star,
                  int i);

}  // namespace dk
