// Grasp synthesis on an MWS model: kernels → safety distances → features → ranked search.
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

/// Wall-clock time of each stage, milliseconds.
struct GraspTimings {
  double kernels_ms = 0, safety_ms = 0, search_ms = 0;
};

/// What the synthesis found, unit frame.
struct GraspSynthesis {
  SimplifiedNormalRepresentation snr;
  SafetyDistances safety;
  GraspField field;
  SearchResult search;
  GraspTimings timings;
};

/// Runs the synthesis on `model`; `surface_unit` (the object in the unit frame) is needed only
/// for the gripper check. Bridging nodes are never contacts.
GraspSynthesis synthesizeGrasps(const MwsModel& model, const SurfaceQuery& surface_unit,
                                const GraspOptions& options);

/// Checks GraspOptions; throws UsageError naming the first bad field.
void validate(const GraspOptions& options);

}  // namespace dk
