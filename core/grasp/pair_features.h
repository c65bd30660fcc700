// The six features of a contact pair and the quality F (spec §8-§9; paper §3.1, eq. 12-14).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/mesh/triangle_mesh.h"

namespace dk {

/// Parameters of F. Defaults are the paper's tuned values (§3.2) and the spec's decisions.
struct QualityOptions {
  double a = 3.9;                 ///< Fα = exp(-a α)
  double b = 5.8;                 ///< Fχ = exp(-b χ²)
  double c = 4.1;                 ///< Fρ = 1 - exp(-c ρ)
  double mu = 0.5;                ///< friction coefficient; θ = atan μ
  bool strict_antipodal = false;  ///< τ = [α <= θ] (line PQ in both cones) instead of β <= 2θ
  bool chi_literal_max = false;   ///< χ = the signed maximum of CC_2/CC_3, not largest magnitude
  bool lambda_exponential = false;  ///< Fλ = exp(-λ²) instead of 1 - λ²
};

/// What F needs of each TR node (unit frame). Built once per object.
struct GraspField {
  Points positions;              ///< n x 3
  Points normals;                ///< n x 3 outward unit normals
  std::vector<int> kernel;       ///< DK label or -1
  std::vector<double> cc2, cc3;  ///< cone curvature of orders 2 and 3
  std::vector<double> rho;       ///< safety distance ρ(P)
  std::vector<char> eligible;    ///< 0: never a contact (bridging node, outside every DK)
  /// m(k), the votes of each kernel: strategy 2 takes the strongest kernel pairs first. Empty:
  /// all equal, so kernel pairs go in (a, b) order.
  std::vector<double> kernel_votes;
};

/// The six features of spec §8 (radians, unit-frame lengths).
struct PairFeatures {
  double tau = 0, sigma = 0, alpha = 0, lambda = 0, chi = 0, rho = 0;
};

/// The six factors of eq. 12, each in [0, 1].
struct PairFactors {
  double tau = 0, sigma = 0, alpha = 0, lambda = 0, chi = 0, rho = 0;
};

/// Features, factors and F of one pair.
struct PairQuality {
  PairFeatures features;
  PairFactors factors;
  double quality = 0;  ///< F = product of the factors; 0 for an ineligible node
};

/// Evaluates the pair (p, q), p != q. Symmetric in p and q up to rounding; the search always
/// calls it with p < q so that results are bit-identical however they were found.
PairQuality evaluatePair(const GraspField& field, int p, int q, const QualityOptions& options);

/// The per-node factor bound B(P) = Fχ-bound(P) · Fρ(P), with F(P, Q) <= min(B(P), B(Q)).
double nodeQualityBound(const GraspField& field, int p, const QualityOptions& options);

/// α of spec §8 (iii): max(arccos(-n_p·d), arccos(n_q·d)) with d the unit direction P -> Q.
double facingAngle(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& n_p,
                   const Eigen::Vector3d& n_q);

/// θ = atan μ, the friction cone's half-angle.
double frictionHalfAngle(const QualityOptions& options);

}  // namespace dk
