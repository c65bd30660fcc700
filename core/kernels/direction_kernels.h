// Votes, Direction Kernels and their regions: the Simplified Normal Representation
// (spec §6; paper §2.2, eq. 3-4).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/model/tessellated_sphere.h"

namespace dk {

/// Parameters of the kernel extraction.
struct KernelOptions {
  double lambda_fraction = 0.04;  ///< λ_DK as a fraction of n: criterion (II) is Σg >= λ_DK
  int min_voted_nodes = 4;        ///< criterion (I): at least this many patch nodes with g > 0
};

/// One Direction Kernel: a patch of TI whose nodes gathered TR's normals.
struct DirectionKernel {
  int id = 0;                      ///< index in the kernel list (acceptance order)
  int patch = 0;                   ///< the TI patch (a vertex of G) it grew from
  std::vector<int> ti_nodes;       ///< the TI nodes it took (g > 0, untaken by earlier kernels)
  int votes = 0;                   ///< amplitude m(k) = Σ g over ti_nodes (eq. 3)
  double amplitude_percent = 0.0;  ///< 100 · m(k) / n
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< eq. 4, normalised (TI-quantised)
  /// The dominant direction of the TR normals that voted into the kernel (a mean shift from
  /// `normal`): not limited by TI's resolution (a few degrees at L = 3).
  Eigen::Vector3d normal_refined = Eigen::Vector3d::Zero();
  std::vector<int> region;  ///< TR nodes that voted into ti_nodes (ascending)
};

/// The Simplified Normal Representation of TR.
struct SimplifiedNormalRepresentation {
  std::vector<int> node_vote;  ///< per TR node: the TI node it voted for
  std::vector<int> votes;      ///< per TI node j: g(j); Σ g = n
  std::vector<DirectionKernel> kernels;
  std::vector<int> ti_node_kernel;  ///< per TI node: the kernel that took it, or -1
  std::vector<int> node_kernel;     ///< per TR node: the kernel of its region, or -1
};

/// Each TR node votes for the TI direction nearest to its normal (max dot product, ties to
/// the lowest index); candidates by criteria (I)/(II); disjoint kernels in descending
/// amplitude (spec §6). `node_normals` are TR's (unit frame, any rotation of the object).
SimplifiedNormalRepresentation computeDirectionKernels(const TessellatedSphere& sphere,
                                                       const Points& node_normals,
                                                       const KernelOptions& options = {});

/// Angle in radians between two kernel normals (or any two unit vectors), robust near 0 and π.
double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

}  // namespace dk
