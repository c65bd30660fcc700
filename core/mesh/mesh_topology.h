// Topology of a triangle mesh (boundaries, manifoldness, orientation, genus) and its repair.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/mesh/triangle_mesh.h"

namespace dk {

/// Combinatorial facts about a mesh; edges are undirected vertex pairs used by some triangle.
struct MeshTopology {
  int components = 0;          ///< connected pieces; triangles sharing a vertex connect
  int boundary_edges = 0;      ///< edges used by exactly one triangle
  int boundary_loops = 0;      ///< closed chains of boundary edges
  int non_manifold_edges = 0;  ///< edges used by three or more triangles
  /// Vertices whose triangles form more than one edge-connected fan (e.g. two cones tip to tip).
  int non_manifold_vertices = 0;
  int inconsistent_edges = 0;  ///< edges whose two triangles traverse it in the same direction
  bool watertight = false;     ///< closed 2-manifold, consistently oriented
  /// Sum over components of (2 - chi) / 2 with chi = V - E + F; only for closed, manifold,
  /// orientable meshes.
  std::optional<int> genus;

  /// One closed, manifold, outward surface of genus 0: it can be mapped onto the sphere (the
  /// fit's spherical fallback, spec §3).
  bool closedGenusZero() const { return watertight && components == 1 && genus && *genus == 0; }
};

/// Counts components, boundaries, non-manifold elements and orientation conflicts of `mesh`.
MeshTopology analyzeTopology(const TriangleMesh& mesh);

/// What repairOrientation changed.
struct OrientationRepair {
  int faces_flipped = 0;  ///< triangles whose winding differs from the input's at the end
  /// False when a component is non-orientable (Moebius-like) or has non-manifold edges, across
  /// which no consistent orientation exists.
  bool consistent = true;
  bool outward_flipped = false;  ///< a closed component was flipped whole to make its volume > 0
};

/// Makes the winding of neighbouring triangles agree (BFS over manifold edges from the lowest
/// triangle index of each component), then flips every closed component whose signed volume is
/// negative so that its normals point outward. Deterministic.
OrientationRepair repairOrientation(TriangleMesh& mesh);

/// One human-readable line per topological problem of `topology` (empty when it is a single
/// watertight genus-0 surface).
std::vector<std::string> topologyWarnings(const MeshTopology& topology);

}  // namespace dk
