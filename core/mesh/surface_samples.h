// Area-uniform random samples of a triangle mesh's surface.
#pragma once

#include <cstdint>
#include <vector>

#include "core/mesh/triangle_mesh.h"

namespace dk {

/// Points on a surface with the unit normal of the triangle each lies on.
struct SurfaceSamples {
  Points points;              ///< m x 3, frame of the mesh
  Points normals;             ///< m x 3 unit face normals
  Eigen::VectorXi triangles;  ///< m: the triangle each sample lies on
  Points barycentric;         ///< m x 3: its weights on that triangle's corners
  Eigen::VectorXd weights;    ///< m: the surface area each sample stands for
};

/// `count` points uniformly distributed by area over `mesh`, from a fixed seed so that the
/// same mesh always gives the same samples (the rng and the mapping to [0, 1) are our own,
/// not the standard library's implementation-defined distributions).
SurfaceSamples sampleSurface(const TriangleMesh& mesh, int count, uint32_t seed = 20130101u);

/// About `count` deterministic samples spread evenly over the surface whatever its meshing:
/// a triangle worth at least half a sample gets a k x k grid of its sub-triangles' centroids
/// (k^2 at least its share); the small ones are taken systematically, one in every 1/share of
/// area, in the Morton order of their centroids, so that the picks are spread in space
/// (random picks clump, and a Lloyd step's centroids inherit the clumps). Weights are the
/// areas the samples stand for. Throws std::invalid_argument unless count > 0.
SurfaceSamples evenSamples(const TriangleMesh& mesh, int count);

/// evenSamples for repeated draws from one mesh: the areas and the Morton order are computed
/// once. Keeps a reference to `mesh`, which must outlive it.
class EvenSampler {
 public:
  explicit EvenSampler(const TriangleMesh& mesh);
  /// The samples evenSamples(mesh, count) returns.
  SurfaceSamples sample(int count) const;

 private:
  const TriangleMesh& mesh_;
  std::vector<double> areas_;  ///< per triangle
  std::vector<int> order_;     ///< triangles of positive area in Morton order of centroids
  double total_ = 0.0;         ///< surface area
};

}  // namespace dk
