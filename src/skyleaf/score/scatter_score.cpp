#include "skyleaf/score/scatter_score.h"

#include "skyleaf/core/error.h"
#include "skyleaf/scatter/scatter_rays.h"

#include <cmath>
#include <optional>

namespace skyleaf {

void check_scatter_knobs(const ScatterSettings& s) {
  if (s.rays_per_face < 1)
    throw InputError("--scatter-rays " + std::to_string(s.rays_per_face) + ": give at least 1 ray per face");
  if (s.max_bounces < 0) throw InputError("--bounces " + std::to_string(s.max_bounces) + ": give 0 or more");
  if (!(s.tolerance > 0.0 && s.tolerance < 1.0))
    throw InputError("--scatter-tol " + std::to_string(s.tolerance) + " is outside (0, 1)");
}

void check_scatter_settings(const ScatterSettings& s, bool refine, const SkySource& sky, bool ground_sky_light_mode) {
  check_scatter_knobs(s);
  if (refine)
    throw InputError("--optics does not go with --refine yet: the refined sky traces the receivers only, and the "
                     "scattering needs the direct light of every triangle");
  if (sky.relative)
    throw InputError("--optics needs a sky in watts, not a relative one (Lz = 1): the absorbed power and PAR in "
                     "umol s-1 would mean nothing");
  if (ground_sky_light_mode)
    throw InputError("--optics with --ground-plane does not go with --ground RULE: the sky's ground light and the "
                     "transport's ground would count the ground's reflection twice; leave --ground out (the plane's "
                     "Lambertian ground)");
}

ScatterScore score_scatter(const Mesh& mesh, const SceneLayout* layout, const EmbreeScene& scene,
                           const FluxResult& flux, const GroundMap* ground, const ScatterSettings& settings) {
  ScatterScore out;
  out.optics = settings.optics;
  out.resolved = resolve_optics(settings.optics, mesh, layout);
  std::optional<GroundGrid> grid;
  if (ground) grid = ground->grid;
  out.ground_grid = grid.has_value();
  const std::vector<uint8_t> emitting = emitting_nodes(mesh, out.resolved.bands, grid);
  ScatterRayOptions ray_options;
  ray_options.rays_per_face = settings.rays_per_face;
  ray_options.ground = grid;
  const ScatterRays rays = trace_scatter_rays(mesh, emitting, scene, ray_options);
  out.rays = rays.rays;
  out.trace_seconds = rays.trace_seconds;
  ScatterOptions options;
  options.tolerance = settings.tolerance;
  options.max_bounces = settings.max_bounces;
  for (std::size_t b = 0; b < out.resolved.bands.size(); ++b) {
    const double share = settings.optics.bands[b].share;
    const DirectLight direct = direct_light(flux, share, ground);
    out.shares.push_back(share);
    out.bands.push_back(scatter_band(mesh, rays, out.resolved.bands[b], direct, options));
  }
  return out;
}

}  // namespace skyleaf
