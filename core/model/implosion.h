// The implosion: fitting the tessellated sphere TI onto the object S to get TR (spec §3).
#pragma once

#include <vector>

#include "core/mesh/surface_query.h"
#include "core/model/fold_repair.h"
#include "core/model/tessellated_sphere.h"

namespace dk {

/// Parameters of the deformable fit. Lengths are in units of the current level's mean node
/// spacing unless stated otherwise; all in the unit frame of spec §1.
struct ImplosionOptions {
  double start_radius = 1.1;       ///< TI starts as the sphere of this radius (encloses S)
  int coarse_level = 2;            ///< the fit starts at min(level, coarse_level), then refines
  int coarse_iterations = 80;      ///< shrink iterations at the coarse level
  int level_iterations = 10;       ///< relax-and-project iterations at each finer level
  int surface_iterations = 12;     ///< final relax-and-project iterations on S
  double step_cap = 0.5;           ///< largest move of the external force per iteration
  double external_weight = 0.5;    ///< weight of the pull towards S
  double tangential_weight = 0.5;  ///< weight of the tangential relaxation (even spacing)
  double normal_weight = 0.1;      ///< weight of the normal smoothing (resists spikes)
  double area_exponent = 0.5;      ///< relaxation weights: neighbour area^exponent (0: uniform)
  double bridge_distance = 0.5;    ///< a node farther than this from S after the fit bridges
  /// A node off S by more than this whose closest point is on a rim of S (a hole), or whose
  /// normal disagrees with S's there (cosine below bridge_cosine), bridges too.
  double on_surface_distance = 0.05;
  double bridge_cosine = 0.5;         ///< that cosine: 0.5, a disagreement of more than 60 degrees
  int coarse_lloyd_iterations = 15;   ///< restricted Lloyd iterations on S at the coarse level
  int lloyd_iterations = 3;           ///< restricted Lloyd iterations on S at each finer level
  double lloyd_weight = 0.7;          ///< step towards the centroid of the node's cell on S
  double lloyd_regularization = 0.1;  ///< tangential relaxation during Lloyd (keeps order)
  FoldRepairOptions fold_repair;      ///< the repair of folds after each level
  int samples_per_node = 8;           ///< surface samples for Lloyd, per node of the top level
  int min_samples = 2000;             ///< and at least this many
};

/// How well TR fits S. Distances in the unit frame. Nothing here is hidden by the final
/// projection: bridging nodes are not projected, so their distance stays in the figures.
struct FitQuality {
  double mean_distance = 0;   ///< mean node-to-surface distance
  double max_distance = 0;    ///< max node-to-surface distance
  double coverage_mean = 0;   ///< mean distance from samples of S to the TR surface
  double coverage_max = 0;    ///< max distance from samples of S to the TR surface
  int folded_nodes = 0;       ///< node normal opposing the surface normal at its closest point
  int bridging_nodes = 0;     ///< nodes left off the surface (holes, deep concavities)
  double spacing_mean = 0;    ///< mean TR edge length
  double spacing_spread = 0;  ///< coefficient of variation (std/mean) of TR edge lengths
  int iterations = 0;         ///< iterations over all levels
};

/// TR: TI's nodes and graph at their fitted positions.
struct ImplosionResult {
  Points positions;                   ///< n x 3 TR node positions, unit frame
  std::vector<double> node_distance;  ///< distance of each node to S
  std::vector<char> bridging;         ///< 1 where the node is off the surface
  std::vector<char> folded;           ///< 1 where the node's normal opposes S's
  FitQuality quality;
};

/// Fits `hierarchy.back()` onto the surface of `surface` (a mesh in the unit frame), coarse to
/// fine through the levels of `hierarchy`.
ImplosionResult implode(const std::vector<TessellatedSphere>& hierarchy,
                        const SurfaceQuery& surface, const ImplosionOptions& options = {});

/// Measures the fit `r.positions` of `ti` onto `surface`: fills r.node_distance, r.folded
/// and r.quality except iterations (r.bridging must be set).
void measureFit(const TessellatedSphere& ti, const SurfaceQuery& surface, ImplosionResult& r);

/// Keeps the better of two fits: fewer folded nodes, then fewer bridging, then coverage.
bool betterFit(const FitQuality& a, const FitQuality& b);

}  // namespace dk
