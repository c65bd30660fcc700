// `analyze` stage by stage on a ~70k-triangle scan (issue: MWS model) and the grasp stages
// (issue: kernels and grasps). Run: build/bench/analyze_bench [--benchmark_filter=...]
// Counters are milliseconds per stage (mean over iterations), the process's CPU time per run
// (all threads) and peak resident memory.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <map>
#include <string>

#include "app/pipeline/analysis.h"

namespace {

// CPU time of the whole process (every thread), milliseconds: under load from other processes
// it stays close to what an idle machine would measure, while wall time does not.
double processCpuMs() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return 1e3 * (usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-3 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

double peakRssMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

void analyzeStages(benchmark::State& state, const std::string& mesh) {
  dk::AnalysisOptions options;
  options.mesh_path = std::string(DKGRASP_TEST_DATA) + "/" + mesh;
  options.model.level = static_cast<int>(state.range(0));
  std::map<std::string, double> sum;
  long long evaluated = 0, total = 0;
  const double cpu_start = processCpuMs();
  for (auto _ : state) {
    const dk::Analysis a = dk::analyze(options);
    for (const auto& [stage, ms] : a.timings_ms) sum[stage] += ms;
    evaluated = a.grasps.search.pairs_evaluated;
    total = a.grasps.search.pairs_total;
    benchmark::DoNotOptimize(a.grasps.search.top.data());
  }
  state.counters["process_cpu_ms"] =
      (processCpuMs() - cpu_start) / static_cast<double>(state.iterations());
  for (const auto& [stage, ms] : sum)
    state.counters[stage + "_ms"] = ms / static_cast<double>(state.iterations());
  state.counters["grasp_stages_ms"] =
      (sum["kernels"] + sum["safety"] + sum["features"] + sum["search"]) /
      static_cast<double>(state.iterations());
  state.counters["pairs_evaluated"] = static_cast<double>(evaluated);
  state.counters["pruning_ratio"] = evaluated > 0 ? static_cast<double>(total) / evaluated : 0.0;
  state.counters["peak_rss_mb"] = peakRssMb();
}

void BM_AnalyzeOpenBunny(benchmark::State& state) {
  analyzeStages(state, "stanford_bunny_open.obj");
}
void BM_AnalyzeMustard(benchmark::State& state) {
  analyzeStages(state, "ycb_006_mustard_bottle.obj");
}

BENCHMARK(BM_AnalyzeOpenBunny)->Arg(3)->Arg(5)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_AnalyzeMustard)->Arg(3)->Arg(5)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
