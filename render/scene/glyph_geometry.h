// Unit meshes that glyphs are instanced from, and where the parts of compound glyphs go.
#pragma once

#include <Eigen/Core>
#include <array>

#include "render/scene/scene.h"

namespace dk::render {

/// Icosphere of radius 1 at the origin: 20 * 4^subdivisions faces, unit normals.
/// Throws std::invalid_argument for subdivisions outside [0, 7].
Mesh unitSphereMesh(int subdivisions = 3);

/// Closed cylinder of radius 1 around +z from z = 0 to z = 1, with smooth sides and flat caps.
/// Throws std::invalid_argument for fewer than 3 segments.
Mesh unitCylinderMesh(int segments = 24);

/// Closed cone with a base of radius 1 at z = 0 and its apex at z = 1.
/// Throws std::invalid_argument for fewer than 3 segments.
Mesh unitConeMesh(int segments = 24);

/// Cube [-0.5, 0.5]^3 with four vertices per face, so its normals stay flat.
Mesh unitCubeMesh();

/// A box in the world frame.
struct OrientedBox {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();       ///< world frame
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();     ///< unit edge directions, as columns
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  ///< half edge lengths along `axes`
};

/// The three boxes of a parallel-gripper glyph: finger outside p, finger outside q, palm.
/// Box axes are (closing direction p->q, approach, their cross product). Throws
/// std::invalid_argument if p == q, the approach is parallel to q - p, or a size is not > 0.
std::array<OrientedBox, 3> gripperBoxes(const ParallelGripper& gripper);

}  // namespace dk::render
