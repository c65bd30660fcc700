// Cleaning a triangle soup into an indexed mesh: welding, dropping bad faces, compacting.
#pragma once

#include "core/mesh/triangle_mesh.h"

namespace dk {

/// What cleanMesh removed; every count is a number of elements removed from the input.
struct CleanReport {
  int vertices_welded = 0;           ///< vertices merged into a lower-index vertex within tolerance
  int near_vertices_welded = 0;      ///< of vertices_welded: at another position (not exact copies)
  int unused_vertices_removed = 0;   ///< vertices referenced by no remaining triangle
  int degenerate_faces_dropped = 0;  ///< repeated index after welding, or zero (collinear) area
  /// Faces dropped for having the vertex set of another face: later copies wound the same way
  /// as the first, and every copy of a triangle present with both windings (fin_faces_dropped).
  int duplicate_faces_dropped = 0;
  /// Of duplicate_faces_dropped: faces whose triangle also occurs with the opposite winding. Such
  /// a pair bounds no volume (a zero-thickness fin, or the shared wall of two touching solids),
  /// so all its copies go.
  int fin_faces_dropped = 0;
  double weld_distance = 0.0;  ///< absolute weld distance used (input units); 0: exact only
};

/// Welds vertices closer than weld_tolerance_relative x bounding-box diagonal (the survivor is
/// the lowest original index, at its own position), then drops degenerate faces (repeated index
/// or area < 1e-14 x diagonal^2), then faces sharing a vertex set: a triangle present with both
/// windings loses every copy, one present with a single winding keeps its first copy. Finally
/// removes unreferenced vertices keeping their order. A tolerance below 1e-12 (or <= 0) welds
/// only identical positions. The bounding box is that of the finite referenced vertices.
/// Deterministic; O(n) expected time.
CleanReport cleanMesh(TriangleMesh& mesh, double weld_tolerance_relative);

}  // namespace dk
