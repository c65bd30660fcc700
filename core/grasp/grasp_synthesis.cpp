#include "core/grasp/grasp_synthesis.h"

#include <numbers>
#include <string>

#include "core/util/errors.h"
#include "core/util/number_text.h"

namespace dk {

namespace {

template <typename T>
void requireRange(T value, T lo, T hi, const char* field) {
  if (!(value >= lo && value <= hi))
    throw OptionError(field, "must be in [" + exactDigits(lo) + ", " + exactDigits(hi) + "], got " +
                                 exactDigits(value));
}

}  // namespace

void validate(const GraspOptions& o) {
  requireRange(o.kernels.lambda_fraction, 0.0, 1.0, "grasp.kernels.lambda_fraction");
  requireRange(o.kernels.min_voted_nodes, 1, 6, "grasp.kernels.min_voted_nodes");
  requireRange(o.quality.a, 0.0, 100.0, "grasp.quality.a");
  requireRange(o.quality.b, 0.0, 100.0, "grasp.quality.b");
  requireRange(o.quality.c, 0.0, 100.0, "grasp.quality.c");
  requireRange(o.quality.mu, 0.0, 10.0, "grasp.quality.mu");
  requireRange(o.search.top_k, 0, 100000, "grasp.search.top_k");
  requireRange(o.search.per_kernel_pair, 0, 1000, "grasp.search.per_kernel_pair");
  requireRange(o.search.kernel_pairs, 0, 1000000, "grasp.search.kernel_pairs");
  if (!(o.search.max_width > 0.0)) throw OptionError("grasp.search.max_width", "must be positive");
  requireRange(o.gripper.width, 0.0, 10.0, "grasp.gripper.width");
  requireRange(o.gripper.depth, 0.0, 10.0, "grasp.gripper.depth");
  validate(o.contact);
}

std::vector<char> contactCandidates(const MwsModel& model,
                                    const SimplifiedNormalRepresentation& snr) {
  std::vector<char> candidate(static_cast<size_t>(model.nodeCount()), 1);
  for (size_t i = 0; i < candidate.size(); ++i)
    if (model.fit.bridging[i] || snr.node_kernel[i] < 0) candidate[i] = 0;
  return candidate;
}

Points kernelReferenceNormals(const MwsModel& model, const SimplifiedNormalRepresentation& snr) {
  Points reference = model.normals;
  for (int i = 0; i < model.nodeCount(); ++i) {
    const int k = snr.node_kernel[static_cast<size_t>(i)];
    if (k >= 0) reference.row(i) = snr.kernels[static_cast<size_t>(k)].normal_refined.transpose();
  }
  return reference;
}

double rhoConeDegrees(const GraspOptions& o) {
  return o.contact.rho_angle_degrees >= 0.0
             ? o.contact.rho_angle_degrees
             : frictionHalfAngle(o.quality) * 180.0 / std::numbers::pi;
}

GraspField graspField(const MwsModel& model, const SimplifiedNormalRepresentation& snr,
                      const SafetyDistances& safety, const SurfaceContacts& surface,
                      const ContactOptions& contact) {
  const int n = model.nodeCount();
  GraspField f;
  f.positions = model.positions();
  f.normals = contact.normals == ContactNormals::kSurface ? surface.normals : model.normals;
  f.kernel = snr.node_kernel;
  f.cc2.resize(n);
  f.cc3.resize(n);
  for (int i = 0; i < n; ++i) {
    f.cc2[i] = model.cone_curvature(i, 1);
    f.cc3[i] = model.cone_curvature(i, 2);
  }
  f.rho = contact.rho == RhoSource::kSurface ? surface.rho : safety.rho;
  f.eligible = contactCandidates(model, snr);
  for (const DirectionKernel& k : snr.kernels) f.kernel_votes.push_back(k.votes);
  return f;
}

PairFilter gripperFilter(const GripperClearance& clearance, const GripperGeometry& gripper,
                         const GraspField& field) {
  if (!(gripper.width > 0.0)) return nullptr;
  return [&clearance, &field](int p, int q) {
    return clearance.reachable(field.positions.row(p).transpose(),
                               field.positions.row(q).transpose());
  };
}

}  // namespace dk
