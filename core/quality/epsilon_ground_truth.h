// Ground-truth contact pairs for the evaluation (docs/eval.md), independent of the planner's F:
// the pairs of largest Ferrari-Canny ε among contact points sampled on the object's own surface
// (an exhaustive search over all sample pairs), kept only if they differ from every better one.
#pragma once

#include <cstdint>
#include <vector>

#include "core/mesh/triangle_mesh.h"
#include "core/quality/ferrari_canny.h"

namespace dk {

/// How the ground truth is searched for.
struct GroundTruthOptions {
  int samples = 1500;         ///< contact candidates, area-uniform on the surface
  uint32_t seed = 20130101u;  ///< of the samples (the same mesh always gives the same set)
  int pairs = 5;              ///< pairs kept
  /// A kept pair differs from every better kept pair by at least this much: the farther of
  /// its two end-to-end distances, in the better of the two orders (unit frame).
  double separation = 0.25;
  EpsilonOptions epsilon;  ///< friction, torsion, cone edges
};

/// Throws OptionError naming the first bad field ("ground_truth.samples").
void validate(const GroundTruthOptions& options);

/// One ground-truth pair (unit frame) and its ε.
struct GroundTruthPair {
  Eigen::Vector3d p = Eigen::Vector3d::Zero(), q = Eigen::Vector3d::Zero();
  double epsilon = 0.0;
};

/// The search's result and cost.
struct GroundTruthSearch {
  std::vector<GroundTruthPair> pairs;  ///< best ε first
  long long pairs_total = 0;           ///< samples (samples - 1) / 2
  long long pairs_in_cones = 0;        ///< passing the friction-cone prefilter (ε evaluated)
  long long pairs_positive = 0;        ///< with ε > 0
};

/// The ε-optimal distinct pairs of `mesh_unit` (a closed, outward mesh in the unit frame of
/// spec §1, so O is the origin and R_max = 1). Deterministic; threads over the samples.
GroundTruthSearch searchGroundTruth(const TriangleMesh& mesh_unit,
                                    const GroundTruthOptions& options);

}  // namespace dk
