#include "core/model/model_fit.h"

#include <utility>

#include "core/model/chart/area_equalization.h"
#include "core/model/chart/sphere_chart.h"
#include "core/model/chart/spherical_fit.h"
#include "core/model/chart/spherical_parameterization.h"

namespace dk {

namespace {

// Fits through the spherical parameterisation of S, twice through its area-corrected chart,
// and keeps whichever of those and the shrink-wrap already in `m` is best (betterFit).
void fitThroughCharts(const std::vector<TessellatedSphere>& levels,
                      const SurfaceQuery& surface_unit, const MwsOptions& options, MwsModel& m) {
  SphericalParameterization map = parameterizeOnSphere(surface_unit.mesh());
  if (!map.valid) return;
  auto tryFit = [&](const SphereChart& chart, const SphericalFitOptions& fit_options,
                    const char* method) {
    ImplosionResult other = fitThroughSphere(levels, surface_unit, chart, fit_options);
    m.fit_candidates.push_back({method, other.quality});
    if (betterFit(other.quality, m.fit.quality)) {
      m.fit = std::move(other);
      m.fit_method = method;
    }
  };
  // The conformal chart keeps the fit's triangles well shaped; the area-corrected one gives
  // thin protrusions their share of the nodes. Neither wins on every object.
  tryFit(SphereChart(surface_unit.mesh(), map.sphere_positions), options.spherical_fit,
         "spherical-parameterization");
  m.chart_correction =
      equalizeSphereAreas(surface_unit.mesh(), map.sphere_positions, options.area_equalization);
  const SphereChart corrected(surface_unit.mesh(), map.sphere_positions);
  tryFit(corrected, options.spherical_fit, "area-corrected-spherical-parameterization");
  // Where the lattice wraps a thin limb, Lloyd steps on the fine levels shear its cells until
  // their normals fold (the dino's legs from L = 4); the coarse levels' triangles, only split
  // 1-to-4 from there on, keep their shapes.
  SphericalFitOptions coarse_lloyd = options.spherical_fit;
  coarse_lloyd.level_iterations = 0;
  if (options.level > coarse_lloyd.coarse_level && options.spherical_fit.level_iterations > 0)
    tryFit(corrected, coarse_lloyd, "area-corrected-spherical-parameterization-coarse-lloyd");
}

}  // namespace

MwsModel fitModel(std::vector<TessellatedSphere> levels, const SurfaceQuery& surface_unit,
                  const MeshTopology& topology, const MwsOptions& options) {
  MwsModel m;
  m.fit = implode(levels, surface_unit, options.implosion);
  m.fit_method = "shrink-wrap";
  m.fit_candidates.push_back({m.fit_method, m.fit.quality});
  const bool flawed = m.fit.quality.folded_nodes > 0 || m.fit.quality.bridging_nodes > 0;
  if (options.spherical_fallback && topology.closedGenusZero() && flawed)
    fitThroughCharts(levels, surface_unit, options, m);
  m.sphere = std::move(levels.back());
  return m;
}

}  // namespace dk
