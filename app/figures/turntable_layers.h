// What a turntable shows: layers named on the command line, and the one scene they make together
// (the object coloured by at most one surface layer, glyph layers on it).
#pragma once

#include <string>
#include <vector>

#include "app/figures/object_display.h"
#include "app/figures/panel.h"
#include "app/pipeline/analysis.h"
#include "render/image/color_bar.h"
#include "render/scene/scene.h"

namespace dk {

/// One layer of a turntable.
enum class TurntableLayerKind {
  kKernels,        ///< "kernels": the object in its kernel regions' colours, kernels named
  kConeCurvature,  ///< "cc:J": CC_J on the object, diverging colours (J = 1..max cone order)
  kFit,            ///< "fit": the fit distance node to S on the object
  kGrasp,          ///< "grasp": the best grasp: contacts, normals, PQ and the opened hand
  kSafety,         ///< "safety": the best grasp's safety wave-fronts around both contacts
};

/// A parsed layer name.
struct TurntableLayer {
  TurntableLayerKind kind = TurntableLayerKind::kKernels;
  int order = 0;     ///< the cone curvature order of kConeCurvature, else 0
  std::string name;  ///< as given, normalised ("cc:2")
};

/// The layers shown when none are named: kernel regions and the best grasp with its gripper.
std::vector<std::string> defaultTurntableLayers();

/// Parses layer names (each may itself be a comma-separated list); an empty list means the
/// default; repeats count once. Throws OptionError for an unknown name, a cone curvature order
/// outside 1..20, or two layers that both colour the object (kernels, cc:J, fit).
std::vector<TurntableLayer> parseTurntableLayers(const std::vector<std::string>& names);

/// Everything every frame of a turntable shows, whatever side it is seen from.
struct TurntableScene {
  render::Scene scene;                              ///< unit frame
  std::vector<SurfaceLabel> labels;                 ///< drawn where their surface faces the eye
  render::Points fit_points;                        ///< must stay inside every frame, unit frame
  std::string title;                                ///< the caption bar's first line
  std::vector<std::string> details;                 ///< its further lines, one per layer
  std::vector<render::ColorBarOptions> color_bars;  ///< drawn in the caption bar (0 or 1)
};

/// Builds the scene of `layers` on `display`. A grasp layer on an analysis without grasps
/// draws nothing and says so in its detail line. Throws OptionError for a cone curvature order the
/// analysis did not compute.
TurntableScene buildTurntableScene(const Analysis& analysis, const ObjectDisplay& display,
                                   const std::vector<TurntableLayer>& layers);

}  // namespace dk
