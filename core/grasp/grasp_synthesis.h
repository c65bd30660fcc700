// Grasp synthesis on an MWS model (spec §6-§9): its options, the per-node field that F reads,
// and the results of its stages (kernels, safety distances, the ranked search), which the
// pipeline (app/pipeline/analysis.cpp) runs one by one.
#pragma once

#include "core/grasp/grasp_search.h"
#include "core/grasp/gripper_clearance.h"
#include "core/grasp/pair_rejections.h"
#include "core/kernels/direction_kernels.h"
#include "core/kernels/safety_distance.h"
#include "core/kernels/surface_safety.h"
#include "core/model/mws_model.h"

namespace dk {

/// Every parameter of the synthesis.
struct GraspOptions {
  KernelOptions kernels;    ///< λ_DK and criterion (I)
  QualityOptions quality;   ///< a, b, c, μ and the options of F
  SearchOptions search;     ///< K, per-kernel-pair count, exhaustive, width limit (unit frame)
  GripperGeometry gripper;  ///< finger boxes (unit frame); width 0: not checked
  ContactOptions contact;   ///< which ρ and which contact normals F reads
};

/// Checks GraspOptions; throws OptionError naming the first bad field ("grasp.quality.mu").
void validate(const GraspOptions& options);

/// What the synthesis found, unit frame.
struct GraspSynthesis {
  SimplifiedNormalRepresentation snr;  ///< votes, kernels and each node's kernel label
  SafetyDistances safety;              ///< the paper's ρ (wave-fronts) of every node
  SurfaceContacts surface;             ///< ρ_s and S's normal at every candidate node
  GraspField field;                    ///< what F reads of every node
  SearchResult search;                 ///< both strategies' ranked pairs
  PairRejections rejections;           ///< every pair by the first check that rules it out
};

/// The nodes that may be contacts: in a kernel region and not bridging.
std::vector<char> contactCandidates(const MwsModel& model,
                                    const SimplifiedNormalRepresentation& snr);

/// Per node, the refined normal of its kernel (the reference of ρ_s); its own normal outside
/// every kernel.
Points kernelReferenceNormals(const MwsModel& model, const SimplifiedNormalRepresentation& snr);

/// θρ in degrees: options.contact's, or atan μ when that is negative.
double rhoConeDegrees(const GraspOptions& options);

/// The per-node inputs of F: TR's positions, the contact normals and ρ that `contact` chooses
/// (S's or TR's normals; ρ_s or the wave-fronts' ρ), kernel labels, CC_2 and CC_3, and which
/// nodes may be contacts (contactCandidates).
GraspField graspField(const MwsModel& model, const SimplifiedNormalRepresentation& snr,
                      const SafetyDistances& safety, const SurfaceContacts& surface,
                      const ContactOptions& contact);

/// The search's filter for `gripper` on the field's nodes: a pair passes when some approach
/// leaves both fingers free (GripperClearance). Empty when the gripper is not checked
/// (width 0). `clearance` must outlive the filter.
PairFilter gripperFilter(const GripperClearance& clearance, const GripperGeometry& gripper,
                         const GraspField& field);

}  // namespace dk
