#include "skyleaf/weather/weather_sky.h"

#include "skyleaf/core/error.h"
#include "skyleaf/sky/clear_sky.h"
#include "skyleaf/sky/face_quadrature.h"
#include "skyleaf/sky/hemisphere.h"
#include "skyleaf/sky/hemisphere_integral.h"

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

[[noreturn]] void refuse_paper_ground() {
  throw InputError("--ground paper (eq. 9) sums the lights of one sky and does not go with --weather: use "
                   "hemisphere (the default), physical or none");
}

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

// The step's radiance, up to a scale: the model for the sun's place, a Perez model
// with the step's own coefficients (the day's extraterrestrial irradiance in Δ).
SkyModel step_model(const WeatherStep& s, const StepSky& out, const SkyModel& model, std::optional<PerezSky>& perez) {
  SkyModel m = model;
  if (m.kind == SkyKind::kPerez) {
    perez = perez_sky(s.dhi_w_m2, out.sun_excitance_w_m2, out.sun_zenith_rad,
                      extraterrestrial_irradiance_w_m2(day_of_year(out.sun_at)));
    m.perez = *perez;
  }
  return m;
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

int step_quadrature_sub_levels(int faces, int requested) {
  return requested >= 0 ? requested : std::max(0, moment_sub_levels(faces) - 2);
}

SkyBasis sky_basis(int faces, int quadrature_sub_levels) {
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
  b.nodes = face_nodes(faces, step_quadrature_sub_levels(faces, quadrature_sub_levels));
  return b;
}

StepSky weather_step_sky(const WeatherSeries& w, std::size_t i, const SkyBasis& basis, const WeatherSkyOptions& o) {
  SKYLEAF_CHECK(i < w.steps.size());
  if (o.model.kind == SkyKind::kPerez || o.model.kind == SkyKind::kUniform || o.model.kind == SkyKind::kCie ||
      o.model.kind == SkyKind::kPaperClear || o.model.kind == SkyKind::kPaperOvercast) {
  } else {
    throw InputError("weather skies take --model perez, uniform, overcast, clear or cie:N");
  }
  if (o.ground == GroundRule::kPaper) refuse_paper_ground();
  const WeatherStep& s = w.steps[i];
  StepSky out;
  out.step = i;
  out.ground = o.ground;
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
  if (o.ground != GroundRule::kNone) out.ground_excitance_w_m2 = o.albedo * (s.dhi_w_m2 + direct_horizontal);
  if (s.dhi_w_m2 <= 0.0) return out;

  SKYLEAF_CHECK_MSG(basis.nodes.sub_levels == step_quadrature_sub_levels(basis.faces, o.quadrature_sub_levels),
                    "the sky basis was made for other quadrature levels than the step skies ask for");
  double horizontal = 0.0;
  if (out.sun_state != StepSun::kBelow && o.model.kind != SkyKind::kUniform) {
    const bool check = o.check_every > 0 && i % o.check_every == 0;
    const SkyModel model = step_model(s, out, o.model, out.perez);
    // The faces' few nodes need a few of the indicatrix table's entries; the check's
    // many points, all of them.
    const SkyRadiance radiance(model, {SkyRadiance::term(model, out.sun, 1.0)},
                               check ? SharpTable::kFilled : SharpTable::kOnDemand);
    // The basis' fixed nodes: the moment rule of sky_face_lights, without rebuilding
    // the subdivision for every step.
    face_moments(basis.nodes, radiance, out.face_moment_w_m2);
    for (const Vec3& m : out.face_moment_w_m2) horizontal += m.z;
    if (check) {
      // Each ring of the reference rule shares one cos θ: its gradation (an exp) is
      // taken once per ring, the same number radiance() would take at every node.
      double ring_z = -1.0, ring_gradation = 0.0;
      const auto with_ring_gradation = [&](const Vec3& d) {
        if (d.z < 0.0) return 0.0;
        if (d.z != ring_z) {
          ring_z = d.z;
          ring_gradation = model.gradation(d.z);
        }
        return radiance.radiance_with_gradation(d, ring_gradation);
      };
      const double exact = horizontal_integral(with_ring_gradation, out.sun);
      out.horizontal_error = exact > 0.0 ? (horizontal - exact) / exact : 0.0;
      out.checked = true;
    }
    if (!(horizontal > 0.0) && out.perez) {
      // The fit is dark everywhere (dim skies at low Δ): uniform, as gendaymtx does.
      out.perez->a = out.perez->b = out.perez->c = out.perez->d = out.perez->e = 0.0;
      out.perez->uniform_fallback = true;
      horizontal = 0.0;
    }
  }
  if (!(horizontal > 0.0)) {
    // Isotropic: the basis' own shape, scaled (the same numbers as integrating again).
    out.face_moment_w_m2 = basis.uniform_moment;
    horizontal = 0.0;
    for (const Vec3& m : out.face_moment_w_m2) horizontal += m.z;
  }
  SKYLEAF_CHECK_MSG(horizontal > 0.0 && std::isfinite(horizontal), "step " << i << ": horizontal " << horizontal);
  const double scale = s.dhi_w_m2 / horizontal;
  for (Vec3& m : out.face_moment_w_m2) m *= scale;
  return out;
}

std::vector<Vec3> ground_directions(const SkyBasis& basis, GroundRule ground) {
  switch (ground) {
    case GroundRule::kHemisphere: {
      std::vector<Vec3> out;
      for (const Vec3& d : basis.directions) out.push_back(Vec3{d.x, d.y, -d.z});
      return out;
    }
    case GroundRule::kPhysical: return {Vec3{0.0, 0.0, -1.0}};
    case GroundRule::kNone: return {};
    case GroundRule::kPaper: break;
  }
  refuse_paper_ground();
}

std::vector<Vec3> unit_ground_moments(const SkyBasis& basis, GroundRule ground) {
  if (ground != GroundRule::kHemisphere) return ground_directions(basis, ground);
  double down = 0.0;
  for (const Vec3& m : basis.uniform_moment) down += m.z;
  std::vector<Vec3> out;
  for (const Vec3& m : basis.uniform_moment) out.push_back(Vec3{m.x, m.y, -m.z} / down);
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
    const std::vector<Vec3> moments = unit_ground_moments(basis, sky.ground);
    for (std::size_t k = 0; k < moments.size(); ++k) {
      Light l;
      l.id = basis.faces + 1 + static_cast<int>(k);
      l.kind = LightKind::kGround;
      l.excitance = sky.ground_excitance_w_m2 * glm::length(moments[k]);
      l.direction = moments[k] / glm::length(moments[k]);
      l.solid_angle_sr = sky.ground == GroundRule::kHemisphere ? basis.solid_angles_sr[k] : kTwoPi;
      out.push_back(l);
    }
  }
  return out;
}

}  // namespace skyleaf
