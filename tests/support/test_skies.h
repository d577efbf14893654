#pragma once
// The skies the tests build, one line each: conditions for a fixed sun, an instant or a
// span at Wageningen, and make_sky with a light count and a ground rule.
#include "skyleaf/sky/sky.h"

#include <optional>
#include <string>

namespace skyleaf::test {

/// Wageningen, the site of the project's default sky (51.97° N, 5.67° E, sea level).
inline const Site kWageningen{51.97, 5.67, 0.0};

/// A fixed sun (zenith and azimuth in radians) and `model`; measured DHI/DNI when given,
/// otherwise the Bird clear-sky model with the mean solar constant.
inline SkyConditions fixed_sun(const std::string& model, double zenith_rad, double azimuth_rad,
                               std::optional<double> dhi_w_m2, std::optional<double> dni_w_m2) {
  SkyConditions c;
  c.model = parse_sky_model(model);
  c.timing = SunTiming::kFixed;
  c.sun_zenith_rad = zenith_rad;
  c.sun_azimuth_rad = azimuth_rad;
  c.dhi_w_m2 = dhi_w_m2;
  c.dni_w_m2 = dni_w_m2;
  return c;
}

/// One UTC instant (ISO 8601) at Wageningen under `model` with the Bird clear-sky sun.
inline SkyConditions wageningen_at(const std::string& model, const std::string& at) {
  SkyConditions c;
  c.model = parse_sky_model(model);
  c.site = kWageningen;
  c.timing = SunTiming::kInstant;
  c.at = parse_utc_time(at);
  return c;
}

/// The span [from, to) at Wageningen in `steps` midpoint steps, Bird clear-sky sun.
inline SkyConditions wageningen_span(const std::string& model, const std::string& from, const std::string& to,
                                     int steps) {
  SkyConditions c = wageningen_at(model, from);
  c.timing = SunTiming::kSpan;
  c.from = parse_utc_time(from);
  c.to = parse_utc_time(to);
  c.steps = steps;
  return c;
}

/// make_sky with p lights, the default excitance rule and the given ground rule.
inline Sky sky_of(const SkyConditions& conditions, int p, GroundRule ground = GroundRule::kPhysical) {
  DiscretizeOptions o;
  o.lights = p;
  o.ground = ground;
  return make_sky(conditions, o);
}

/// The paper's relative mode under a uniform sky (L = 1 everywhere above), no ground.
inline Sky uniform_relative_sky(int p) {
  SkyConditions c;
  c.model = parse_sky_model("uniform");
  c.relative = true;
  return sky_of(c, p, GroundRule::kNone);
}

}  // namespace skyleaf::test
