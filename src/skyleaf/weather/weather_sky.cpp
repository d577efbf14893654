#include "skyleaf/weather/weather_sky.h"

#include "skyleaf/core/error.h"
#include "skyleaf/sky/hemisphere.h"
#include "skyleaf/sky/sky_timeline.h"

#include <cmath>

namespace skyleaf {

namespace {

// The apparent zenith angle, as the sky's time line computes it, for the step's site
// and (where the file has them) its air temperature and pressure.
SolarPosition sun_of(const WeatherSeries& w, const WeatherStep& s, UtcTime t) {
  Atmosphere a;
  if (s.pressure_mbar) a.pressure_mbar = *s.pressure_mbar;
  if (s.dry_bulb_c) a.temperature_c = *s.dry_bulb_c;
  return solar_position(w.site, t, a);
}

bool up(const SolarPosition& p) { return p.zenith_rad < kHalfPi; }

// The instant in [a, b] where the sun crosses the horizon (up at one end only), to a
// second: SPA is smooth and monotonic over an hour near sunrise and sunset.
UtcTime horizon_crossing(const WeatherSeries& w, const WeatherStep& s, UtcTime a, UtcTime b) {
  const bool up_at_a = up(sun_of(w, s, a));
  for (int i = 0; i < 40 && b.unix_seconds - a.unix_seconds > 1.0; ++i) {
    const UtcTime m{0.5 * (a.unix_seconds + b.unix_seconds)};
    (up(sun_of(w, s, m)) == up_at_a ? a : b) = m;
  }
  return UtcTime{0.5 * (a.unix_seconds + b.unix_seconds)};
}

// The step's diffuse sky: the model at the sun's place (an instant, so the Perez
// brightness sees the day's extraterrestrial irradiance), or, when the sun stays below
// the horizon all step, an isotropic sky, the one shape that needs no sun.
SkyRadiance step_radiance(const WeatherSeries& w, const WeatherStep& s, const StepSky& out, const SkyModel& model,
                          std::optional<PerezSky>& perez) {
  SkyConditions c;
  c.site = w.site;
  if (s.pressure_mbar) c.atmosphere.pressure_mbar = *s.pressure_mbar;
  if (s.dry_bulb_c) c.atmosphere.temperature_c = *s.dry_bulb_c;
  c.dhi_w_m2 = s.dhi_w_m2;
  c.dni_w_m2 = out.sun_excitance_w_m2;
  if (out.sun_state == StepSun::kBelow) {
    c.model = parse_sky_model("uniform");
    c.timing = SunTiming::kFixed;
  } else {
    c.model = model;
    c.timing = SunTiming::kInstant;
    c.at = out.sun_at;
  }
  const std::vector<SkyInstant> instants = sky_timeline(c);
  perez = instants[0].perez;
  return averaged_radiance(c.model, instants);
}

}  // namespace

const char* step_sun_name(StepSun s) {
  switch (s) {
    case StepSun::kUp: return "up";
    case StepSun::kMoved: return "moved";
    case StepSun::kBelow: return "below";
    case StepSun::kDark: return "dark";
  }
  return "?";
}

SkyBasis sky_basis(int faces) {
  if (!is_valid_light_count(faces))
    throw InputError("--lights " + std::to_string(faces) + " is not a light count (4^k, 4 … 65536)");
  const SkyModel uniform = parse_sky_model("uniform");
  const SkyRadiance r(uniform, {SunTerm{Vec3{0.0, 0.0, 1.0}, 1.0}});
  const std::vector<Light> lights = sky_face_lights(r, faces, ExcitanceRule::kMoment);
  SKYLEAF_CHECK_MSG(static_cast<int>(lights.size()) == faces, "a uniform sky left a face dark");
  SkyBasis b;
  b.faces = faces;
  for (const Light& l : lights) {
    SKYLEAF_CHECK(l.id == static_cast<int>(b.directions.size()));
    b.directions.push_back(l.direction);
    b.solid_angles_sr.push_back(l.solid_angle_sr);
    b.uniform_moment.push_back(l.excitance * l.direction);
  }
  return b;
}

StepSky weather_step_sky(const WeatherSeries& w, std::size_t i, const SkyBasis& basis, const WeatherSkyOptions& o) {
  SKYLEAF_CHECK(i < w.steps.size());
  if (o.model.kind == SkyKind::kPerez || o.model.kind == SkyKind::kUniform || o.model.kind == SkyKind::kCie ||
      o.model.kind == SkyKind::kPaperClear || o.model.kind == SkyKind::kPaperOvercast) {
  } else {
    throw InputError("weather skies take --model perez, uniform, overcast, clear or cie:N");
  }
  const WeatherStep& s = w.steps[i];
  StepSky out;
  out.step = i;
  out.sun_at = s.sun_at();
  if (s.ghi_w_m2 <= 0.0 && s.dni_w_m2 <= 0.0 && s.dhi_w_m2 <= 0.0) return out;

  SolarPosition pos = sun_of(w, s, out.sun_at);
  out.sun_state = StepSun::kUp;
  if (!up(pos)) {
    const bool up_start = up(sun_of(w, s, s.start)), up_end = up(sun_of(w, s, s.end));
    if (up_start || up_end) {
      // Sunrise or sunset inside the step: the light measured came while the sun was up.
      const UtcTime cross = horizon_crossing(w, s, s.start, s.end);
      out.sun_at = up_start ? UtcTime{0.5 * (s.start.unix_seconds + cross.unix_seconds)}
                            : UtcTime{0.5 * (cross.unix_seconds + s.end.unix_seconds)};
      pos = sun_of(w, s, out.sun_at);
      out.sun_state = StepSun::kMoved;
    } else {
      out.sun_state = StepSun::kBelow;
    }
  }
  out.sun_zenith_rad = pos.zenith_rad;
  out.sun_azimuth_rad = pos.azimuth_rad;
  out.sun = direction_from_zenith_azimuth(pos.zenith_rad, pos.azimuth_rad);
  if (out.sun_state == StepSun::kBelow || !(out.sun.z > 0.0)) {
    out.beam_dropped_w_m2 = s.dni_w_m2;
  } else {
    out.sun_excitance_w_m2 = s.dni_w_m2;
  }
  const double direct_horizontal = out.sun_excitance_w_m2 * std::max(0.0, out.sun.z);
  out.ground_excitance_w_m2 = o.albedo * (s.dhi_w_m2 + direct_horizontal);
  if (s.dhi_w_m2 <= 0.0) return out;

  if (out.sun_state == StepSun::kBelow || o.model.kind == SkyKind::kUniform) {
    // Isotropic: the basis' own shape, scaled (the same numbers as integrating again).
    out.face_moment_w_m2 = basis.uniform_moment;
  } else {
    out.face_moment_w_m2.assign(static_cast<std::size_t>(basis.faces), Vec3{0.0});
    std::optional<PerezSky> perez;
    const SkyRadiance radiance = step_radiance(w, s, out, o.model, perez);
    out.perez = perez;
    for (const Light& l : sky_face_lights(radiance, basis.faces, ExcitanceRule::kMoment, o.quadrature_sub_levels))
      out.face_moment_w_m2[static_cast<std::size_t>(l.id)] = l.excitance * l.direction;
  }
  double horizontal = 0.0;
  for (const Vec3& m : out.face_moment_w_m2) horizontal += m.z;
  SKYLEAF_CHECK_MSG(horizontal > 0.0 && std::isfinite(horizontal), "step " << i << ": horizontal " << horizontal);
  out.horizontal_error = (horizontal - s.dhi_w_m2) / s.dhi_w_m2;
  const double scale = s.dhi_w_m2 / horizontal;
  for (Vec3& m : out.face_moment_w_m2) m *= scale;
  return out;
}

std::vector<Light> step_lights(const StepSky& sky, const SkyBasis& basis) {
  std::vector<Light> out;
  for (std::size_t k = 0; k < sky.face_moment_w_m2.size(); ++k) {
    const double e = glm::length(sky.face_moment_w_m2[k]);
    if (!(e > 0.0)) continue;
    Light l;
    l.id = static_cast<int>(k);
    l.kind = LightKind::kSky;
    l.direction = sky.face_moment_w_m2[k] / e;
    l.excitance = e;
    l.solid_angle_sr = basis.solid_angles_sr[k];
    out.push_back(l);
  }
  if (sky.sun_excitance_w_m2 > 0.0) {
    Light l;
    l.id = basis.faces;
    l.kind = LightKind::kSun;
    l.direction = sky.sun;
    l.excitance = sky.sun_excitance_w_m2;
    l.solid_angle_sr = kSunDiskSolidAngleSr;
    out.push_back(l);
  }
  if (sky.ground_excitance_w_m2 > 0.0) {
    Light l;
    l.id = basis.faces + 1;
    l.kind = LightKind::kGround;
    l.direction = Vec3{0.0, 0.0, -1.0};
    l.excitance = sky.ground_excitance_w_m2;
    l.solid_angle_sr = kTwoPi;
    out.push_back(l);
  }
  return out;
}

}  // namespace skyleaf
