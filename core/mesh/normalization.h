// Normalisation of the object to the unit sphere (spec §1; paper §3.1 (iv), eq. 9-11).
#pragma once

#include <Eigen/Core>

#include "core/mesh/triangle_mesh.h"

namespace dk {

/// The similarity p_unit = (p_input - centroid) * scale, with no rotation, and its inverse.
struct Normalization {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  ///< object centroid O, input frame
  double scale = 1.0;  ///< unit lengths per input length; farthest input vertex maps to |p| = 1

  /// Maps a point from the input frame to the unit frame.
  Eigen::Vector3d toUnit(const Eigen::Vector3d& p_input) const;
  /// Maps a point from the unit frame back to the input frame (input units).
  Eigen::Vector3d toInput(const Eigen::Vector3d& p_unit) const;
  /// Converts a length measured in the unit frame to input units.
  double lengthToInput(double unit_length) const;
};

/// Centroid O and scale of spec §1: O is the volume centroid (signed tetrahedra) when
/// `closed_and_oriented` and the enclosed volume is not negligible against the bounding box,
/// else the area-weighted surface centroid. Throws std::invalid_argument for a mesh without
/// triangles or of zero extent.
Normalization computeNormalization(const TriangleMesh& mesh_input, bool closed_and_oriented);

/// A copy of `mesh_input` with its vertices mapped to the unit frame.
TriangleMesh normalized(const TriangleMesh& mesh_input, const Normalization& normalization);

}  // namespace dk
