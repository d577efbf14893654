#pragma once
/// Apparent topocentric sun position: the NREL Solar Position Algorithm
/// (I. Reda, A. Andreas, "Solar position algorithm for solar radiation applications",
/// Solar Energy 76 (2004) 577–589; NREL/TP-560-34302, rev. 2008).
#include "skyleaf/core/utc_time.h"

#include <limits>

namespace skyleaf {

/// A place on Earth. Latitude in [-90, 90] (north positive), longitude in
/// [-180, 180] (east positive), elevation above sea level in metres.
struct Site {
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
  double elevation_m = 0.0;
};

/// Atmosphere at the site, for the refraction correction. A pressure <= 0 means
/// "derive from elevation" (standard atmosphere).
struct Atmosphere {
  double pressure_mbar = 0.0;
  double temperature_c = 12.0;
};

/// The sun seen from a site at an instant.
struct SolarPosition {
  /// Apparent (refraction-corrected) topocentric zenith angle, radians in [0, π].
  double zenith_rad = 0.0;
  /// Topocentric azimuth clockwise from north, radians in [0, 2π).
  double azimuth_rad = 0.0;
  /// Earth–sun distance in astronomical units.
  double earth_sun_distance_au = 1.0;
};

/// ΔT = TT − UT in seconds for a decimal year (Espenak & Meeus polynomials, valid
/// −500..2150; the long-term parabola outside that range).
double delta_t_seconds(double decimal_year);

/// Standard-atmosphere pressure in mbar at an elevation in metres.
double pressure_from_elevation_mbar(double elevation_m);

/// SPA for a site and an instant. `delta_t_s` NaN means delta_t_seconds() of the
/// instant. Throws InputError for a latitude or longitude out of range, any non-finite input
/// (other than that NaN ΔT) or a temperature at or below −273 °C.
SolarPosition solar_position(const Site& site, UtcTime t, const Atmosphere& atmosphere = {},
                             double delta_t_s = std::numeric_limits<double>::quiet_NaN());

}  // namespace skyleaf
