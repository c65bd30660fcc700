// The analysis of one object, stage by stage (analysis.cpp lists them in order): load (read,
// clean, orient, topology) → normalise → surface index → TI → implosion → normals → wave-fronts
// → cone curvature → kernels → safety distances → features → search → ε.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/pipeline/gripper_choice.h"
#include "core/grasp/grasp_approach.h"
#include "core/grasp/grasp_synthesis.h"
#include "core/io/mesh_loading.h"
#include "core/mesh/mesh_topology.h"
#include "core/mesh/normalization.h"
#include "core/model/mws_model.h"
#include "core/quality/ferrari_canny.h"
#include "core/quality/pair_epsilon.h"

namespace dk {

/// Everything that decides an analysis; validated before any work (validate()).
struct AnalysisOptions {
  std::string mesh_path;  ///< the input mesh, any format assimp reads
  LoadOptions load;       ///< loading and cleaning
  MwsOptions model;       ///< TI level, implosion, cone curvature orders
  /// Kernels, F and the search. Its lengths (search.max_width, gripper) are given here in
  /// INPUT units and converted to the unit frame once the scale is known.
  GraspOptions grasp;
  /// ε's contact model (independent of F; the CLI sets its μ to F's unless --epsilon-mu).
  EpsilonOptions epsilon;
  /// ε is computed for strategy 1's list and for the grasps of only this many of strategy 2's
  /// kernel pairs, the strongest (strongest_kernel_pairs.h); the others' ε is null. With the
  /// surface ρ nearly every kernel pair holds grasps (2009 on the open bunny at L = 3), and ε
  /// of all of them took seconds.
  int epsilon_kernel_pairs = 50;
  /// The gripper that checks every pair that could enter a list (docs/gripper.md): "none"
  /// (contacts only, the paper's), a built-in name (builtinGripperNames) or a JSON file.
  std::string gripper = "none";
  LengthUnits units = LengthUnits::kAuto;  ///< the mesh's length unit (the gripper's are metres)
  /// The approach search; its clearance_cap is in metres here, contact_tolerance is set from
  /// the node spacing and closed from the mesh's topology.
  ApproachOptions approach;
};

/// What the gripper did to the pairs it checked (each pair once), by reason.
struct GripperRejections {
  long long checked = 0;  ///< pairs the gripper looked at (those that could enter a list)
  std::map<GraspRejection, long long> by_reason;  ///< rejected pairs by reason
};

/// The results of one object's analysis. Frames: `mesh_input` in the input's own coordinates
/// and units, `mesh_unit` and the model in the unit frame of spec §1.
struct Analysis {
  std::string mesh_path;
  LoadReport load;                    ///< what the loader read and did
  MeshTopology topology;              ///< after orientation repair
  OrientationRepair orientation;      ///< what the repair changed
  std::vector<std::string> warnings;  ///< every warning, loader's and topology's and the fit's
  TriangleMesh mesh_input;            ///< cleaned and consistently oriented, input frame
  Normalization normalization;        ///< p_unit = (p_input - centroid) * scale
  TriangleMesh mesh_unit;             ///< the same mesh in the unit frame
  /// Closest-point and ray queries on mesh_unit (its BVH), built once and shared by every
  /// stage that asks S (the fit, the gripper check, ε, `score`, `eval`).
  std::shared_ptr<const SurfaceQuery> surface_unit;
  /// S's patches (unit frame), built only when F reads S at the contacts (readsSurface): the
  /// surface safety distance and the contact normals.
  std::shared_ptr<const SurfacePatches> patches_unit;
  MwsModel model;                     ///< TR
  GraspOptions grasp_options;         ///< as used: lengths in the unit frame
  GraspSynthesis grasps;              ///< kernels, safety distances, ranked pairs
  EpsilonOptions epsilon_options;     ///< as used
  int epsilon_kernel_pairs = 0;       ///< as used (AnalysisOptions)
  WrenchFrame wrench_frame;           ///< ε's torque origin and R_max, unit frame
  /// Ferrari–Canny ε of the output grasps (strategy 1's, and strategy 2's in the
  /// epsilon_kernel_pairs strongest kernel pairs) on the input surface, by their nodes (p, q),
  /// p < q. Only these pairs: ε is never part of the search.
  std::map<std::pair<int, int>, double> epsilon;
  std::map<std::string, double> timings_ms;  ///< each stage's wall time by name, and "total"
  /// The gripper as described (metres); empty for --gripper none.
  std::optional<ParallelGripper> gripper;
  LengthUnits units = LengthUnits::kAuto;  ///< as used (never kAuto once a gripper is on)
  bool units_guessed = false;              ///< --units auto chose `units`
  double metres_per_unit = 0.0;            ///< metresPer(units); 0 without a gripper
  ApproachOptions approach;                ///< as used, unit frame
  /// The approach of every pair the gripper checked, unit frame, by nodes (p, q), p < q.
  std::map<std::pair<int, int>, GraspApproach> approaches;
  GripperRejections gripper_rejections;  ///< the same pairs by outcome
  /// Input lengths per metre (1 / metres_per_unit); 0 without a gripper.
  double unitsPerMetre() const { return metres_per_unit > 0 ? 1.0 / metres_per_unit : 0.0; }
};

/// Called after each stage of the analysis with the stage's name (as in timings_ms), e.g. to
/// measure memory stage by stage (tools/stage_memory.cpp).
using StageObserver = std::function<void(const std::string& stage)>;

/// Throws OptionError naming the first option out of range (its path in AnalysisOptions).
void validate(const AnalysisOptions& options);

/// Runs the pipeline. Throws InputError for a file that cannot be used, OptionError for bad
/// options. Writes nothing.
Analysis analyze(const AnalysisOptions& options, const StageObserver& observer = nullptr);

}  // namespace dk
