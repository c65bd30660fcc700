// The Ferrari–Canny ε quality (L1 metric) of a grasp with soft-finger contacts (Ferrari and
// Canny 1992, "Planning optimal grasps"), computed exactly from the convex hull of the contact
// wrenches (Qhull). Beyond the paper: an independent check of F. Derivations in
// docs/grasp-quality.md.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace dk {

/// The contact model of ε.
struct EpsilonOptions {
  double mu = 0.5;  ///< Coulomb friction coefficient of the cone (the same default as F's μ)
  /// γ: the largest moment about the contact normal per unit normal force, as a fraction of
  /// R_max (a soft finger's torsional friction). 0 gives hard fingers (point contacts).
  double torsion = 0.05;
  int cone_edges = 8;  ///< m: edges of the linearised (inscribed polyhedral) friction cone
};

/// Throws OptionError naming the first field out of range ("epsilon.mu"; μ, γ in [0, 10],
/// 3 <= m <= 64).
void validate(const EpsilonOptions& options);

/// One finger's contact with the object.
struct Contact {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   ///< contact point
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< OUTWARD unit surface normal there
};

/// The m edges of the linearised friction cone at a contact with INWARD unit normal n, one per
/// column, counter-clockwise about n: n + μ (cos φ_j t1 + sin φ_j t2), φ_j = 2πj/m, with a
/// deterministic tangent basis (t1, t2) of n. Each has unit normal component.
Eigen::Matrix<double, 3, Eigen::Dynamic> frictionConeEdges(const Eigen::Vector3d& inward_normal,
                                                           const EpsilonOptions& options);

/// Primitive wrenches, one per column: force (rows 0-2) and torque / R_max (rows 3-5).
using Wrenches = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// The m + 2 primitive wrenches of every contact, each for a unit normal force: the m cone
/// edges f (frictionConeEdges) with torque (c - O) × f / R_max, and the two
/// torsional wrenches (n, (c - O) × n / R_max ± γ n), n the inward normal. `reference` is O;
/// `r_max` > 0 scales torques so that ε is free of the object's size.
Wrenches contactWrenches(const std::vector<Contact>& contacts, const Eigen::Vector3d& reference,
                         double r_max, const EpsilonOptions& options);

/// Radius of the largest ball about the origin inside the convex hull of `wrenches`: the
/// smallest facet offset, or 0 when the origin is not strictly inside (ε <= 1e-12 counts as
/// 0), when the wrenches span less than the whole space, or when Qhull fails. Thread-safe;
/// Qhull's messages are discarded.
double hullEpsilon(const Wrenches& wrenches);

/// ε of the grasp: hullEpsilon(contactWrenches(...)).
double ferrariCannyEpsilon(const std::vector<Contact>& contacts, const Eigen::Vector3d& reference,
                           double r_max, const EpsilonOptions& options);

/// Below this ε is reported as 0 (the wrenches' magnitudes are O(1)).
inline constexpr double kEpsilonZero = 1e-12;

}  // namespace dk
