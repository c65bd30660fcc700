// Area correction of a spherical parameterisation. The conformal map shrinks thin protrusions
// exponentially (half of dino.off's triangles by more than 1e-8 in area), so a fit that
// spreads TI's nodes through it finds no room for them there and truncates the limbs. This
// step moves the images one vertex at a time, first to give each triangle its share of the
// sphere, then down the symmetric Dirichlet energy, which penalises shrinkage and shear alike;
// no move ever turns a triangle over, so the map stays one-to-one.
#pragma once

#include "core/mesh/triangle_mesh.h"

namespace dk {

/// How equalizeSphereAreas runs. Its work is counted in star updates (one vertex moved).
struct AreaEqualizationOptions {
  int balance_sweeps = 400;  ///< sweeps of the area-share step (grows shrunk regions back)
  int energy_sweeps = 600;   ///< then sweeps down the symmetric Dirichlet energy (undoes shear)
  int halvings = 10;         ///< halvings of a move that would raise the energy or invert
  /// A vertex that moves less than this fraction of the distance to its nearest neighbour has
  /// settled: its neighbours are not revisited on its account.
  double tolerance = 1e-3;
  /// The step stops after this many star updates (about 2 s on this machine), so that a large
  /// mesh costs a bounded time; dino.off's 3916 vertices take 3.9 M over the 1000 sweeps.
  long max_updates = 4'000'000;
};

/// What equalizeSphereAreas did.
struct AreaEqualizationReport {
  int sweeps = 0;                ///< sweeps taken
  long updates = 0;              ///< star updates (vertices visited) over all sweeps
  double distortion_before = 0;  ///< areaDistortion of the input map
  double distortion_after = 0;   ///< and of the corrected one
};

/// Moves the images `sphere_positions` (V x 3 unit vectors, a positively oriented embedding of
/// the closed mesh `mesh`) towards an equiareal, low-shear map. Each vertex in turn moves in
/// the tangent plane of its image, where its star is laid out by gnomonic projection: in the
/// first balance_sweeps to the place that best gives each triangle of its star its share of
/// the star's surface area; then by a damped Newton step of the star's symmetric Dirichlet
/// energy. A move is halved until no triangle of the star is inverted. Deterministic.
AreaEqualizationReport equalizeSphereAreas(const TriangleMesh& mesh, Points& sphere_positions,
                                           const AreaEqualizationOptions& options = {});

}  // namespace dk
