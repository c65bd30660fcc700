#include "core/grasp/grasp_synthesis.h"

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
  if (!(o.search.max_width > 0.0)) throw OptionError("grasp.search.max_width", "must be positive");
  requireRange(o.gripper.width, 0.0, 10.0, "grasp.gripper.width");
  requireRange(o.gripper.depth, 0.0, 10.0, "grasp.gripper.depth");
}

GraspField graspField(const MwsModel& model, const SimplifiedNormalRepresentation& snr,
                      const SafetyDistances& safety) {
  const int n = model.nodeCount();
  GraspField f;
  f.positions = model.positions();
  f.normals = model.normals;
  f.kernel = snr.node_kernel;
  f.cc2.resize(n);
  f.cc3.resize(n);
  for (int i = 0; i < n; ++i) {
    f.cc2[i] = model.cone_curvature(i, 1);
    f.cc3[i] = model.cone_curvature(i, 2);
  }
  f.rho = safety.rho;
  f.eligible.assign(n, 1);
  for (int i = 0; i < n; ++i)
    if (model.fit.bridging[i] || f.kernel[i] < 0) f.eligible[i] = 0;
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
