// Local repair of fold-overs of TR: nodes whose normal opposes the surface at their closest
// point (spec §3). Such a node votes for the antipodal TI direction and breaks the ordering
// of its neighbours, so every fit ends with this repair.
#pragma once

#include <vector>

#include "core/mesh/surface_query.h"
#include "core/model/tessellated_sphere.h"

namespace dk {

/// Parameters of repairFolds. Lengths in units of the local node spacing.
struct FoldRepairOptions {
  int max_rounds = 60;  ///< projection rounds before the untangling
  /// Further projection rounds tried where folds remain after max_rounds; their result is kept
  /// only if it has no fold left, else the untangling starts from where max_rounds left off.
  int extra_rounds = 140;
  /// Sweeps of the untangling tried where the projection rounds leave folds (0: none), and
  /// how many sweeps in a row may clear no fold before it gives up.
  int untangle_sweeps = 30;
  int untangle_patience = 5;
  double margin = 0.25;   ///< the cosine between node and surface normal it aims for
  double max_step = 0.3;  ///< largest move of a node per round
  int ring = 2;           ///< the region around a fold: its nodes within this many hops
  /// Rings of the membrane fallback, tried in turn: nodes within this many hops of a fold
  /// the projection rounds left.
  std::vector<int> membrane_rings = {2, 3, 4, 6, 8};
  int membrane_sweeps = 60;  ///< Gauss-Seidel sweeps of the membrane relaxation
};

/// What repairFolds did.
struct FoldRepairReport {
  int folded_before = 0;    ///< nodes whose normal opposed the surface at the start
  int folded_after = 0;     ///< and at the end
  int rounds = 0;           ///< projection rounds used
  int untangle_sweeps = 0;  ///< untangling sweeps used
  int released = 0;         ///< nodes the membrane fallback left off the surface (bridging)
};

/// Removes every fold-over of the nodes on `surface` (those with bridging[i] == 0): at the end
/// no such node's normal opposes the surface normal at its closest point.
/// 1. Projection rounds: each violated node asks its three neighbours (whose positions make its
///    normal) for the smallest move, tangent to the surface, that would raise the cosine to the
///    margin; the moves of a round are averaged, capped and projected back onto the surface.
///    Where max_rounds leave folds, extra_rounds more are tried on a copy, kept if they clear
///    every fold.
/// 2. Where folds remain, untangling sweeps over the nodes around them: each node in turn
///    moves, on the surface, to where the least cosine among its three neighbours (whose
///    normals it makes) is largest, a 2-D max-min problem once the cosines are linearised
///    (maxMinOnDisc); then projection rounds again.
/// 3. Where folds still remain, the nodes around them are released from the surface and
///    relaxed as a membrane spanning the sound nodes around (a Tutte embedding, valid where
///    that ring is convex); each released node that lands near the surface with an agreeing
///    normal is put back on it, the others are left off it and marked bridging (they span a gap
///    narrower than the node spacing, or a crease the level cannot follow). The membrane runs
///    from the untangled nodes and from those the rounds left, and the outcome with fewer folds,
///    then fewer bridging nodes, is kept.
/// Bridging nodes never move in steps 1 and 2. Deterministic.
FoldRepairReport repairFolds(const NodeNeighbors& neighbors, const SurfaceQuery& surface,
                             std::vector<char>& bridging, Points& positions,
                             const FoldRepairOptions& options = {});

/// The nodes whose normal opposes the surface normal at their closest point (1) or not (0).
std::vector<char> foldedNodes(const NodeNeighbors& neighbors, const SurfaceQuery& surface,
                              const Points& positions);

}  // namespace dk
