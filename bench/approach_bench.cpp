// The gripper's approach search and pose scoring (issue 17; targets: <= 20 ms per object for
// the top 20 at L = 3, <= 1 ms per pose in `score --poses`). Run: build/bench/approach_bench.
// The mustard bottle (YCB 006, the bundled sample, metres) and the duck (tests/data, taken as
// millimetres) analysed at L = 3 with the panda; one iteration of
// approachTop20 = ApproachSearch::find on the top 20 pairs of the search without a gripper;
// one of scorePoses = 20 collision-free poses of the analysis closed and scored (collision, F, ε).
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>

#include "app/pipeline/analysis.h"
#include "app/pipeline/pose_scores.h"

namespace {

struct Fixture {
  dk::Analysis analysis;
  std::unique_ptr<dk::ApproachSearch> search;
  std::vector<dk::GripperPose> poses;
};

const Fixture& fixture(const std::string& path) {
  static std::map<std::string, std::unique_ptr<Fixture>> cache;
  auto& slot = cache[path];
  if (slot) return *slot;
  slot = std::make_unique<Fixture>();
  dk::AnalysisOptions o;
  o.mesh_path = path;
  o.model.level = 3;
  o.gripper = "panda";
  o.units = path.find("duck") != std::string::npos ? dk::LengthUnits::kMillimetres
                                                   : dk::LengthUnits::kMetres;
  slot->analysis = dk::analyze(o);
  dk::Analysis& a = slot->analysis;
  const double unit_per_metre = a.normalization.scale / a.metres_per_unit;
  slot->search = std::make_unique<dk::ApproachSearch>(
      *a.surface_unit, a.gripper->scaled(unit_per_metre), a.approach);
  for (const auto& [pair, approach] : a.approaches)
    if (approach.found() && slot->poses.size() < 20) {
      dk::GripperPose pose;
      pose.pose = approach.pose;
      pose.pose.block<3, 1>(0, 3) = a.normalization.toInput(approach.pose.block<3, 1>(0, 3));
      slot->poses.push_back(pose);
    }
  return *slot;
}

// The top 20 of strategy 1 without a gripper: the pairs the check sees first.
void approachTop20(benchmark::State& state, const std::string& path) {
  const Fixture& f = fixture(path);
  const dk::Analysis& a = f.analysis;
  dk::SearchOptions top20 = a.grasp_options.search;
  top20.top_k = 20;
  const dk::SearchResult plain = dk::searchGrasps(a.grasps.field, a.grasp_options.quality, top20);
  int found = 0;
  for (auto _ : state)
    for (const dk::Grasp& g : plain.top) {
      const dk::GraspApproach r = f.search->find(a.grasps.field.positions.row(g.p).transpose(),
                                                 a.grasps.field.positions.row(g.q).transpose());
      found += r.found();
      benchmark::DoNotOptimize(r);
    }
  state.counters["pairs"] = static_cast<double>(plain.top.size());
  state.counters["pipeline_pairs_checked"] = static_cast<double>(a.gripper_rejections.checked);
  state.counters["pipeline_approach_ms"] = a.timings_ms.at("approach");
}

// All 20 poses per iteration (the box tree is built once per call, as in `score`): the time
// per pose is the figure divided by `poses`.
void scorePoses(benchmark::State& state, const std::string& path) {
  const Fixture& f = fixture(path);
  for (auto _ : state) {
    const std::vector<dk::PoseScore> s =
        dk::scoreGripperPoses(f.analysis, f.poses, dk::PoseConvention::kDkgrasp);
    benchmark::DoNotOptimize(s);
  }
  state.counters["poses"] = static_cast<double>(f.poses.size());
}

const std::string kMustard = std::string(DKGRASP_SAMPLES) + "/ycb_006_mustard_bottle.obj";
const std::string kDuck = std::string(DKGRASP_TEST_DATA) + "/duck.obj";

BENCHMARK_CAPTURE(approachTop20, mustard, kMustard)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(approachTop20, duck, kDuck)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(scorePoses, mustard, kMustard)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(scorePoses, duck, kDuck)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
