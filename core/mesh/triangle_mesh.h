// A triangle mesh as two Eigen arrays: the data every layer shares.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace dk {

/// Rows of 3D points (one point per row). Row-major so a row is contiguous in memory.
using Points = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
/// Rows of vertex indices, one triangle per row, counter-clockwise seen from outside.
using Triangles = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;

/// An indexed triangle mesh. The frame of `vertices` is whatever the owner says it is
/// (input frame after loading, unit frame after normalisation).
struct TriangleMesh {
  Points vertices;      ///< V x 3 vertex positions.
  Triangles triangles;  ///< F x 3 indices into `vertices`.

  int vertexCount() const { return static_cast<int>(vertices.rows()); }
  int triangleCount() const { return static_cast<int>(triangles.rows()); }
};

}  // namespace dk
