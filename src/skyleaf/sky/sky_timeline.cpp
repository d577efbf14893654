#include "skyleaf/sky/sky_timeline.h"

#include "skyleaf/core/error.h"
#include "skyleaf/sky/hemisphere_integral.h"

#include <tbb/parallel_for.h>

#include <cmath>

namespace skyleaf {
namespace {

double pressure_pa(const SkyConditions& c) {
  const double mbar = c.atmosphere.pressure_mbar > 0.0 ? c.atmosphere.pressure_mbar
                                                       : pressure_from_elevation_mbar(c.site.elevation_m);
  return 100.0 * mbar;
}

// ∫ φ(θ) cos θ dω of a model whose radiance ignores the sun. It is the same for every
// instant, so a timeline integrates it once: a 100 000-step span used to repeat the
// same ~70 k-node quadrature at every step, about 25 s of CPU for the uniform sky
// (found by tests/stability_sky_test.cpp). Models with an indicatrix still integrate
// per instant: their integral depends on the sun's zenith.
double sun_free_horizontal(const SkyModel& model) {
  if (model.depends_on_sun()) return 0.0;
  return horizontal_integral([&](const Vec3& d) { return model.gradation(d.z); }, Vec3{0.0, 0.0, 1.0});
}

// Fills irradiances and the radiance scale of an instant whose sun is known;
// `sun_free` is sun_free_horizontal(c.model).
// ∫ (L/Lz) cos θ dω of `model` for the sun `sun`.
double relative_horizontal(const SkyModel& model, const Vec3& sun, double sun_free) {
  // The model's normalisation f(z0)·φ(0) is constant over the sky: divide once.
  const double zenith = model.zenith_normalisation(sun);
  if (!model.depends_on_sun()) return sun_free / zenith;
  return horizontal_integral(
             [&](const Vec3& d) {
               const double cg = std::clamp(glm::dot(d, sun), -1.0, 1.0);
               return model.indicatrix(std::acos(cg), cg) * model.gradation(d.z);
             },
             sun) /
         zenith;
}

void light_instant(const SkyConditions& c, SkyInstant& s, double dni_extra_w_m2, bool always_lit, double sun_free) {
  const bool day = s.sun_zenith_rad < kHalfPi;
  if (c.relative) {
    if (!day && !always_lit) return;
    s.radiance_scale = 1.0;
  } else {
    if (c.dhi_w_m2 || c.dni_w_m2) {
      s.dhi_w_m2 = c.dhi_w_m2.value_or(0.0);
      s.dni_w_m2 = c.dni_w_m2.value_or(0.0);
      if (s.dni_w_m2 > 0.0 && !day)
        throw InputError("--dni " + std::to_string(s.dni_w_m2) + " W/m2 given with the sun below the horizon (zenith " +
                         std::to_string(rad_to_deg(s.sun_zenith_rad)) + " degrees)");
    } else {
      const ClearSkyIrradiance irr = bird_clear_sky(s.sun_zenith_rad, pressure_pa(c), dni_extra_w_m2, c.clear_sky);
      s.dhi_w_m2 = irr.dhi_w_m2;
      s.dni_w_m2 = irr.dni_w_m2;
    }
    if (s.dhi_w_m2 <= 0.0) return;
  }
  if (c.model.kind == SkyKind::kPerez) s.perez = perez_sky(s.dhi_w_m2, s.dni_w_m2, s.sun_zenith_rad, dni_extra_w_m2);
  s.relative_horizontal = relative_horizontal(instant_model(c.model, s), s.sun, sun_free);
  if (s.perez && !(s.relative_horizontal > 0.0)) {
    s.perez->a = s.perez->b = s.perez->c = s.perez->d = s.perez->e = 0.0;
    s.perez->uniform_fallback = true;
    s.relative_horizontal = relative_horizontal(instant_model(c.model, s), s.sun, sun_free);
  }
  SKYLEAF_CHECK_MSG(s.relative_horizontal > 0.0 && std::isfinite(s.relative_horizontal),
                    "relative horizontal integral " << s.relative_horizontal);
  s.radiance_scale = c.relative ? 1.0 : s.dhi_w_m2 / s.relative_horizontal;
}

void place_sun(const SkyConditions& c, SkyInstant& s) {
  const SolarPosition pos = solar_position(c.site, s.time, c.atmosphere);
  s.sun_zenith_rad = pos.zenith_rad;
  s.sun_azimuth_rad = pos.azimuth_rad;
  s.sun = direction_from_zenith_azimuth(pos.zenith_rad, pos.azimuth_rad);
}

}  // namespace

std::vector<SkyInstant> sky_timeline(const SkyConditions& c) {
  validate(c);
  std::vector<SkyInstant> out;
  const double sun_free = sun_free_horizontal(c.model);
  switch (c.timing) {
    case SunTiming::kFixed: {
      SkyInstant s;
      s.sun_zenith_rad = c.sun_zenith_rad;
      s.sun_azimuth_rad = std::fmod(std::fmod(c.sun_azimuth_rad, kTwoPi) + kTwoPi, kTwoPi);
      s.sun = direction_from_zenith_azimuth(s.sun_zenith_rad, s.sun_azimuth_rad);
      light_instant(c, s, 1367.0, /*always_lit=*/true, sun_free);  // no date: the mean solar constant
      out.push_back(s);
      break;
    }
    case SunTiming::kInstant: {
      SkyInstant s;
      s.has_time = true;
      s.time = c.at;
      place_sun(c, s);
      light_instant(c, s, extraterrestrial_irradiance_w_m2(day_of_year(c.at)), false, sun_free);
      out.push_back(s);
      break;
    }
    case SunTiming::kSpan: {
      out.resize(static_cast<std::size_t>(c.steps));
      const double dt = (c.to.unix_seconds - c.from.unix_seconds) / c.steps;
      const double offset = c.time_rule == TimeRule::kMidpoint ? 0.5 : 0.0;
      tbb::parallel_for(0, c.steps, [&](int i) {
        SkyInstant& s = out[static_cast<std::size_t>(i)];
        s.has_time = true;
        s.time.unix_seconds = c.from.unix_seconds + (i + offset) * dt;
        s.weight = 1.0 / c.steps;
        place_sun(c, s);
        light_instant(c, s, extraterrestrial_irradiance_w_m2(day_of_year(s.time)), false, sun_free);
      });
      break;
    }
  }
  return out;
}

SkyModel instant_model(const SkyModel& model, const SkyInstant& instant) {
  SkyModel m = model;
  if (m.kind == SkyKind::kPerez && instant.perez) m.perez = *instant.perez;
  return m;
}

SkyRadiance averaged_radiance(const SkyModel& model, const std::vector<SkyInstant>& instants) {
  // Instants share one gradation; a Perez sky's changes with each instant, so it comes
  // one instant at a time (validate(SkyConditions) refuses a Perez span).
  SkyModel shared = model;
  std::vector<SunTerm> terms;
  for (const SkyInstant& s : instants)
    if (s.radiance_scale > 0.0) {
      SKYLEAF_CHECK_MSG(model.kind != SkyKind::kPerez || terms.empty(), "a Perez sky averaged over instants");
      shared = instant_model(model, s);
      terms.push_back(SkyRadiance::term(shared, s.sun, s.weight * s.radiance_scale));
    }
  return SkyRadiance(shared, terms);
}

double exact_diffuse_horizontal(const std::vector<SkyInstant>& instants) {
  double sum = 0.0;
  for (const SkyInstant& s : instants) sum += s.weight * s.radiance_scale * s.relative_horizontal;
  return sum;
}

}  // namespace skyleaf
