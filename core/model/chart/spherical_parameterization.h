// Spherical parameterisation of a closed genus-0 mesh by conformalized mean curvature flow
// (Kazhdan, Solomon, Ben-Chen, "Can mean-curvature flow be modified to be non-singular?",
// SGP 2012), then Moebius centring and a fold check. The fallback of spec §3 for objects whose
// thin protrusions the implosion cannot reach. The map is conformal, so it shrinks such
// protrusions exponentially (dino.off's feet by 1e-10 in area): bijective, but far from
// equiareal; areaDistortion says how far.
#pragma once

#include <string>

#include "core/mesh/triangle_mesh.h"

namespace dk {

/// How parameterizeOnSphere runs the flow and the Moebius centring (unit-frame meshes).
struct SphericalParameterizationOptions {
  /// Flow steps before giving up; each costs one sparse Cholesky factorisation.
  int max_iterations = 100;
  /// Flow time per step as a fraction of the surface area (the flow keeps the area at 1).
  double time_step = 0.2;
  /// The flow stops once (max - min) / mean of |x - c| over the vertices, c the area centroid,
  /// falls below this, or earlier once it stops getting rounder.
  double sphericity_tolerance = 5e-3;
  /// At most this many Moebius centring steps; 0 skips the centring.
  int mobius_iterations = 50;
};

/// A map from the vertices of a closed genus-0 mesh onto the unit sphere, and its quality.
struct SphericalParameterization {
  /// V x 3 unit vectors, row i the image of input vertex i; empty if the mesh was rejected
  /// before the flow started.
  Points sphere_positions;
  int inverted_triangles = 0;  ///< triangles (a, b, c) whose image has det(a, b, c) <= 0
  /// Vertices moved off the conformal image to undo a fold (a cap triangle flipped).
  int untangled_vertices = 0;
  int iterations = 0;       ///< flow steps taken
  double sphericity = 0.0;  ///< (max - min) / mean of |x - c| of the embedding projected
  /// |sum_i w_i u_i| after centring, w_i the vertex's share of the input surface area.
  double centroid_offset = 0.0;
  bool valid = false;   ///< the flow settled and no triangle is inverted
  std::string failure;  ///< empty when valid, else why not (one line)
};

/// Maps a closed, outward-oriented, genus-0 mesh (unit frame) onto the unit sphere. Throws
/// std::invalid_argument for a mesh without vertices or triangles, an index out of range or a
/// non-finite coordinate, OptionError for invalid options; a mesh the method cannot handle
/// (open, non-manifold, genus > 0, inward, flow failure) gives valid = false with the reason.
SphericalParameterization parameterizeOnSphere(
    const TriangleMesh& mesh_unit, const SphericalParameterizationOptions& options = {});

/// Spread of the area ratio (spherical area / surface area per triangle, both totals scaled to
/// 1): its 90th over its 10th percentile, percentiles taken over the surface area. 1 for an
/// equiareal map; +inf when the 10th percentile is not positive (folds). Rows of
/// `sphere_positions` are directions. Throws std::invalid_argument if the sizes do not match.
double areaDistortion(const TriangleMesh& mesh, const Points& sphere_positions);

}  // namespace dk
