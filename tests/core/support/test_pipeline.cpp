#include "tests/core/support/test_pipeline.h"

#include "core/io/mesh_loading.h"
#include "core/mesh/mesh_topology.h"
#include "core/model/cone_curvature.h"
#include "core/model/model_fit.h"
#include "core/model/node_normals.h"

namespace dk::test {

// The stages of app/pipeline/analysis.cpp (default options) without the spherical fallback
// (MeshTopology{} is not of genus 0), the gripper check or ε.
TestObject analyzeMesh(const TriangleMesh& mesh_input, int level) {
  const GraspOptions options;
  TestObject t;
  t.normalization = computeNormalization(mesh_input, analyzeTopology(mesh_input).watertight);
  t.mesh_unit = normalized(mesh_input, t.normalization);
  t.surface = std::make_unique<SurfaceQuery>(t.mesh_unit);
  MwsOptions mws;
  mws.level = level;
  MwsModel& m = t.model;
  m = fitModel(buildTessellatedSphereHierarchy(level), *t.surface, MeshTopology{}, mws);
  m.normals = nodeNormals(m.sphere.neighbors, m.positions());
  m.wave_fronts = WaveFronts(m.sphere.neighbors, mws.max_cone_order);
  m.cone_curvature = coneCurvature(m.wave_fronts, m.positions(), m.normals, mws.max_cone_order);
  GraspSynthesis& g = t.grasps;
  g.snr = computeDirectionKernels(m.sphere, m.normals, options.kernels);
  g.safety = computeSafetyDistances(m.sphere.neighbors, m.positions(), g.snr.node_kernel);
  if (readsSurface(options.contact)) {
    const SurfacePatches patches(t.mesh_unit);
    g.surface = computeSurfaceContacts(
        *t.surface, patches, m.positions(), kernelReferenceNormals(m, g.snr),
        contactCandidates(m, g.snr), rhoConeDegrees(options), options.contact.rho_max,
        options.contact.normal_disc_spacings * m.fit.quality.spacing_mean);
  }
  g.field = graspField(m, g.snr, g.safety, g.surface, options.contact);
  g.search = searchGrasps(g.field, options.quality, options.search);
  return t;
}

std::string dataPath(const std::string& name) {
  return std::string(DKGRASP_TEST_DATA) + "/" + name;
}

TriangleMesh loadTestMesh(const std::string& name) { return loadMesh(dataPath(name)).mesh; }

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
