#include "core/model/mws_model.h"

#include <algorithm>
#include <chrono>
#include <string>

#include "core/model/chart/area_equalization.h"
#include "core/model/chart/spherical_fit.h"
#include "core/model/chart/spherical_parameterization.h"
#include "core/model/cone_curvature.h"
#include "core/model/node_normals.h"
#include "core/util/errors.h"

namespace dk {

namespace {
double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}
}  // namespace

void validate(const MwsOptions& o) {
  if (o.level < 2 || o.level > 6)
    throw UsageError("--level must be in 2..6 (320 to 81920 nodes), got " +
                     std::to_string(o.level));
  if (o.max_cone_order < 3 || o.max_cone_order > 20)
    throw UsageError("cone curvature order must be in 3..20, got " +
                     std::to_string(o.max_cone_order));
  const ImplosionOptions& i = o.implosion;
  if (!(i.start_radius >= 1.0 && i.start_radius <= 10.0))
    throw UsageError("implosion start radius must be in [1, 10]");
  if (i.coarse_iterations < 1 || i.coarse_iterations > 100000 || i.level_iterations < 0 ||
      i.level_iterations > 100000 || i.surface_iterations < 0 || i.surface_iterations > 100000)
    throw UsageError("implosion iteration counts must be in 0..100000 (coarse >= 1)");
  for (double w : {i.step_cap, i.external_weight, i.tangential_weight, i.normal_weight})
    if (!(w >= 0.0 && w <= 1.0)) throw UsageError("implosion weights must be in [0, 1]");
  if (!(i.bridge_distance > 0.0 && i.bridge_distance < 100.0))
    throw UsageError("bridge distance must be in (0, 100)");
  if (!(i.on_surface_distance >= 0.0 && i.on_surface_distance <= i.bridge_distance))
    throw UsageError("on-surface distance must be in [0, bridge distance]");
  if (!(i.bridge_cosine >= -1.0 && i.bridge_cosine <= 1.0))
    throw UsageError("bridge cosine must be in [-1, 1]");
}

MwsModel buildMwsModel(const SurfaceQuery& surface_unit, const MwsOptions& options, bool genus_zero,
                       MwsTimings* timings) {
  validate(options);
  MwsTimings t;
  MwsModel m;
  auto start = std::chrono::steady_clock::now();
  std::vector<TessellatedSphere> hierarchy = buildTessellatedSphereHierarchy(options.level);
  m.fit = implode(hierarchy, surface_unit, options.implosion);
  m.fit_method = "shrink-wrap";
  m.fit_candidates.push_back({m.fit_method, m.fit.quality});
  if (options.spherical_fallback && genus_zero &&
      (m.fit.quality.folded_nodes > 0 || m.fit.quality.bridging_nodes > 0)) {
    SphericalParameterization map = parameterizeOnSphere(surface_unit.mesh());
    if (map.valid) {
      auto tryFit = [&](const SphereChart& chart, const SphericalFitOptions& fit_options,
                        const char* method) {
        ImplosionResult other = fitThroughSphere(hierarchy, surface_unit, chart, fit_options);
        m.fit_candidates.push_back({method, other.quality});
        if (betterFit(other.quality, m.fit.quality)) {
          m.fit = std::move(other);
          m.fit_method = method;
        }
      };
      // The conformal chart keeps the fit's triangles well shaped; the area-corrected one
      // gives thin protrusions their share of the nodes. Neither wins on every object.
      tryFit(SphereChart(surface_unit.mesh(), map.sphere_positions), options.spherical_fit,
             "spherical-parameterization");
      m.chart_correction =
          equalizeSphereAreas(surface_unit.mesh(), map.sphere_positions, options.area_equalization);
      const SphereChart corrected(surface_unit.mesh(), map.sphere_positions);
      tryFit(corrected, options.spherical_fit, "area-corrected-spherical-parameterization");
      // Where the lattice wraps a thin limb, Lloyd steps on the fine levels shear its cells
      // until their normals fold (the dino's legs from L = 4); the coarse levels' triangles,
      // only split 1-to-4 from there on, keep their shapes.
      SphericalFitOptions coarse_lloyd = options.spherical_fit;
      coarse_lloyd.level_iterations = 0;
      if (options.level > coarse_lloyd.coarse_level && options.spherical_fit.level_iterations > 0)
        tryFit(corrected, coarse_lloyd, "area-corrected-spherical-parameterization-coarse-lloyd");
    }
  }
  m.sphere = std::move(hierarchy.back());
  m.normals = nodeNormals(m.sphere.neighbors, m.positions());
  t.implosion_ms = msSince(start);

  start = std::chrono::steady_clock::now();
  m.wave_fronts = WaveFronts(m.sphere.neighbors, options.max_cone_order);
  t.wave_fronts_ms = msSince(start);

  start = std::chrono::steady_clock::now();
  m.cone_curvature = coneCurvature(m.wave_fronts, m.positions(), m.normals, options.max_cone_order);
  t.cone_curvature_ms = msSince(start);
  if (timings) *timings = t;
  return m;
}

}  // namespace dk
