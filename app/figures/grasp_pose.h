// How the picture of a grasp is set up and drawn: the view perpendicular to PQ, the hand's
// approach and finger size, and the glyphs (contacts, normals, line PQ, the opened hand).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "app/figures/object_display.h"
#include "app/pipeline/analysis.h"
#include "render/scene/scene.h"

namespace dk {

/// How the picture of a grasp is set up: the camera looks perpendicular to PQ (both contacts
/// apart on the image) from the side nearest the object views' direction, the object's up at
/// the top; the hand moves across PQ in the image plane, from the side that needs the shorter
/// fingers without passing through the object (from above on a tie). Unit frame.
struct GraspPose {
  Eigen::Vector3d p, q;            ///< the contacts
  Eigen::Vector3d n_p, n_q;        ///< their unit normals
  Eigen::Vector3d approach;        ///< the direction the hand moves in, orthogonal to PQ
  Eigen::Vector3d view_direction;  ///< from the eye towards the object, orthogonal to PQ
  Eigen::Vector3d image_up;        ///< orthogonal to PQ and the view direction
  double finger_width = 0;         ///< the gripper's, or 8% of the object's framing radius
  double finger_depth = 0;         ///< the gripper's, or enough to reach past the object
  double opening = 0;              ///< how far the hand is drawn opened on each side
  /// With --gripper: the gripper the search checked, at the approach it chose, opened to the
  /// pair's width plus its margin (fingers at P and Q, palm). Empty: the schematic hand.
  std::vector<render::Box> checked_hand;
};

/// The pose of grasp `grasp` on `display`'s object.
GraspPose graspPose(const Analysis& analysis, const ObjectDisplay& display, const Grasp& grasp);

/// Adds the grasp's glyphs to `scene`: contact spheres of `contact_radius` in `contact`,
/// normals, the line PQ and (`with_gripper`) the hand: the checked gripper when there is one,
/// else a schematic opened slightly so that the contacts stay in sight (the pre-grasp pose).
void addGraspGlyphs(render::Scene& scene, const GraspPose& pose, double contact_radius,
                    const render::Rgb& contact, bool with_gripper);

/// A grasp's glyphs as added to a scene, and how they are best seen.
struct GraspLayer {
  Eigen::Vector3d p_unit = Eigen::Vector3d::Zero();     ///< contact P, unit frame
  Eigen::Vector3d q_unit = Eigen::Vector3d::Zero();     ///< contact Q, unit frame
  Eigen::Vector3d approach = Eigen::Vector3d::UnitZ();  ///< unit: the way the hand moves in
  /// Unit: from the eye towards the object, perpendicular to PQ (both contacts apart).
  Eigen::Vector3d view_direction = Eigen::Vector3d::UnitY();
  Eigen::Vector3d image_up = Eigen::Vector3d::UnitZ();  ///< unit: the top of that view
  render::Points fit_points;  ///< the hand's box corners and the normals' tips, unit frame
};

/// Adds the glyphs of the grasp of rank `rank` (1-based) to `scene`: contact spheres, normals,
/// line PQ, the hand opened slightly and, with `safety_rings`, thin safety rings, as
/// 10-best-grasp draws them. Throws std::out_of_range if there is no such grasp.
GraspLayer addGraspLayer(render::Scene& scene, const Analysis& analysis,
                         const ObjectDisplay& display, int rank, bool safety_rings);

}  // namespace dk
