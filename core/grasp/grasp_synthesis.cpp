#include "core/grasp/grasp_synthesis.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/util/errors.h"
#include "core/util/number_text.h"

namespace dk {

namespace {
double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

template <typename T>
void requireRange(T value, T lo, T hi, const char* name) {
  if (!(value >= lo && value <= hi))
    throw UsageError(std::string(name) + " must be in [" + exactDigits(lo) + ", " +
                     exactDigits(hi) + "], got " + exactDigits(value));
}
}  // namespace

void validate(const GraspOptions& o) {
  requireRange(o.kernels.lambda_fraction, 0.0, 1.0, "--lambda-dk");
  requireRange(o.kernels.min_voted_nodes, 1, 6, "kernel criterion (I) node count");
  requireRange(o.quality.a, 0.0, 100.0, "--a");
  requireRange(o.quality.b, 0.0, 100.0, "--b");
  requireRange(o.quality.c, 0.0, 100.0, "--c");
  requireRange(o.quality.mu, 0.0, 10.0, "--mu");
  requireRange(o.search.top_k, 0, 100000, "--top");
  requireRange(o.search.per_kernel_pair, 0, 1000, "grasps per kernel pair");
  if (!(o.search.max_width > 0.0)) throw UsageError("--max-opening must be positive");
  requireRange(o.gripper.width, 0.0, 10.0, "--finger-width");
  requireRange(o.gripper.depth, 0.0, 10.0, "--finger-depth");
}

GraspSynthesis synthesizeGrasps(const MwsModel& model, const SurfaceQuery& surface_unit,
                                const GraspOptions& o) {
  validate(o);
  GraspSynthesis g;
  auto start = std::chrono::steady_clock::now();
  g.snr = computeDirectionKernels(model.sphere, model.normals, o.kernels);
  g.timings.kernels_ms = msSince(start);

  start = std::chrono::steady_clock::now();
  g.safety = computeSafetyDistances(model.sphere.neighbors, model.positions(), g.snr.node_kernel);
  g.timings.safety_ms = msSince(start);

  start = std::chrono::steady_clock::now();
  const int n = model.nodeCount();
  GraspField& f = g.field;
  f.positions = model.positions();
  f.normals = model.normals;
  f.kernel = g.snr.node_kernel;
  f.cc2.resize(n);
  f.cc3.resize(n);
  for (int i = 0; i < n; ++i) {
    f.cc2[i] = model.cone_curvature(i, 1);
    f.cc3[i] = model.cone_curvature(i, 2);
  }
  f.rho = g.safety.rho;
  f.eligible.assign(n, 1);
  for (int i = 0; i < n; ++i)
    if (model.fit.bridging[i] || f.kernel[i] < 0) f.eligible[i] = 0;

  PairFilter filter;
  GripperClearance clearance(surface_unit, o.gripper);
  if (o.gripper.width > 0.0)
    filter = [&](int p, int q) {
      return clearance.reachable(f.positions.row(p).transpose(), f.positions.row(q).transpose());
    };
  g.search = searchGrasps(f, o.quality, o.search, filter);
  g.timings.search_ms = msSince(start);
  return g;
}

}  // namespace dk
