// Grasp synthesis on an MWS model (spec §6-§9): its options, the per-node field that F reads,
// and the results of its stages (kernels, safety distances, the ranked search), which the
// pipeline (app/pipeline/analysis.cpp) runs one by one.
#pragma once

#include "core/grasp/grasp_search.h"
#include "core/grasp/gripper_clearance.h"
#include "core/kernels/direction_kernels.h"
#include "core/kernels/safety_distance.h"
#include "core/model/mws_model.h"

namespace dk {

/// Every parameter of the synthesis.
struct GraspOptions {
  KernelOptions kernels;    ///< λ_DK and criterion (I)
  QualityOptions quality;   ///< a, b, c, μ and the options of F
  SearchOptions search;     ///< K, per-kernel-pair count, exhaustive, width limit (unit frame)
  GripperGeometry gripper;  ///< finger boxes (unit frame); width 0: not checked
};

/// Checks GraspOptions; throws OptionError naming the first bad field ("grasp.quality.mu").
void validate(const GraspOptions& options);

/// What the synthesis found, unit frame.
struct GraspSynthesis {
  SimplifiedNormalRepresentation snr;  ///< votes, kernels and each node's kernel label
  SafetyDistances safety;              ///< ρ of every node
  GraspField field;                    ///< what F reads of every node
  SearchResult search;                 ///< both strategies' ranked pairs
};

/// The per-node inputs of F: TR's positions and normals, kernel labels, CC_2 and CC_3, ρ, and
/// which nodes may be contacts (bridging nodes and nodes outside every kernel may not).
GraspField graspField(const MwsModel& model, const SimplifiedNormalRepresentation& snr,
                      const SafetyDistances& safety);

/// The search's filter for `gripper` on the field's nodes: a pair passes when some approach
/// leaves both fingers free (GripperClearance). Empty when the gripper is not checked
/// (width 0). `clearance` must outlive the filter.
PairFilter gripperFilter(const GripperClearance& clearance, const GripperGeometry& gripper,
                         const GraspField& field);

}  // namespace dk
