// Colour maps: categorical ids, magnitudes (viridis) and signed values (blue-white-red).
#pragma once

#include <Eigen/Core>

#include "render/scene/scene.h"

namespace dk::render {

/// Continuous colour maps.
enum class Colormap {
  kViridis,    ///< magnitudes: dark purple (low) to yellow (high), perceptually uniform
  kDiverging,  ///< signed values: blue (negative), white (zero), red (positive)
};

/// An interval of scalar values mapped onto a colour map.
struct ScalarRange {
  double min = 0.0;  ///< maps to the low end
  double max = 1.0;  ///< maps to the high end
};

/// Grey, for elements that belong to no category (id < 0) or have no value (NaN).
Rgb noneColor();

/// Colour of category `id`: Paul Tol's colour-blind-safe "muted" scheme for ids 0-8; later ids
/// repeat it, alternately lighter and darker, so every id gets a fixed colour. noneColor() for
/// id < 0.
Rgb categoricalColor(int id);

/// Viridis at t in [0, 1] (clamped), from the 256-entry table of its published definition.
Rgb viridis(double t);

/// Diverging map at s in [-1, 1] (clamped): -1 blue, 0 exactly white, +1 red. Built like
/// Moreland's cool-warm map (interpolation in Msh space) with a white midpoint.
Rgb diverging(double s);

/// `value` through `map`, with `range` mapped onto the whole map (kDiverging puts the range's
/// midpoint at white). NaN gives noneColor(); values outside the range clamp.
Rgb mapScalar(Colormap map, double value, const ScalarRange& range);

/// mapScalar for every entry: one colour row per value, for Mesh::vertex_colors/face_colors.
Colors mapScalars(Colormap map, const Eigen::VectorXd& values, const ScalarRange& range);

/// categoricalColor for every id: one colour row per id.
Colors categoricalColors(const Eigen::VectorXi& ids);

/// Smallest and largest finite value, or [0, 1] if there is none; a constant becomes a range of
/// width 1 centred on it.
ScalarRange rangeOf(const Eigen::VectorXd& values);

/// [-m, m] with m the largest finite |value| ([-1, 1] if all are zero or none is finite), so
/// that zero maps to the centre of a diverging map.
ScalarRange symmetricRangeOf(const Eigen::VectorXd& values);

}  // namespace dk::render
