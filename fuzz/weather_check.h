#pragma once
// Invariants of a successfully parsed weather file: the harness aborts on a violation,
// tests/mesh/fuzz_regressions_test.cpp expects none.
#include "skyleaf/weather/epw_reader.h"

#include <cmath>
#include <string>

namespace skyleaf::fuzz {

/// The first inconsistency of an accepted weather series, "" if none.
inline std::string weather_inconsistency(const WeatherSeries& w) {
  if (w.steps.empty() && w.repairs.skipped_missing == 0) return "accepted with no steps and nothing skipped";
  if (!(std::abs(w.site.latitude_deg) <= 90.0) || !(std::abs(w.site.longitude_deg) <= 180.0))
    return "site out of range";
  for (const WeatherStep& s : w.steps) {
    const double length = s.end.unix_seconds - s.start.unix_seconds;
    if (!std::isfinite(s.start.unix_seconds) || !(length > 0.0)) return "step of no length at line " + std::to_string(s.line);
    for (double v : {s.ghi_w_m2, s.dni_w_m2, s.dhi_w_m2})
      if (!std::isfinite(v) || v < 0.0 || v > kMaxIrradianceWm2) return "irradiance out of range at line " + std::to_string(s.line);
    if (s.dhi_w_m2 > s.ghi_w_m2) return "DHI above GHI at line " + std::to_string(s.line);
    if (s.dry_bulb_c && !std::isfinite(*s.dry_bulb_c)) return "non-finite temperature";
    if (s.pressure_mbar && !std::isfinite(*s.pressure_mbar)) return "non-finite pressure";
  }
  return "";
}

}  // namespace skyleaf::fuzz
