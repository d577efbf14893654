#include "skyleaf/sky/sky_conditions.h"

#include "skyleaf/core/error.h"

#include <cmath>
#include <sstream>

namespace skyleaf {
namespace {

void require(bool ok, const std::string& message) {
  if (!ok) throw InputError(message);
}

std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace

const char* time_rule_name(TimeRule r) { return r == TimeRule::kMidpoint ? "midpoint" : "left"; }

TimeRule parse_time_rule(const std::string& s) {
  if (s == "midpoint") return TimeRule::kMidpoint;
  if (s == "left") return TimeRule::kLeft;
  throw InputError("unknown time rule '" + s + "' (expected midpoint or left)");
}

void validate(const SkyConditions& c) {
  require(std::isfinite(c.site.latitude_deg) && std::abs(c.site.latitude_deg) <= 90.0,
          "latitude " + num(c.site.latitude_deg) + " is outside [-90, 90] degrees");
  require(std::isfinite(c.site.longitude_deg) && std::abs(c.site.longitude_deg) <= 180.0,
          "longitude " + num(c.site.longitude_deg) + " is outside [-180, 180] degrees");
  require(std::isfinite(c.site.elevation_m) && c.site.elevation_m > -500.0 && c.site.elevation_m < 9000.0,
          "elevation " + num(c.site.elevation_m) + " m is outside [-500, 9000] m");
  if (c.model.kind == SkyKind::kCie) cie_coefficients(c.model.cie_type);
  switch (c.timing) {
    case SunTiming::kFixed:
      require(std::isfinite(c.sun_zenith_rad) && c.sun_zenith_rad >= 0.0 && c.sun_zenith_rad <= kPi,
              "sun zenith " + num(rad_to_deg(c.sun_zenith_rad)) + " degrees is outside [0, 180]");
      require(std::isfinite(c.sun_azimuth_rad),
              "sun azimuth " + num(rad_to_deg(c.sun_azimuth_rad)) + " is not a number");
      break;
    case SunTiming::kInstant: break;
    case SunTiming::kSpan:
      require(c.to.unix_seconds > c.from.unix_seconds,
              "--to (" + format_utc_time(c.to) + ") must be after --from (" + format_utc_time(c.from) + ")");
      require(c.steps >= 1 && c.steps <= kMaxTimeSteps,
              "--steps " + std::to_string(c.steps) + " is outside [1, " + std::to_string(kMaxTimeSteps) + "]");
      require(!c.dhi_w_m2 && !c.dni_w_m2,
              "--dhi/--dni describe one instant; a span takes its irradiance from the clear-sky model");
      require(c.model.kind != SkyKind::kPerez,
              "--model perez makes the sky of one instant from its irradiances (--at or a fixed sun, with "
              "--dhi/--dni or the clear-sky model); a span of Perez skies needs weather, one sky per step");
      break;
  }
  for (const auto& [name, value] : {std::pair{"--dhi", c.dhi_w_m2}, std::pair{"--dni", c.dni_w_m2}})
    if (value)
      require(std::isfinite(*value) && *value >= 0.0 && *value <= 2000.0,
              std::string(name) + " " + num(*value) + " W/m2 is outside [0, 2000]");
  require(!c.relative || (!c.dhi_w_m2 && !c.dni_w_m2),
          "--relative (Lz = 1, no sun disk) takes no --dhi/--dni");
  require(!c.relative || c.model.kind != SkyKind::kPerez,
          "--relative (Lz = 1) does not apply to --model perez, whose shape depends on absolute DHI and DNI");
  const BirdAtmosphere& b = c.clear_sky;
  require(b.aod_380nm >= 0.0 && b.aod_380nm <= 5.0 && b.aod_500nm >= 0.0 && b.aod_500nm <= 5.0,
          "aerosol optical depth outside [0, 5]");
  require(b.precipitable_water_cm >= 0.0 && b.precipitable_water_cm <= 20.0,
          "precipitable water " + num(b.precipitable_water_cm) + " cm is outside [0, 20]");
  require(b.ozone_cm >= 0.0 && b.ozone_cm <= 1.0, "ozone " + num(b.ozone_cm) + " cm is outside [0, 1]");
}

}  // namespace skyleaf
