// Ferrari–Canny ε per grasp (issue: independent grasp quality; target <= 1 ms, Dex-Net's
// Python ~90 ms). Run: build/bench/epsilon_bench [--benchmark_filter=...]
// One iteration = one grasp. Pairs on the mustard bottle (YCB 006, the bundled sample) in its
// unit frame: half uniform, half near-antipodal, so both hull shapes (origin inside or not)
// are timed. Compare the CPU column on a loaded machine.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "core/io/mesh_loading.h"
#include "core/mesh/mesh_topology.h"
#include "core/mesh/normalization.h"
#include "core/mesh/surface_samples.h"
#include "core/quality/pair_epsilon.h"

namespace {

struct Fixture {
  dk::TriangleMesh mesh_unit;
  std::unique_ptr<dk::SurfaceQuery> surface;
  dk::WrenchFrame frame;
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> pairs;
};

const Fixture& fixture() {
  static const Fixture f = [] {
    Fixture x;
    dk::TriangleMesh mesh =
        dk::loadMesh(std::string(DKGRASP_SAMPLES) + "/ycb_006_mustard_bottle.obj").mesh;
    dk::repairOrientation(mesh);
    const bool closed = dk::analyzeTopology(mesh).watertight;
    x.mesh_unit = dk::normalized(mesh, dk::computeNormalization(mesh, closed));
    x.surface = std::make_unique<dk::SurfaceQuery>(x.mesh_unit);
    x.frame = dk::wrenchFrame(x.mesh_unit, Eigen::Vector3d::Zero());
    const dk::SurfaceSamples s = dk::sampleSurface(x.mesh_unit, 1024, 5u);
    std::mt19937 rng(9);
    std::normal_distribution<double> gauss(0.0, 1.0);
    for (int i = 0; i < s.points.rows(); ++i) {
      const Eigen::Vector3d p = s.points.row(i);
      Eigen::Vector3d q = s.points.row((i * 7919 + 13) % s.points.rows());
      if (i % 2 == 1) {
        const Eigen::Vector3d in = -s.normals.row(i).transpose();
        const Eigen::Vector3d jitter(gauss(rng), gauss(rng), gauss(rng));
        const dk::RayHit hit = x.surface->castRay(p, in + 0.2 * jitter, 1e-6);
        if (hit.hit) q = hit.point;
      }
      x.pairs.emplace_back(p, q);
    }
    return x;
  }();
  return f;
}

// The whole per-grasp cost: two closest-point queries, 20 wrenches, the hull.
void BM_PairEpsilon(benchmark::State& state) {
  const Fixture& f = fixture();
  const dk::EpsilonOptions options;
  size_t i = 0, positive = 0, count = 0;
  for (auto _ : state) {
    const auto& [p, q] = f.pairs[i++ % f.pairs.size()];
    const double eps = dk::pairEpsilon(*f.surface, f.frame, p, q, options);
    positive += eps > 0;
    ++count;
    benchmark::DoNotOptimize(eps);
  }
  state.counters["positive_fraction"] = static_cast<double>(positive) / count;
}

// The hull alone on precomputed wrenches.
void BM_HullEpsilon(benchmark::State& state) {
  const Fixture& f = fixture();
  const dk::EpsilonOptions options;
  std::vector<dk::Wrenches> wrenches;
  for (const auto& [p, q] : f.pairs)
    wrenches.push_back(dk::contactWrenches(
        {dk::surfaceContact(*f.surface, p, q), dk::surfaceContact(*f.surface, q, p)},
        f.frame.reference, f.frame.r_max, options));
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(dk::hullEpsilon(wrenches[i++ % wrenches.size()]));
}

// A symmetric grasp (opposite face centres of a cube): many coplanar wrenches, which the
// unmerged hull triangulates (320 facets instead of 144).
void BM_SymmetricGraspEpsilon(benchmark::State& state) {
  const dk::EpsilonOptions options;
  const std::vector<dk::Contact> contacts = {{{1, 0, 0}, {1, 0, 0}}, {{-1, 0, 0}, {-1, 0, 0}}};
  for (auto _ : state)
    benchmark::DoNotOptimize(
        dk::ferrariCannyEpsilon(contacts, Eigen::Vector3d::Zero(), std::sqrt(3.0), options));
}

BENCHMARK(BM_PairEpsilon)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK(BM_HullEpsilon)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK(BM_SymmetricGraspEpsilon)->Unit(benchmark::kMicrosecond)->MinTime(1.0);

}  // namespace

BENCHMARK_MAIN();
