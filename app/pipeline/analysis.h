// The analysis pipeline: load → validate → normalise → MWS model (→ kernels → grasps).
#pragma once

#include <map>
#include <string>
#include <vector>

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
  MwsModel model;                     ///< TR
  GraspOptions grasp_options;         ///< as used: lengths in the unit frame
  GraspSynthesis grasps;              ///< kernels, safety distances, ranked pairs
  EpsilonOptions epsilon_options;     ///< as used
  WrenchFrame wrench_frame;           ///< ε's torque origin and R_max, unit frame
  /// Ferrari–Canny ε of every output grasp (strategy 1 and 2) on the input surface, by its
  /// nodes (p, q), p < q. Only these pairs: ε is never part of the search.
  std::map<std::pair<int, int>, double> epsilon;
  std::map<std::string, double> timings_ms;  ///< load, normalize, implosion, ..., total
};

/// Throws UsageError naming the first option out of range.
void validate(const AnalysisOptions& options);

/// Runs the pipeline. Throws InputError for a file that cannot be used, UsageError for bad
/// options. Writes nothing.
Analysis analyze(const AnalysisOptions& options);

}  // namespace dk
