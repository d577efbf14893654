#include "skyleaf/sky/solar_position.h"

#include "skyleaf/core/error.h"
#include "skyleaf/core/math.h"
#include "skyleaf/sky/spa_tables.h"

#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <sstream>

// Step numbers (§3.x) refer to Reda & Andreas, NREL/TP-560-34302. Angles are in degrees until
// the result, as in the paper, so each formula can be checked against it line by line.
namespace skyleaf {
namespace {

constexpr double kJ2000 = 2451545.0;
// The sun's apparent angular radius; SPA refracts the sun until its upper limb has set.
constexpr double kSunRadiusDeg = 0.26667;
// Refraction at sunrise/sunset assumed by SPA (its `atmos_refract` default).
constexpr double kHorizonRefractionDeg = 0.5667;
// Earth's flattening ratio b/a and equatorial radius, for the observer's geocentric position.
constexpr double kPolarOverEquatorial = 0.99664719;
constexpr double kEquatorialRadiusM = 6378140.0;

double sin_d(double deg) { return std::sin(deg_to_rad(deg)); }
double cos_d(double deg) { return std::cos(deg_to_rad(deg)); }
double tan_d(double deg) { return std::tan(deg_to_rad(deg)); }

// Σ A·cos(B + C·τ) over one series.
template <std::size_t N>
double series(const spa::PeriodicTerm (&terms)[N], double jme) {
  double sum = 0.0;
  for (const spa::PeriodicTerm& t : terms) sum += t.a * std::cos(t.b + t.c * jme);
  return sum;
}

// Σ_i X_i·τ^i / 1e8 (Horner), the paper's eq. 10–11 for L, B and R.
double polynomial_e8(std::initializer_list<double> coefficients_high_first, double jme) {
  double sum = 0.0;
  for (double c : coefficients_high_first) sum = sum * jme + c;
  return sum / 1e8;
}

struct Heliocentric {
  double longitude_deg, latitude_deg, radius_au;
};

// §3.2: Earth's heliocentric longitude, latitude and radius vector.
Heliocentric earth_heliocentric(double jme) {
  using namespace spa;
  const double l = polynomial_e8({series(kL5, jme), series(kL4, jme), series(kL3, jme),
                                  series(kL2, jme), series(kL1, jme), series(kL0, jme)},
                                 jme);
  const double b = polynomial_e8({series(kB1, jme), series(kB0, jme)}, jme);
  const double r = polynomial_e8({series(kR4, jme), series(kR3, jme), series(kR2, jme),
                                  series(kR1, jme), series(kR0, jme)},
                                 jme);
  return {wrap_degrees(rad_to_deg(l)), rad_to_deg(b), r};
}

double cubic(double a0, double a1, double a2, double a3, double x) {
  return ((a3 * x + a2) * x + a1) * x + a0;
}

struct Nutation {
  double longitude_deg, obliquity_deg;  // Δψ, Δε
};

// §3.4: nutation in longitude and obliquity from the 63-term series.
Nutation nutation(double jce) {
  const double x[5] = {
      cubic(297.85036, 445267.111480, -0.0019142, 1.0 / 189474.0, jce),  // moon's mean elongation
      cubic(357.52772, 35999.050340, -0.0001603, -1.0 / 300000.0, jce),  // sun's mean anomaly
      cubic(134.96298, 477198.867398, 0.0086972, 1.0 / 56250.0, jce),    // moon's mean anomaly
      cubic(93.27191, 483202.017538, -0.0036825, 1.0 / 327270.0, jce),   // moon's arg. of latitude
      cubic(125.04452, -1934.136261, 0.0020708, 1.0 / 450000.0, jce),    // moon's ascending node
  };
  double psi = 0.0;
  double eps = 0.0;
  for (const spa::NutationTerm& t : spa::kNutation) {
    double arg = 0.0;
    for (int j = 0; j < 5; ++j) arg += x[j] * t.y[j];
    psi += (t.a + t.b * jce) * sin_d(arg);
    eps += (t.c + t.d * jce) * cos_d(arg);
  }
  return {psi / 36000000.0, eps / 36000000.0};  // units of 0.0001″ → degrees
}

// §3.5: mean obliquity of the ecliptic in arcseconds (Laskar's polynomial, U = τ/10).
double mean_obliquity_arcsec(double jme) {
  constexpr double kCoefficients[] = {2.45,  5.79,   27.87,    7.12,     -39.05,   -249.67,
                                      -51.38, 1999.25, -1.55, -4680.93, 84381.448};
  const double u = jme / 10.0;
  double sum = 0.0;
  for (double c : kCoefficients) sum = sum * u + c;
  return sum;
}

void require_finite(double value, const char* name) {
  if (!std::isfinite(value)) {
    std::ostringstream os;
    os << "solar_position: " << name << " " << value << " is not a finite number";
    throw InputError(os.str());
  }
}

void require_in_range(double value, double limit, const char* name) {
  if (!(std::fabs(value) <= limit)) {  // NaN fails too
    std::ostringstream os;
    os << "solar_position: " << name << " " << value << " is outside [" << -limit << ", " << limit
       << "] degrees";
    throw InputError(os.str());
  }
}

// Decimal year of an instant, for ΔT: year + elapsed fraction of that calendar year.
double decimal_year(UtcTime t) {
  const CivilTime c = to_civil(t);
  const double start = from_civil({c.year, 1, 1, 0, 0, 0.0}).unix_seconds;
  const double end = from_civil({c.year + 1, 1, 1, 0, 0, 0.0}).unix_seconds;
  return c.year + (t.unix_seconds - start) / (end - start);
}

}  // namespace

double delta_t_seconds(double y) {
  if (!std::isfinite(y)) {
    std::ostringstream os;
    os << "delta_t_seconds: year " << y << " is not a finite number";
    throw InputError(os.str());
  }
  // Espenak & Meeus, "Five Millennium Canon of Solar Eclipses" (NASA/TP-2006-214141), §2.6.
  const auto parabola = [](double year) {
    const double u = (year - 1820.0) / 100.0;
    return -20.0 + 32.0 * u * u;
  };
  const auto poly = [](double t, std::initializer_list<double> c_low_first) {
    double sum = 0.0;
    double power = 1.0;
    for (double c : c_low_first) {
      sum += c * power;
      power *= t;
    }
    return sum;
  };
  if (y < -500.0) return parabola(y);
  if (y < 500.0)
    return poly(y / 100.0, {10583.6, -1014.41, 33.78311, -5.952053, -0.1798452, 0.022174192,
                            0.0090316521});
  if (y < 1600.0)
    return poly((y - 1000.0) / 100.0, {1574.2, -556.01, 71.23472, 0.319781, -0.8503463,
                                       -0.005050998, 0.0083572073});
  if (y < 1700.0) return poly(y - 1600.0, {120.0, -0.9808, -0.01532, 1.0 / 7129.0});
  if (y < 1800.0)
    return poly(y - 1700.0, {8.83, 0.1603, -0.0059285, 0.00013336, -1.0 / 1174000.0});
  if (y < 1860.0)
    return poly(y - 1800.0, {13.72, -0.332447, 0.0068612, 0.0041116, -0.00037436, 0.0000121272,
                             -0.0000001699, 0.000000000875});
  if (y < 1900.0)
    return poly(y - 1860.0, {7.62, 0.5737, -0.251754, 0.01680668, -0.0004473624, 1.0 / 233174.0});
  if (y < 1920.0) return poly(y - 1900.0, {-2.79, 1.494119, -0.0598939, 0.0061966, -0.000197});
  if (y < 1941.0) return poly(y - 1920.0, {21.20, 0.84493, -0.076100, 0.0020936});
  if (y < 1961.0) return poly(y - 1950.0, {29.07, 0.407, -1.0 / 233.0, 1.0 / 2547.0});
  if (y < 1986.0) return poly(y - 1975.0, {45.45, 1.067, -1.0 / 260.0, -1.0 / 718.0});
  if (y < 2005.0)
    return poly(y - 2000.0, {63.86, 0.3345, -0.060374, 0.0017275, 0.000651814, 0.00002373599});
  if (y < 2050.0) return poly(y - 2000.0, {62.92, 0.32217, 0.005589});
  if (y < 2150.0) return parabola(y) - 0.5628 * (2150.0 - y);
  return parabola(y);
}

double pressure_from_elevation_mbar(double elevation_m) {
  if (!std::isfinite(elevation_m)) {
    std::ostringstream os;
    os << "pressure_from_elevation_mbar: elevation " << elevation_m << " m is not finite";
    throw InputError(os.str());
  }
  // ICAO standard atmosphere troposphere: 1013.25 mbar, 288.15 K, lapse 6.5 K/km. Above ~44 km
  // the formula's base turns negative; there is no air to refract anything there anyway.
  const double base = 1.0 - 2.25577e-5 * elevation_m;
  return base > 0.0 ? 1013.25 * std::pow(base, 5.25588) : 0.0;
}

SolarPosition solar_position(const Site& site, UtcTime t, const Atmosphere& atmosphere,
                             double delta_t_s) {
  require_in_range(site.latitude_deg, 90.0, "latitude");
  require_in_range(site.longitude_deg, 180.0, "longitude");
  require_finite(site.elevation_m, "elevation (m)");
  require_finite(t.unix_seconds, "time (s since 1970)");
  require_finite(atmosphere.pressure_mbar, "pressure (mbar)");
  require_finite(atmosphere.temperature_c, "temperature (C)");
  if (!(atmosphere.temperature_c > -273.0)) {
    std::ostringstream os;
    os << "solar_position: temperature " << atmosphere.temperature_c
       << " C is not above -273 C (absolute zero)";
    throw InputError(os.str());
  }
  if (std::isnan(delta_t_s)) delta_t_s = delta_t_seconds(decimal_year(t));
  require_finite(delta_t_s, "delta T (s)");

  const double lat = site.latitude_deg;
  const double pressure = atmosphere.pressure_mbar > 0.0
                              ? atmosphere.pressure_mbar
                              : pressure_from_elevation_mbar(site.elevation_m);

  // §3.1: Julian day (UT), ephemeris day (TT), centuries and millennia from J2000.
  const double jd = julian_day(t);
  const double jc = (jd - kJ2000) / 36525.0;
  const double jce = (jd + delta_t_s / 86400.0 - kJ2000) / 36525.0;
  const double jme = jce / 10.0;

  // §3.2–3.3: geocentric ecliptic position of the sun (the Earth's, turned around).
  const Heliocentric earth = earth_heliocentric(jme);
  const double theta = wrap_degrees(earth.longitude_deg + 180.0);
  const double beta = -earth.latitude_deg;

  // §3.4–3.7: nutation, true obliquity, aberration, apparent longitude.
  const Nutation nut = nutation(jce);
  const double epsilon = mean_obliquity_arcsec(jme) / 3600.0 + nut.obliquity_deg;
  const double aberration = -20.4898 / (3600.0 * earth.radius_au);
  const double lambda = theta + nut.longitude_deg + aberration;

  // §3.8: apparent sidereal time at Greenwich.
  const double nu0 = wrap_degrees(280.46061837 + 360.98564736629 * (jd - kJ2000) +
                                  jc * jc * (0.000387933 - jc / 38710000.0));
  const double nu = nu0 + nut.longitude_deg * cos_d(epsilon);

  // §3.9–3.10: geocentric right ascension and declination.
  const double alpha = wrap_degrees(rad_to_deg(
      std::atan2(sin_d(lambda) * cos_d(epsilon) - tan_d(beta) * sin_d(epsilon), cos_d(lambda))));
  const double delta = rad_to_deg(
      std::asin(sin_d(beta) * cos_d(epsilon) + cos_d(beta) * sin_d(epsilon) * sin_d(lambda)));

  // §3.11: observer local hour angle (westward from south).
  const double h = wrap_degrees(nu + site.longitude_deg - alpha);

  // §3.12: parallax. The observer sits on the reference ellipsoid, raised by its elevation.
  const double xi = 8.794 / (3600.0 * earth.radius_au);
  const double u = std::atan(kPolarOverEquatorial * tan_d(lat));
  const double x = std::cos(u) + site.elevation_m / kEquatorialRadiusM * cos_d(lat);
  const double y =
      kPolarOverEquatorial * std::sin(u) + site.elevation_m / kEquatorialRadiusM * sin_d(lat);
  const double denom = cos_d(delta) - x * sin_d(xi) * cos_d(h);
  const double delta_alpha = rad_to_deg(std::atan2(-x * sin_d(xi) * sin_d(h), denom));
  const double delta_prime =
      rad_to_deg(std::atan2((sin_d(delta) - y * sin_d(xi)) * cos_d(delta_alpha), denom));
  const double h_prime = h - delta_alpha;

  // §3.14: topocentric elevation, refracted while any of the sun's disc can be above the
  // horizon (SPA's rule; below that the formula's pole at e0 = -5.11° would be reachable).
  const double e0 = rad_to_deg(std::asin(
      std::clamp(sin_d(lat) * sin_d(delta_prime) + cos_d(lat) * cos_d(delta_prime) * cos_d(h_prime),
                 -1.0, 1.0)));
  double refraction = 0.0;
  if (e0 >= -(kSunRadiusDeg + kHorizonRefractionDeg)) {
    refraction = (pressure / 1010.0) * (283.0 / (273.0 + atmosphere.temperature_c)) * 1.02 /
                 (60.0 * tan_d(e0 + 10.3 / (e0 + 5.11)));
  }
  const double zenith_deg = std::clamp(90.0 - (e0 + refraction), 0.0, 180.0);

  // §3.15: azimuth, from the astronomers' (westward from south) to the navigators' convention.
  // At a pole every direction is south (or north); atan2 still returns a finite angle.
  const double gamma = rad_to_deg(std::atan2(
      sin_d(h_prime), cos_d(h_prime) * sin_d(lat) - tan_d(delta_prime) * cos_d(lat)));
  double azimuth = deg_to_rad(wrap_degrees(gamma + 180.0));
  if (azimuth >= kTwoPi) azimuth = 0.0;  // rounding of 359.99999999999997°

  SolarPosition result;
  result.zenith_rad = deg_to_rad(zenith_deg);
  result.azimuth_rad = azimuth;
  result.earth_sun_distance_au = earth.radius_au;
  SKYLEAF_CHECK(std::isfinite(result.zenith_rad) && std::isfinite(result.azimuth_rad));
  return result;
}

}  // namespace skyleaf
