// ε of a two-finger grasp on the object's own surface (not on TR): each finger touches the
// surface point nearest to its contact and pushes along that face's inward normal.
#pragma once

#include "core/mesh/surface_query.h"
#include "core/quality/ferrari_canny.h"

namespace dk {

/// Where ε is measured from: O and R_max = max |v - O| over the mesh's vertices.
struct WrenchFrame {
  Eigen::Vector3d reference = Eigen::Vector3d::Zero();  ///< O, the torque origin
  double r_max = 1.0;                                   ///< torque scale, same frame as O
};

/// The frame of the mesh about `reference`: R_max is its farthest vertex. For the unit frame
/// of spec §1 (O at the origin) R_max = 1 up to rounding.
WrenchFrame wrenchFrame(const TriangleMesh& mesh, const Eigen::Vector3d& reference);

/// The finger at `p` squeezing towards `q`: the surface point nearest to p and the unit
/// normal of its face. Where p's nearest point lies on an edge or vertex (several faces
/// equally near), the face whose normal best opposes the squeeze p → q is taken: the most
/// favourable face of the normal cone there.
Contact surfaceContact(const SurfaceQuery& surface, const Eigen::Vector3d& p,
                       const Eigen::Vector3d& q);

/// ε of the grasp with fingers at p and q (frame of `surface`), both soft contacts on the
/// surface. 0 when p and q meet at one surface point.
double pairEpsilon(const SurfaceQuery& surface, const WrenchFrame& frame, const Eigen::Vector3d& p,
                   const Eigen::Vector3d& q, const EpsilonOptions& options);

}  // namespace dk
