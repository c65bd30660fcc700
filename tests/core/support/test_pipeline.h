// The core pipeline for tests: normalise a mesh, fit TR, find kernels and grasps.
#pragma once

#include <memory>
#include <string>

#include "core/grasp/grasp_synthesis.h"
#include "core/mesh/normalization.h"

namespace dk::test {

/// One object taken through the core pipeline.
struct TestObject {
  Normalization normalization;
  TriangleMesh mesh_unit;
  std::unique_ptr<SurfaceQuery> surface;
  MwsModel model;
  GraspSynthesis grasps;
};

/// Normalises `mesh_input` (closed, outward), fits TR at `level` (no spherical fallback) and
/// synthesises grasps with the default options (no gripper check).
TestObject analyzeMesh(const TriangleMesh& mesh_input, int level);

/// The path of a file in tests/data.
std::string dataPath(const std::string& name);

/// A mesh of tests/data, loaded, cleaned and consistently oriented.
TriangleMesh loadTestMesh(const std::string& name);

/// loadTestMesh's mesh in the unit frame of spec §1, as `analyze` normalises it.
TriangleMesh loadUnitTestMesh(const std::string& name);

/// Kernels of at least `percent` amplitude.
int kernelsAbove(const SimplifiedNormalRepresentation& snr, double percent);

}  // namespace dk::test
