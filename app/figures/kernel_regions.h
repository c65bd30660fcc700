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

/// Per display triangle: `color_of(k)` of the kernel k of its nearest TR node (-1: in none),
/// uncoveredColor() where TR does not reach.
render::Colors kernelFaceColors(const Analysis& analysis, const ObjectDisplay& display,
                                const std::function<render::Rgb(int kernel)>& color_of);

/// Per display triangle: its kernel's KernelPalette colour (the neutral one for a kernel not
/// named), grey in no kernel, pale where TR does not reach (as 05-kernel-regions colours it).
render::Colors kernelRegionColors(const Analysis& analysis, const ObjectDisplay& display);

/// The outlines of the kernel regions: the display mesh's edges between two triangles of
/// different kernels (or in none), lifted a little off the surface. They are the very edges
/// where the paint changes, so the paint cannot spill past them.
std::vector<render::Segment> kernelRegionOutlines(const Analysis& analysis,
                                                  const ObjectDisplay& display);

/// The names of the named kernels (KernelPalette), each at a node near the middle of its
/// region: the best grasp's two first, so that overlap never drops them, then by amplitude.
std::vector<SurfaceLabel> kernelRegionLabels(const Analysis& analysis);

/// Legend entries for the named kernels (largest first) with their amplitudes, then one entry in
/// the neutral colour for all the others.
std::vector<LegendEntry> kernelLegend(const Analysis& analysis);

}  // namespace dk
