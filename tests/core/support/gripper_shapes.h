// Meshes for the gripper tests, built in code (metres): a cup with a handle, two walls with a
// slot between them, and an independent inside test.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/mesh/box_triangle.h"
#include "core/mesh/triangle_mesh.h"

namespace dk::test {

/// The meshes' vertices and triangles, one after the other (separate components).
TriangleMesh merged(const std::vector<TriangleMesh>& parts);

/// The box [lo, hi] as a closed outward mesh.
TriangleMesh makeBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);

/// A cup: a wall 5 mm thick of outer radius 0.04 m, 0.1 m tall, on a 6 mm bottom, open at the
/// top (axis z, the bottom at z = 0), and a ring handle (torus in the xz plane, major radius
/// 0.025, tube 0.005) 1 mm off the wall at +x. Closed and outward.
TriangleMesh makeCupWithHandle(int segments = 48);

/// True if p is inside the closed mesh, by the generalised winding number (solid angles of
/// every triangle; no acceleration structure, so independent of Embree).
bool insideByWinding(const TriangleMesh& mesh, const Eigen::Vector3d& p);

/// Points of a grid inside `box` (given in the frame of `pose`, a 4 × 4 rigid motion to the
/// mesh's frame) at most `spacing` apart, corners included.
std::vector<Eigen::Vector3d> boxSamples(const AxisBox& box, const Eigen::Matrix4d& pose,
                                        double spacing);

/// True if some triangle of `mesh` overlaps `box` (in the frame of `pose`), by brute force.
bool boxTouchesMesh(const TriangleMesh& mesh, const AxisBox& box, const Eigen::Matrix4d& pose);

}  // namespace dk::test
