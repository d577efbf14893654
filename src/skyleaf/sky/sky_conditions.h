#pragma once
/// What a user asks of the sky: a place, a time (a fixed sun, an instant or a span),
/// a radiance model and where the irradiance comes from.
#include "skyleaf/sky/clear_sky.h"
#include "skyleaf/sky/sky_model.h"
#include "skyleaf/sky/solar_position.h"

#include <optional>
#include <string>

namespace skyleaf {

enum class SunTiming {
  kFixed,    ///< a sun direction given by zenith and azimuth, no date
  kInstant,  ///< one UTC instant
  kSpan,     ///< [from, to) in `steps` midpoint steps
};

/// How a span is sampled: the midpoint rule (default, second order) or the paper's
/// loop, a left Riemann sum (first order), kept to reproduce its figures.
enum class TimeRule { kMidpoint, kLeft };

const char* time_rule_name(TimeRule r);
TimeRule parse_time_rule(const std::string& s);  ///< throws InputError

struct SkyConditions {
  SkyModel model;
  /// The paper's relative mode: Lz = 1, no sun disk; outputs are in units of Lz.
  bool relative = false;
  Site site;
  Atmosphere atmosphere;
  SunTiming timing = SunTiming::kFixed;
  double sun_zenith_rad = 0.0;   ///< kFixed
  double sun_azimuth_rad = 0.0;  ///< kFixed, clockwise from north
  UtcTime at;                    ///< kInstant
  UtcTime from, to;              ///< kSpan
  int steps = 100;               ///< kSpan, n ≥ 1
  TimeRule time_rule = TimeRule::kMidpoint;
  /// Measured irradiances for a fixed sun or an instant; otherwise the clear-sky model.
  std::optional<double> dhi_w_m2, dni_w_m2;
  BirdAtmosphere clear_sky;
};

/// Largest accepted number of time steps.
inline constexpr int kMaxTimeSteps = 1000000;

/// Throws InputError naming the first bad field and what was expected.
void validate(const SkyConditions& conditions);

}  // namespace skyleaf
