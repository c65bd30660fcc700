// Reading a mesh file (OBJ, STL, OFF, PLY and whatever else assimp reads) into a clean,
// indexed triangle mesh in the input frame and units.
#pragma once

#include <string>
#include <vector>

#include "core/mesh/mesh_topology.h"
#include "core/mesh/triangle_mesh.h"

namespace dk {

/// How loadMesh reads and cleans a file.
struct LoadOptions {
  double weld_tolerance = 1e-7;     ///< weld distance relative to the bounding-box diagonal
  long max_triangles = 20'000'000;  ///< refuse files with more triangles than this
};

/// What loadMesh found in the file and what it did to it.
struct LoadReport {
  std::string format;  ///< file extension, lower case, without the dot ("obj", "stl", ...)
  /// Vertices in the file: OBJ, OFF and PLY give their own vertex list, STL one per facet
  /// corner (the copies are then welded), other formats as assimp delivers them.
  int file_vertices = 0;
  int file_faces = 0;                ///< faces in the file before triangulation (all primitives)
  int meshes_merged = 0;             ///< mesh instances of the scene graph merged into one mesh
  int polygons_triangulated = 0;     ///< faces with more than three vertices split into triangles
  int vertices_welded = 0;           ///< vertices removed by welding
  int unused_vertices_removed = 0;   ///< vertices no triangle referenced
  int degenerate_faces_dropped = 0;  ///< repeated index after welding, or zero area
  /// Faces dropped for sharing their vertex set with another face: later same-winding copies,
  /// and every copy of a triangle present with both windings (fin_faces_dropped).
  int duplicate_faces_dropped = 0;
  /// Of duplicate_faces_dropped: copies of triangles present with both windings, a zero-thickness
  /// fin or the wall between two touching solids (every copy is dropped).
  int fin_faces_dropped = 0;
  std::vector<std::string> warnings;  ///< problems found in the file that loading worked around
  std::vector<std::string> notes;     ///< what was done, human readable
};

/// Throws OptionError naming the first field out of range ("load.max_triangles").
void validate(const LoadOptions& options);

/// A loaded mesh (input frame and units) with the report of its loading, its orientation repair
/// and its topology.
struct LoadedMesh {
  /// Welded, cleaned triangles in the file's own frame and units, consistently oriented
  /// (outward where the surface is closed) after loadMesh; as read after readMeshFile.
  TriangleMesh mesh;
  LoadReport report;              ///< what was found and done in the file
  OrientationRepair orientation;  ///< what the orientation repair changed (loadMesh only)
  MeshTopology topology;          ///< of the repaired mesh (loadMesh only)

  /// The report's warnings, then the topology's (open, non-manifold, several components, genus)
  /// and the orientation repair's: every warning about the input.
  std::vector<std::string> warnings() const;
};

/// Reads `path`, merges every mesh of its scene (node transforms applied), triangulates, drops
/// points and lines, welds and cleans it (cleanMesh), repairs its orientation and finds its
/// topology. Throws InputError naming the file when it is
/// missing, unreadable, empty, not a mesh, holds NaN/Inf or zero extent, has no triangle left,
/// is flat (thinner than 1e-4 of its bounding-box diagonal, after cleaning), or has more than
/// options.max_triangles; OptionError for invalid options.
LoadedMesh loadMesh(const std::string& path, const LoadOptions& options = {});

/// The first half of loadMesh: the file's triangles as the reader delivers them (merged,
/// triangulated, points and lines dropped; nothing welded or removed, except that an STL's
/// corners at identical positions are merged while reading and counted in vertices_welded),
/// with the report's file counts, notes and warnings so far. Throws as loadMesh, except for
/// "no triangles left" and "flat".
LoadedMesh readMeshFile(const std::string& path, const LoadOptions& options = {});

}  // namespace dk
