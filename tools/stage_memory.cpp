// Peak resident memory of each stage of `dkgrasp analyze` (docs/robustness.md): the pipeline of
// app/pipeline/analysis.cpp run stage by stage, the kernel's high-water mark (VmHWM) reset between
// stages by writing 5 to /proc/self/clear_refs, so each line is that stage's own peak.
// Build: cmake --build build --target stage_memory. Usage: build/tools/stage_memory MESH [LEVEL]
#include <fstream>
#include <iostream>
#include <string>

#include "core/grasp/grasp_synthesis.h"
#include "core/io/mesh_loading.h"
#include "core/mesh/mesh_repair.h"
#include "core/mesh/mesh_topology.h"
#include "core/mesh/normalization.h"
#include "core/mesh/surface_query.h"
#include "core/model/mws_model.h"

namespace {

long statusMegabytes(const std::string& key) {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(key, 0) == 0) return std::stol(line.substr(key.size())) / 1024;
  }
  return -1;
}

// Prints the peak since the last reset and what is resident now, then resets the peak.
void stageDone(const char* stage) {
  std::cout << stage << ": peak " << statusMegabytes("VmHWM:") << " MB, resident after "
            << statusMegabytes("VmRSS:") << " MB\n";
  std::ofstream("/proc/self/clear_refs") << "5";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: stage_memory MESH [LEVEL]\n";
    return 2;
  }
  using namespace dk;
  stageDone("start");
  LoadedMesh loaded = loadMesh(argv[1]);
  TriangleMesh mesh = std::move(loaded.mesh);
  stageDone("load (read and clean)");
  repairOrientation(mesh);
  stageDone("orientation repair");
  const MeshTopology topology = analyzeTopology(mesh);
  stageDone("topology");
  const Normalization normalization = computeNormalization(mesh, topology.watertight);
  const TriangleMesh mesh_unit = normalized(mesh, normalization);
  stageDone("normalisation");
  const SurfaceQuery surface(mesh_unit);
  stageDone("surface query (Embree BVH)");
  MwsOptions options;
  if (argc > 2) options.level = std::stoi(argv[2]);
  const bool genus_zero =
      topology.watertight && topology.components == 1 && topology.genus && *topology.genus == 0;
  const MwsModel model = buildMwsModel(surface, options, genus_zero);
  stageDone("MWS model (implosion, wave-fronts, cone curvature)");
  const GraspSynthesis grasps = synthesizeGrasps(model, surface, GraspOptions{});
  stageDone("grasp synthesis");
  std::cout << grasps.search.top.size() << " grasps\n";
  return 0;
}
