#include "skyleaf/score/score_settings.h"

#include "skyleaf/core/error.h"
#include "skyleaf/trace/penumbra_flux.h"
#include "skyleaf/trace/periodic_tile.h"
#include "skyleaf/trace/triangle_samples.h"

#include <cmath>
#include <filesystem>
#include <utility>

namespace skyleaf {

std::optional<ScatterSettings> resolve_scatter_request(const ScatterRequest& r) {
  if (!r.optics) {
    const std::pair<const char*, bool> knobs[] = {
        {"--bounces", r.bounces.has_value()}, {"--scatter-tol", r.tolerance.has_value()}, {"--scatter-rays", r.rays.has_value()}};
    for (const auto& [flag, given] : knobs)
      if (given) throw InputError(std::string(flag) + " sets the scattering: it needs --optics FILE");
    return std::nullopt;
  }
  if (!std::filesystem::is_regular_file(*r.optics)) throw InputError("--optics: file '" + *r.optics + "' does not exist");
  ScatterSettings s;
  s.optics = read_optics_file(*r.optics);
  if (r.bounces) s.max_bounces = *r.bounces;
  if (r.tolerance) s.tolerance = *r.tolerance;
  if (r.rays) s.rays_per_face = *r.rays;
  return s;
}

ScoreOptions resolve_score_settings(const ScoreSettings& f) {
  ScoreOptions o;
  if (f.up != "z" && f.up != "y") throw InputError("--up '" + f.up + "' must be z or y");
  o.load.up = f.up == "z" ? MeshLoadOptions::Up::kZ : MeshLoadOptions::Up::kY;
  o.load.unit_to_m = parse_unit(f.unit);
  if (!std::isfinite(f.north_deg)) throw InputError("--north-deg must be a number");
  o.load.north_deg = f.north_deg;
  if (!is_valid_sample_count(f.samples))
    throw InputError("--samples " + std::to_string(f.samples) +
                     " is not a square number in [1, 1024] (1, 4, 9, 16, 25, …): samples stratify the triangle in k² parts");
  o.flux.samples = f.samples;
  if (f.penumbra) {
    if (f.samples != 1) throw InputError("--penumbra MAX chooses the sample points itself: it does not go with --samples");
    if (!is_valid_penumbra_max(*f.penumbra))
      throw InputError("--penumbra " + std::to_string(*f.penumbra) +
                       " is not a square number in [4, 1024] (4, 9, 16, 25, …): the most points a shadow edge gets");
    o.flux.penumbra_max = *f.penumbra;
  }
  if (f.sides != "two" && f.sides != "front") throw InputError("--sides '" + f.sides + "' must be two or front");
  o.flux.sides = f.sides == "two" ? Sides::kTwo : Sides::kFront;
  o.receivers = f.receivers;
  if (f.refine) {
    if (f.penumbra) throw InputError("--penumbra does not go with --refine yet: the refined sky samples at --samples");
    if (!(std::isfinite(*f.refine) && *f.refine >= 0.0 && *f.refine <= 1.0))
      throw InputError("--refine " + std::to_string(*f.refine) + " must be a relative tolerance in [0, 1], e.g. 0.01");
    o.refine = RefineOptions{};
    o.refine->tolerance = *f.refine;
  }
  if (f.plot && !f.periodic) throw InputError("--plot X,Y sizes the tile of --periodic: give --periodic too");
  if (f.periodic) {
    o.periodic = PeriodicOptions{};
    if (f.plot) o.periodic->plot = parse_plot_size(*f.plot);
  }
  return o;
}

}  // namespace skyleaf
