#include "skyleaf/weather/cumulative_sky.h"

#include "skyleaf/core/error.h"
#include "skyleaf/sky/discretize.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace skyleaf {

CumulativeSky cumulative_weather_sky(const WeatherSeries& w, const std::vector<std::size_t>& steps,
                                     const CumulativeSkyOptions& o) {
  SKYLEAF_CHECK_MSG(!steps.empty(), "a cumulative sky of no steps");
  if (!(o.sun_merge_deg >= 0.0 && o.sun_merge_deg <= 10.0))
    throw InputError("--sun-merge " + std::to_string(o.sun_merge_deg) + " degrees is outside [0, 10]");
  const SkyBasis basis = sky_basis(o.sky.faces);
  const std::vector<Vec3> ground_moments = unit_ground_moments(basis, o.sky.ground);
  CumulativeSky out;
  for (std::size_t s : steps) out.seconds += w.steps[s].end.unix_seconds - w.steps[s].start.unix_seconds;
  out.skies.resize(steps.size());
  std::vector<Vec3> face_sum(static_cast<std::size_t>(basis.faces), Vec3{0.0});
  double ground_sum = 0.0;
  std::vector<SkyInstant> suns;
  // In chunks, so that only a chunk's face moments are held; sums in run order, so the
  // result is the same for any thread count.
  constexpr std::size_t kChunk = 256;
  for (std::size_t first = 0; first < steps.size(); first += kChunk) {
    const std::size_t count = std::min(kChunk, steps.size() - first);
    tbb::parallel_for(first, first + count,
                      [&](std::size_t i) { out.skies[i] = weather_step_sky(w, steps[i], basis, o.sky); });
    for (std::size_t i = first; i < first + count; ++i) {
      StepSky& sky = out.skies[i];
      const WeatherStep& step = w.steps[steps[i]];
      const double dt = step.end.unix_seconds - step.start.unix_seconds, share = dt / out.seconds;
      if (std::abs(sky.horizontal_error) > out.worst_horizontal_error) {
        out.worst_horizontal_error = std::abs(sky.horizontal_error);
        out.worst_step = i;
      }
      for (std::size_t k = 0; k < sky.face_moment_w_m2.size(); ++k) face_sum[k] += sky.face_moment_w_m2[k] * share;
      ground_sum += sky.ground_excitance_w_m2 * share;
      SkyInstant sun;
      sun.has_time = true;
      sun.time = sky.sun_at;
      sun.weight = share;
      sun.sun = sky.sun;
      sun.dni_w_m2 = sky.sun_excitance_w_m2;
      suns.push_back(sun);
      out.ghi_w_m2 += step.ghi_w_m2 * share;
      out.dhi_w_m2 += step.dhi_w_m2 * share;
      out.direct_horizontal_w_m2 += sky.sun_excitance_w_m2 * std::max(0.0, sky.sun.z) * share;
      sky.face_moment_w_m2.clear();
      sky.face_moment_w_m2.shrink_to_fit();
    }
  }
  for (std::size_t k = 0; k < face_sum.size(); ++k) {
    const double e = glm::length(face_sum[k]);
    if (!(e > 0.0)) continue;
    Light l;
    l.id = static_cast<int>(k);
    l.kind = LightKind::kSky;
    l.direction = face_sum[k] / e;
    l.excitance = e;
    l.solid_angle_sr = basis.solid_angles_sr[k];
    out.lights.push_back(l);
  }
  const std::vector<Light> sun_lights = sun_path_lights(suns, o.sun_merge_deg, basis.faces);
  out.lights.insert(out.lights.end(), sun_lights.begin(), sun_lights.end());
  out.sun_lights = static_cast<int>(sun_lights.size());
  if (ground_sum > 0.0)
    for (std::size_t k = 0; k < ground_moments.size(); ++k) {
      Light l;
      l.id = basis.faces + out.sun_lights + static_cast<int>(k);
      l.kind = LightKind::kGround;
      l.excitance = ground_sum * glm::length(ground_moments[k]);
      l.direction = ground_moments[k] / glm::length(ground_moments[k]);
      l.solid_angle_sr = o.sky.ground == GroundRule::kHemisphere ? basis.solid_angles_sr[k] : kTwoPi;
      out.lights.push_back(l);
      ++out.ground_lights;
    }
  for (const Light& l : out.lights)
    SKYLEAF_CHECK_MSG(std::isfinite(l.excitance) && std::isfinite(l.direction.x), "light " << l.id << " is not finite");
  return out;
}

}  // namespace skyleaf
