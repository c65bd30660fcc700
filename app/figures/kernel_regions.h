// The kernel regions on the object: each display triangle in its kernel's colour, the kernels
// named near their regions' middles, and the legend of their colours.
#pragma once

#include <functional>
#include <vector>

#include "app/figures/object_display.h"
#include "app/figures/panel.h"
#include "app/pipeline/analysis.h"
#include "render/scene/scene.h"

namespace dk {

/// How many kernels the legends and labels name; the rest are counted.
inline constexpr int kNamedKernels = 12;

/// Per display triangle: `color_of(k)` of the kernel k of its nearest TR node (-1: in none),
/// uncoveredColor() where TR does not reach.
render::Colors kernelFaceColors(const Analysis& analysis, const ObjectDisplay& display,
                                const std::function<render::Rgb(int kernel)>& color_of);

/// Per display triangle: its kernel's colour, grey in no kernel, pale where TR does not reach
/// (as 05-kernel-regions colours the object).
render::Colors kernelRegionColors(const Analysis& analysis, const ObjectDisplay& display);

/// The names of the first twelve kernels, each at a node near the middle of its region.
std::vector<SurfaceLabel> kernelRegionLabels(const Analysis& analysis);

/// Legend entries for the first twelve kernels (largest first, as the kernel ids are ordered)
/// with their amplitudes, the rest summed up in one entry.
std::vector<LegendEntry> kernelLegend(const Analysis& analysis);

}  // namespace dk
