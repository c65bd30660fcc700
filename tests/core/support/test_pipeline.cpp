#include "tests/core/support/test_pipeline.h"

#include "core/io/mesh_loading.h"
#include "core/mesh/mesh_topology.h"

namespace dk::test {

TestObject analyzeMesh(const TriangleMesh& mesh_input, int level, const GraspOptions& options) {
  TestObject t;
  t.normalization = computeNormalization(mesh_input, analyzeTopology(mesh_input).watertight);
  t.mesh_unit = normalized(mesh_input, t.normalization);
  t.surface = std::make_unique<SurfaceQuery>(t.mesh_unit);
  MwsOptions mws;
  mws.level = level;
  t.model = buildMwsModel(*t.surface, mws, /*genus_zero=*/false);
  t.grasps = synthesizeGrasps(t.model, *t.surface, options);
  return t;
}

std::string dataPath(const std::string& name) {
  return std::string(DKGRASP_TEST_DATA) + "/" + name;
}

TriangleMesh loadTestMesh(const std::string& name) {
  TriangleMesh m = loadMesh(dataPath(name)).mesh;
  repairOrientation(m);
  return m;
}

TriangleMesh loadUnitTestMesh(const std::string& name) {
  const TriangleMesh m = loadTestMesh(name);
  return normalized(m, computeNormalization(m, analyzeTopology(m).watertight));
}

int kernelsAbove(const SimplifiedNormalRepresentation& snr, double percent) {
  int count = 0;
  for (const DirectionKernel& k : snr.kernels) count += k.amplitude_percent >= percent;
  return count;
}

}  // namespace dk::test
