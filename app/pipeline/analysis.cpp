#include "app/pipeline/analysis.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "core/mesh/surface_query.h"
#include "core/util/errors.h"
#include "core/util/number_text.h"

namespace dk {

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Fit problems are warnings, never silent: the figures and the JSON show them too.
void addFitWarnings(const FitQuality& q, int nodes, std::vector<std::string>& warnings) {
  const std::string of = " of " + std::to_string(nodes) + " nodes ";
  if (q.folded_nodes > 0)
    warnings.push_back("fit: " + std::to_string(q.folded_nodes) + of +
                       "folded over (normal opposes the surface)");
  if (q.bridging_nodes > 0)
    warnings.push_back("fit: " + std::to_string(q.bridging_nodes) + of +
                       "bridge a hole or concavity (up to " + significantDigits(q.max_distance) +
                       " from the surface); they are never contacts");
  if (q.coverage_max > 0.1)
    warnings.push_back("fit: part of the surface is " + significantDigits(q.coverage_max) +
                       " (unit frame) from the model: thin parts may be truncated");
}

// ε of the output grasps only, on the input mesh in the unit frame (O = the origin, R_max its
// farthest vertex, 1 up to rounding). Each pair takes ~0.3 ms, so the few dozen output
// grasps cost milliseconds; the search never sees ε.
void addEpsilons(const SurfaceQuery& surface, Analysis& a) {
  a.wrench_frame = wrenchFrame(a.mesh_unit, Eigen::Vector3d::Zero());
  std::vector<std::pair<int, int>> pairs;
  for (const Grasp& g : a.grasps.search.top) pairs.emplace_back(g.p, g.q);
  for (const KernelPairGrasps& kp : a.grasps.search.kernel_pairs)
    for (const Grasp& g : kp.grasps) pairs.emplace_back(g.p, g.q);
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  std::vector<double> epsilon(pairs.size());
  const Points& x = a.grasps.field.positions;
#pragma omp parallel for schedule(dynamic)
  for (size_t i = 0; i < pairs.size(); ++i)
    epsilon[i] = pairEpsilon(surface, a.wrench_frame, x.row(pairs[i].first).transpose(),
                             x.row(pairs[i].second).transpose(), a.epsilon_options);
  for (size_t i = 0; i < pairs.size(); ++i) a.epsilon[pairs[i]] = epsilon[i];
}

}  // namespace

void validate(const AnalysisOptions& o) {
  if (o.mesh_path.empty()) throw UsageError("no mesh given");
  if (o.load.max_triangles < 1) throw UsageError("--max-triangles must be positive");
  validate(o.model);
  validate(o.grasp);
  validate(o.epsilon);
}

Analysis analyze(const AnalysisOptions& options) {
  validate(options);
  const auto start = Clock::now();
  Analysis a;
  a.mesh_path = options.mesh_path;

  auto stage = Clock::now();
  LoadedMesh loaded = loadMesh(options.mesh_path, options.load);
  a.load = std::move(loaded.report);
  a.mesh_input = std::move(loaded.mesh);
  a.warnings = a.load.warnings;
  a.orientation = repairOrientation(a.mesh_input);
  a.topology = analyzeTopology(a.mesh_input);
  for (const std::string& w : topologyWarnings(a.topology)) a.warnings.push_back(w);
  if (a.orientation.faces_flipped > 0)
    a.warnings.push_back("orientation: " + std::to_string(a.orientation.faces_flipped) +
                         " faces flipped to agree with their neighbours");
  if (!a.orientation.consistent)
    a.warnings.push_back("orientation: no consistent orientation exists; normals may be wrong");
  a.timings_ms["load"] = msSince(stage);

  stage = Clock::now();
  a.normalization = computeNormalization(a.mesh_input, a.topology.watertight);
  a.mesh_unit = normalized(a.mesh_input, a.normalization);
  a.timings_ms["normalize"] = msSince(stage);

  stage = Clock::now();
  const SurfaceQuery surface(a.mesh_unit);
  MwsTimings t;
  const bool genus_zero = a.topology.watertight && a.topology.components == 1 && a.topology.genus &&
                          *a.topology.genus == 0;
  a.model = buildMwsModel(surface, options.model, genus_zero, &t);
  a.timings_ms["implosion"] = msSince(stage) - t.wave_fronts_ms - t.cone_curvature_ms;
  a.timings_ms["wave_fronts"] = t.wave_fronts_ms;
  a.timings_ms["cone_curvature"] = t.cone_curvature_ms;
  addFitWarnings(a.model.fit.quality, a.model.nodeCount(), a.warnings);

  // Gripper lengths arrive in input units; F and the search work in the unit frame.
  a.grasp_options = options.grasp;
  a.grasp_options.search.max_width = options.grasp.search.max_width * a.normalization.scale;
  a.grasp_options.gripper.width = options.grasp.gripper.width * a.normalization.scale;
  a.grasp_options.gripper.depth = options.grasp.gripper.depth * a.normalization.scale;
  a.grasps = synthesizeGrasps(a.model, surface, a.grasp_options);
  a.timings_ms["kernels"] = a.grasps.timings.kernels_ms;
  a.timings_ms["safety"] = a.grasps.timings.safety_ms;
  a.timings_ms["search"] = a.grasps.timings.search_ms;
  stage = Clock::now();
  a.epsilon_options = options.epsilon;
  addEpsilons(surface, a);
  a.timings_ms["epsilon"] = msSince(stage);
  if (a.grasps.search.top.empty()) {
    const bool gripper = options.grasp.gripper.width > 0 || options.grasp.search.max_width < 1e300;
    a.warnings.push_back(
        gripper ? "no force-closure pair between two kernels that the gripper "
                  "can reach: the grasp list is empty"
                : "no force-closure pair between two kernels: the grasp list is empty");
  }

  a.timings_ms["total"] = msSince(start);
  return a;
}

}  // namespace dk
