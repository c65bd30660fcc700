// The approach of a parallel-jaw gripper to a contact pair (beyond the paper; docs/gripper.md):
// around the closing axis PQ, the approach directions where the open gripper (fingers at the
// pair's width plus a margin, palm) does not intersect the mesh and each pad's closing sweep
// meets the object first at its contact; the one with the most clearance wins.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/grasp/parallel_gripper.h"
#include "core/mesh/surface_query.h"
#include "core/mesh/triangle_box_tree.h"

namespace dk {

/// Why a pair has no collision-free approach (the first check that failed at the approach
/// that got furthest).
enum class GraspRejection : int {
  kNone = 0,  ///< an approach was found
  kOpening,   ///< |PQ| outside the gripper's opening range
  kApproach,  ///< no approach direction lies in the --approach-from cone
  kFingers,   ///< a finger box intersects the object (or lies inside it) at every approach
  kSweep,     ///< a pad's closing sweep meets the object before its contact
  kPalm,      ///< the fingers fit but the palm intersects the object
};

/// "opening", "approach", "fingers", "sweep", "palm" ("" for kNone).
const char* graspRejectionName(GraspRejection rejection);

/// How approaches are searched. Lengths in the frame of the surface (the unit frame).
struct ApproachOptions {
  int steps = 36;  ///< approach directions perpendicular to PQ, every 360°/steps
  /// Zero: any side. Else the gripper must come from this side: the direction from the object
  /// towards the palm within cone_degrees of it (0,0,1 for "from above" with z up).
  Eigen::Vector3d from = Eigen::Vector3d::Zero();
  double cone_degrees = 45.0;      ///< half-angle of the --approach-from cone
  double clearance_cap = 0.01;     ///< clearance is measured up to this distance
  double contact_tolerance = 0.0;  ///< a pad's sweep stops this short of its contact plane
  bool closed = true;              ///< the mesh is closed: a box wholly inside it collides too
};

/// The chosen approach of one pair, or why there is none.
struct GraspApproach {
  GraspRejection rejection = GraspRejection::kNone;
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();  ///< G in the surface's frame
  double opening = 0.0;                                ///< the gap between the pads, open
  /// Least distance of the palm and fingers to the mesh, at most the cap; a finger's leaves out
  /// the mesh wholly between the pad planes (the object it closes on).
  double clearance = 0.0;
  int approaches_tried = 0, approaches_free = 0;
  bool found() const { return rejection == GraspRejection::kNone; }
};

/// The approach directions (z of G, unit, perpendicular to the unit closing axis x) tried for
/// a pair: every 360°/steps from a fixed reference, after the one nearest to options.from
/// when that is set, and only those within its cone.
std::vector<Eigen::Vector3d> approachDirections(const Eigen::Vector3d& x,
                                                const ApproachOptions& options);

/// What collides of a gripper at a given pose.
struct PoseCollision {
  bool finger_p = false, finger_q = false, palm = false;  ///< each part intersects the mesh
  double clearance = 0.0;  ///< least distance of fingers and palm to the mesh, <= the cap
  bool free() const { return !finger_p && !finger_q && !palm; }
};

/// The approach search on one mesh: builds a box tree over its triangles once. Thread-safe;
/// keeps a reference to `surface`, which must outlive it.
class ApproachSearch {
 public:
  /// `gripper` in the surface's frame (ParallelGripper::scaled).
  ApproachSearch(const SurfaceQuery& surface, const ParallelGripper& gripper,
                 const ApproachOptions& options);

  /// The best approach to the pair (p, q), x from p to q.
  GraspApproach find(const Eigen::Vector3d& p, const Eigen::Vector3d& q) const;

  /// The gripper at `pose` (G in the surface's frame) with the pads `opening` apart.
  PoseCollision check(const Eigen::Matrix4d& pose, double opening) const;

  /// True if `point` is inside the mesh (ray parity; always false when options.closed is not).
  bool inside(const Eigen::Vector3d& point) const;

  const ParallelGripper& gripper() const { return gripper_; }
  const ApproachOptions& options() const { return options_; }

 private:
  /// The mesh's triangles that may meet `box` (in G, posed by R and origin), moved into G;
  /// `ids` is scratch, kept by the caller so that the hot loop does not allocate.
  void trianglesInBox(const AxisBox& box, const Eigen::Matrix3d& R, const Eigen::Vector3d& origin,
                      std::vector<int>& ids,
                      std::vector<std::array<Eigen::Vector3d, 3>>& into) const;
  std::vector<AxisBox> padSweeps(const Eigen::Vector3d& p, const Eigen::Vector3d& q,
                                 double opening) const;
  const SurfaceQuery& surface_;
  TriangleBoxTree tree_;  // over surface_'s mesh: which triangles a posed box may meet
  ParallelGripper gripper_;
  ApproachOptions options_;
};

}  // namespace dk
