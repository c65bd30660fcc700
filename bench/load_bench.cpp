// Figures for reading and cleaning an input mesh, stage by stage, on the open Stanford bunny
// (69,451 triangles, 35k vertices; the OBJ reader gives one vertex per face corner) and the
// 16k-triangle YCB sugar box:
//   Read      readMeshFile: parse (assimp), merge, triangulate, checks; no welding
//   Clean     cleanMesh on the soup Read returns: weld, degenerate and duplicate faces, compact
//   Repair    repairOrientation on the cleaned mesh
//   Topology  analyzeTopology on the repaired mesh
//   Load      loadMesh = Read + Clean + Repair + Topology + report, the analysis's "load"
//             stage (budget 80 ms for the bunny)
// Run single-threaded (OMP_NUM_THREADS=1); CPU time is the figure to quote on a shared machine.
#include <benchmark/benchmark.h>

#include <string>

#include "core/io/mesh_loading.h"
#include "core/mesh/mesh_repair.h"
#include "core/mesh/mesh_topology.h"

namespace {

const char* const kMeshes[] = {"stanford_bunny_open.obj", "ycb_004_sugar_box.obj"};

std::string meshPath(const benchmark::State& state) {
  return std::string(DKGRASP_TEST_DATA) + "/" + kMeshes[state.range(0)];
}

void label(benchmark::State& state, const dk::TriangleMesh& mesh) {
  state.SetLabel(std::string(kMeshes[state.range(0)]) + " " + std::to_string(mesh.triangleCount()) +
                 " triangles");
}

void BM_Read(benchmark::State& state) {
  const std::string path = meshPath(state);
  dk::LoadedMesh raw;
  for (auto _ : state) {
    raw = dk::readMeshFile(path);
    benchmark::DoNotOptimize(raw.mesh.vertices.data());
  }
  label(state, raw.mesh);
}

void BM_Clean(benchmark::State& state) {
  const dk::TriangleMesh soup = dk::readMeshFile(meshPath(state)).mesh;
  const double tolerance = dk::LoadOptions{}.weld_tolerance;
  dk::TriangleMesh mesh;
  for (auto _ : state) {
    state.PauseTiming();
    mesh = soup;
    state.ResumeTiming();
    benchmark::DoNotOptimize(dk::cleanMesh(mesh, tolerance));
  }
  label(state, mesh);
}

// The cleaned mesh, before its orientation is repaired.
dk::TriangleMesh cleanedMesh(const benchmark::State& state) {
  dk::TriangleMesh mesh = dk::readMeshFile(meshPath(state)).mesh;
  dk::cleanMesh(mesh, dk::LoadOptions{}.weld_tolerance);
  return mesh;
}

void BM_Repair(benchmark::State& state) {
  const dk::TriangleMesh cleaned = cleanedMesh(state);
  dk::TriangleMesh mesh;
  for (auto _ : state) {
    state.PauseTiming();
    mesh = cleaned;
    state.ResumeTiming();
    benchmark::DoNotOptimize(dk::repairOrientation(mesh));
  }
  label(state, mesh);
}

void BM_Topology(benchmark::State& state) {
  const dk::TriangleMesh mesh = dk::loadMesh(meshPath(state)).mesh;
  for (auto _ : state) benchmark::DoNotOptimize(dk::analyzeTopology(mesh));
  label(state, mesh);
}

void BM_Load(benchmark::State& state) {
  const std::string path = meshPath(state);
  dk::LoadedMesh loaded;
  for (auto _ : state) {
    loaded = dk::loadMesh(path);
    benchmark::DoNotOptimize(loaded.mesh.triangles.data());
  }
  label(state, loaded.mesh);
}

// Arguments index kMeshes.
BENCHMARK(BM_Read)->DenseRange(0, 1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Clean)->DenseRange(0, 1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Repair)->DenseRange(0, 1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Topology)->DenseRange(0, 1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Load)->DenseRange(0, 1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
