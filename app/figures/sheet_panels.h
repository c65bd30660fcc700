// The twelve panels of the sheet (after the paper's Figs. 3-9 and 13), one builder each, and the
// picture of one grasp candidate. Each builder throws nothing for an analysis without grasps or
// kernels: it says so in its notes.
#pragma once

#include <functional>
#include <vector>

#include "app/figures/object_display.h"
#include "app/figures/panel.h"
#include "app/pipeline/analysis.h"

namespace dk {

// ---- model_panels.cpp

/// 01-input: the shaded input mesh, its counts and every warning.
Panel inputPanel(const Analysis& analysis, const ObjectDisplay& display);
/// 02-model: TR as its own mesh coloured by the fit distance, its 3-connected wireframe, folded
/// and bridging nodes as warning-coloured spheres (Fig. 3).
Panel modelPanel(const Analysis& analysis, const ObjectDisplay& display);

// ---- kernel_panels.cpp

/// 03-votes: TI with each node's votes g as sphere size and colour (Figs. 4, 5b), two views.
Panel votesPanel(const Analysis& analysis, const ObjectDisplay& display);
/// 04-kernels-sphere: the kernels on TI in their colours, normals and amplitudes (Fig. 5c).
Panel kernelSpherePanel(const Analysis& analysis, const ObjectDisplay& display);
/// 05-kernel-regions: every kernel's region on the object, two opposite views (Figs. 5d, 6b).
Panel kernelRegionsPanel(const Analysis& analysis, const ObjectDisplay& display);

// ---- curvature_panels.cpp

/// 06/07/08-cone-curvature-J: CC_order on the object, diverging colours (Fig. 8).
Panel coneCurvaturePanel(const Analysis& analysis, const ObjectDisplay& display, int order);
/// 09-safety-wavefronts: WF_1 ... WF_jmax+1 around the best grasp's contacts, coloured by
/// order, the last complete one marked (Fig. 9); one view facing each contact.
Panel safetyWavefrontsPanel(const Analysis& analysis, const ObjectDisplay& display);

// ---- grasp_panels.cpp

/// 10-best-grasp: the best grasp with its F and six features (Figs. 7, 13a).
Panel bestGraspPanel(const Analysis& analysis, const ObjectDisplay& display);
/// 11-kernel-pairs: the best grasp of each of the strongest kernel pairs (Fig. 13b).
Panel kernelPairsPanel(const Analysis& analysis, const ObjectDisplay& display);
/// 12-ranking: a table of the top 10 grasps with their features (without a grasp, the closest
/// rejected pair).
Panel rankingPanel(const Analysis& analysis, const ObjectDisplay& display);
/// The grasp of rank `rank` (1-based) seen perpendicular to PQ with contacts, normals, line PQ,
/// gripper glyph and safety rings; rank, F and the six features in its title and notes.
/// Throws std::out_of_range if there is no such grasp.
Panel candidatePanel(const Analysis& analysis, const ObjectDisplay& display, int rank);

// ---- sheet_panels.cpp

/// The builders of the twelve panels, in order; each refers to `analysis` and `display`, which
/// must outlive it. Building one at a time keeps one scene alive at a time.
std::vector<std::function<Panel()>> sheetPanelBuilders(const Analysis& analysis,
                                                       const ObjectDisplay& display);

}  // namespace dk
