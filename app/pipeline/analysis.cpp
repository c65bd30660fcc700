#include "app/pipeline/analysis.h"

#include <algorithm>
#include <optional>
#include <string>
#include <utility>

#include "core/grasp/strongest_kernel_pairs.h"
#include "core/model/cone_curvature.h"
#include "core/model/model_fit.h"
#include "core/model/node_normals.h"
#include "core/util/errors.h"
#include "core/util/number_text.h"
#include "core/util/stopwatch.h"

namespace dk {

namespace {

// Runs the stages: each call times one, records it in timings_ms and tells the observer.
class Stages {
 public:
  Stages(std::map<std::string, double>& timings_ms, const StageObserver& observer)
      : timings_ms_(timings_ms), observer_(observer) {}

  template <typename Stage>
  auto operator()(const char* name, Stage&& stage) {
    const Stopwatch clock;
    auto result = stage();
    timings_ms_[name] = clock.ms();
    if (observer_) observer_(name);
    return result;
  }

 private:
  std::map<std::string, double>& timings_ms_;
  const StageObserver& observer_;
};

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

// The gripper's lengths arrive in input units; F and the search work in the unit frame.
GraspOptions inUnitFrame(const GraspOptions& options, double scale) {
  GraspOptions g = options;
  g.search.max_width = options.search.max_width * scale;
  g.gripper.width = options.gripper.width * scale;
  g.gripper.depth = options.gripper.depth * scale;
  return g;
}

// ε of the output grasps only (strategy 1's and those of the strongest kernel pairs), on the
// input mesh in the unit frame. Each pair takes ~0.3 ms, so the output costs tens of
// milliseconds; the search never sees ε.
std::map<std::pair<int, int>, double> outputEpsilons(const Analysis& a) {
  std::vector<std::pair<int, int>> pairs;
  for (const Grasp& g : a.grasps.search.top) pairs.emplace_back(g.p, g.q);
  for (const KernelPairGrasps* kp :
       strongestKernelPairs(a.grasps.search.kernel_pairs, a.grasps.snr.kernels,
                            static_cast<size_t>(a.epsilon_kernel_pairs)))
    for (const Grasp& g : kp->grasps) pairs.emplace_back(g.p, g.q);
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  std::vector<double> epsilon(pairs.size());
  const Points& x = a.grasps.field.positions;
#pragma omp parallel for schedule(dynamic)
  for (size_t i = 0; i < pairs.size(); ++i)
    epsilon[i] = pairEpsilon(*a.surface_unit, a.wrench_frame, x.row(pairs[i].first).transpose(),
                             x.row(pairs[i].second).transpose(), a.epsilon_options);
  std::map<std::pair<int, int>, double> by_pair;
  for (size_t i = 0; i < pairs.size(); ++i) by_pair[pairs[i]] = epsilon[i];
  return by_pair;
}

// The warning for an empty grasp list: the cause the pair counts name (pair_rejections.h), or
// the gripper's reasons when every pair that passed the other checks met the gripper.
std::string emptyGraspListWarning(const Analysis& a) {
  const GraspOptions& options = a.grasp_options;
  const PairRejections& rejections = a.grasps.rejections;
  const bool wave_fronts = options.contact.rho == RhoSource::kWaveFronts;
  if (!a.gripper)
    return emptyListCause(rejections, wave_fronts, options.gripper.width > 0) +
           ": the grasp list is empty";
  const std::string opening = "the " + a.gripper->name + " gripper's opening (" +
                              significantDigits(a.gripper->max_opening) + " m)";
  if (rejections.passed == 0)
    return emptyListCause(rejections, wave_fronts, true, opening) + ": the grasp list is empty";
  std::string reasons;
  for (const auto& [reason, count] : a.gripper_rejections.by_reason)
    reasons += (reasons.empty() ? "" : ", ") + std::string(graspRejectionName(reason)) + " " +
               std::to_string(count);
  return "the " + a.gripper->name + " gripper has no collision-free approach at any of the " +
         std::to_string(rejections.passed) + " pairs that pass every other check (" + reasons +
         "): the grasp list is empty";
}

double boundingDiagonal(const TriangleMesh& mesh) {
  if (mesh.vertexCount() == 0) return 0.0;
  return (mesh.vertices.colwise().maxCoeff() - mesh.vertices.colwise().minCoeff()).norm();
}

// The gripper and the units of the mesh (docs/gripper.md); a guess is always a warning.
void chooseGripper(const AnalysisOptions& options, Analysis& a) {
  a.gripper = resolveGripper(options.gripper);
  if (!a.gripper) return;
  a.units = options.units;
  if (a.units == LengthUnits::kAuto) {
    const double diagonal = boundingDiagonal(a.mesh_input);
    a.units = guessUnits(diagonal);
    a.units_guessed = true;
    a.warnings.push_back("units: --units auto took the mesh to be in " +
                         std::string(unitsName(a.units)) + " (its bounding-box diagonal is " +
                         significantDigits(diagonal) + "; auto reads up to " +
                         significantDigits(kAutoMetresUpTo) +
                         " as metres, more as millimetres): give --units to be sure");
  }
  a.metres_per_unit = metresPer(a.units);
}

}  // namespace

void validate(const AnalysisOptions& o) {
  if (o.mesh_path.empty()) throw OptionError("mesh_path", "is empty: no mesh given");
  validate(o.load);
  validate(o.model);
  validate(o.grasp);
  validate(o.epsilon);
  if (resolveGripper(o.gripper) && o.grasp.gripper.width > 0)
    throw OptionError("gripper",
                      "cannot be combined with grasp.gripper.width (the finger boxes "
                      "of --finger-width); give one of them");
  if (o.approach.steps < 1 || o.approach.steps > 3600)
    throw OptionError("approach.steps",
                      "must be in 1..3600, got " + std::to_string(o.approach.steps));
  if (!(o.approach.cone_degrees > 0.0 && o.approach.cone_degrees <= 180.0))
    throw OptionError("approach.cone_degrees",
                      "must be in (0, 180], got " + significantDigits(o.approach.cone_degrees));
  if (!o.approach.from.allFinite())
    throw OptionError("approach.from", "must be three finite numbers");
  if (!(o.approach.clearance_cap >= 0.0 && o.approach.clearance_cap <= 1.0))
    throw OptionError("approach.clearance_cap", "must be in [0, 1] m");
  if (o.epsilon_kernel_pairs < 0 || o.epsilon_kernel_pairs > 1000000)
    throw OptionError("epsilon_kernel_pairs",
                      "must be in 0..1000000, got " + std::to_string(o.epsilon_kernel_pairs));
}

Analysis analyze(const AnalysisOptions& options, const StageObserver& observer) {
  validate(options);
  const Stopwatch total;
  Analysis a;
  a.mesh_path = options.mesh_path;
  Stages stage(a.timings_ms, observer);

  LoadedMesh loaded = stage("load", [&] { return loadMesh(options.mesh_path, options.load); });
  a.warnings = loaded.warnings();
  a.load = std::move(loaded.report);
  a.mesh_input = std::move(loaded.mesh);
  a.topology = loaded.topology;
  a.orientation = loaded.orientation;
  a.normalization =
      stage("normalize", [&] { return computeNormalization(a.mesh_input, a.topology.watertight); });
  a.mesh_unit = normalized(a.mesh_input, a.normalization);
  a.surface_unit =
      stage("surface_index", [&] { return std::make_shared<const SurfaceQuery>(a.mesh_unit); });
  const SurfaceQuery& surface = *a.surface_unit;
  if (readsSurface(options.grasp.contact))
    a.patches_unit = stage("surface_patches",
                           [&] { return std::make_shared<const SurfacePatches>(a.mesh_unit); });

  // The MWS model (spec §2-§5, §7).
  std::vector<TessellatedSphere> levels =
      stage("sphere", [&] { return buildTessellatedSphereHierarchy(options.model.level); });
  MwsModel& m = a.model;
  m = stage("implosion",
            [&] { return fitModel(std::move(levels), surface, a.topology, options.model); });
  addFitWarnings(m.fit.quality, m.nodeCount(), a.warnings);
  m.normals = stage("normals", [&] { return nodeNormals(m.sphere.neighbors, m.positions()); });
  m.wave_fronts = stage(
      "wave_fronts", [&] { return WaveFronts(m.sphere.neighbors, options.model.max_cone_order); });
  m.cone_curvature = stage("cone_curvature", [&] {
    return coneCurvature(m.wave_fronts, m.positions(), m.normals, options.model.max_cone_order);
  });

  // The grasps (spec §6, §8, §9), and the gripper that checks them (docs/gripper.md).
  a.grasp_options = inUnitFrame(options.grasp, a.normalization.scale);
  chooseGripper(options, a);
  std::optional<ApproachSearch> approach;
  if (a.gripper) {
    const double unit_per_metre = a.normalization.scale / a.metres_per_unit;
    const ParallelGripper hand = a.gripper->scaled(unit_per_metre);
    a.grasp_options.search.max_width = std::min(a.grasp_options.search.max_width, hand.max_opening);
    a.approach = options.approach;
    a.approach.clearance_cap *= unit_per_metre;
    a.approach.contact_tolerance = 0.25 * m.fit.quality.spacing_mean;
    a.approach.closed = a.topology.watertight;
    approach.emplace(surface, hand, a.approach);
  }
  const GraspOptions& g = a.grasp_options;
  GraspSynthesis& s = a.grasps;
  s.snr = stage("kernels", [&] { return computeDirectionKernels(m.sphere, m.normals, g.kernels); });
  s.safety = stage("safety", [&] {
    return computeSafetyDistances(m.sphere.neighbors, m.positions(), s.snr.node_kernel);
  });
  if (a.patches_unit)
    s.surface = stage("surface_safety", [&] {
      return computeSurfaceContacts(surface, *a.patches_unit, m.positions(),
                                    kernelReferenceNormals(m, s.snr), contactCandidates(m, s.snr),
                                    rhoConeDegrees(g), g.contact.rho_max,
                                    g.contact.normal_disc_spacings * m.fit.quality.spacing_mean);
    });
  s.field = stage("features", [&] { return graspField(m, s.snr, s.safety, s.surface, g.contact); });
  const GripperClearance clearance(surface, g.gripper);
  PairFilter filter = gripperFilter(clearance, g.gripper, s.field);
  double approach_ms = 0.0;
  if (approach)  // each pair once: the two strategies may offer the same pair
    filter = [&](int p, int q) {
      auto found = a.approaches.find({p, q});
      if (found == a.approaches.end()) {
        const Stopwatch clock;
        found = a.approaches
                    .emplace(std::pair{p, q}, approach->find(s.field.positions.row(p).transpose(),
                                                             s.field.positions.row(q).transpose()))
                    .first;
        approach_ms += clock.ms();
        ++a.gripper_rejections.checked;
        if (!found->second.found()) ++a.gripper_rejections.by_reason[found->second.rejection];
      }
      return found->second.found();
    };
  s.search = stage("search", [&] { return searchGrasps(s.field, g.quality, g.search, filter); });
  if (approach) a.timings_ms["approach"] = approach_ms;
  // Why pairs were rejected, pair by pair only when the list is empty and the warning must
  // name the cause: walking the pairs no bound settles costs seconds at L = 5 on a box.
  s.rejections = stage("rejections", [&] {
    return countPairRejections(s.field, g.quality, g.search, s.search.top.empty());
  });
  if (s.search.top.empty()) a.warnings.push_back(emptyGraspListWarning(a));

  // Ferrari–Canny ε of the output grasps, on S (docs/grasp-quality.md).
  a.epsilon_options = options.epsilon;
  a.epsilon_kernel_pairs = options.epsilon_kernel_pairs;
  a.wrench_frame = wrenchFrame(a.mesh_unit, Eigen::Vector3d::Zero());
  a.epsilon = stage("epsilon", [&] { return outputEpsilons(a); });

  a.timings_ms["total"] = total.ms();
  return a;
}

}  // namespace dk
