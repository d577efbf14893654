#include "skyleaf/sky/solar_position.h"

#include "skyleaf/core/error.h"
#include "skyleaf/core/math.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace skyleaf {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double zenith_deg(const SolarPosition& p) { return rad_to_deg(p.zenith_rad); }
double azimuth_deg(const SolarPosition& p) { return rad_to_deg(p.azimuth_rad); }

// Smallest difference of two directions on the circle, degrees in [0, 180].
double angle_difference_deg(double a, double b) {
  const double d = std::fmod(std::fabs(a - b), 360.0);
  return std::min(d, 360.0 - d);
}

void expect_valid(const SolarPosition& p) {
  EXPECT_TRUE(std::isfinite(p.zenith_rad));
  EXPECT_TRUE(std::isfinite(p.azimuth_rad));
  EXPECT_GE(p.zenith_rad, 0.0);
  EXPECT_LE(p.zenith_rad, kPi);
  EXPECT_GE(p.azimuth_rad, 0.0);
  EXPECT_LT(p.azimuth_rad, kTwoPi);
}

// The worked example of Reda & Andreas (NREL/TP-560-34302, table A5.1).
TEST(SolarPosition, MatchesSpaPaperTestVector) {
  const Site golden{39.742476, -105.1786, 1830.14};
  const UtcTime t = parse_utc_time("2003-10-17T12:30:30-07:00");
  const SolarPosition p = solar_position(golden, t, Atmosphere{820.0, 11.0}, 67.0);
  EXPECT_NEAR(zenith_deg(p), 50.11162, 1e-4);
  EXPECT_NEAR(azimuth_deg(p), 194.34024, 1e-4);
  EXPECT_NEAR(p.earth_sun_distance_au, 0.9965422974, 1e-8);
}

struct ReferenceRow {
  std::string line, utc;
  Site site;
  Atmosphere atmosphere;
  double delta_t_s, zenith_deg, azimuth_deg;
};

std::vector<ReferenceRow> read_reference() {
  const std::string path = std::string(SKYLEAF_TEST_DATA) + "/spa_reference.csv";
  std::ifstream in(path);
  EXPECT_TRUE(in) << "cannot open " << path;
  std::vector<ReferenceRow> rows;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {  // column names
      header = false;
      continue;
    }
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
    EXPECT_EQ(f.size(), 10u) << line;
    if (f.size() != 10u) continue;
    ReferenceRow r;
    r.line = line;
    r.utc = f[0];
    r.site = {std::stod(f[1]), std::stod(f[2]), std::stod(f[3])};
    r.atmosphere = {std::stod(f[4]), std::stod(f[5])};
    r.delta_t_s = std::stod(f[6]);
    r.zenith_deg = std::stod(f[7]);
    r.azimuth_deg = std::stod(f[8]);
    rows.push_back(r);
  }
  return rows;
}

// pvlib's spa_python is an independent port of SPA; see scripts/make_spa_reference.py.
TEST(SolarPosition, MatchesPvlibReference) {
  const std::vector<ReferenceRow> rows = read_reference();
  ASSERT_GE(rows.size(), 300u);
  double max_zenith = 0.0;
  double max_azimuth = 0.0;
  for (const ReferenceRow& r : rows) {
    const SolarPosition p =
        solar_position(r.site, parse_utc_time(r.utc), r.atmosphere, r.delta_t_s);
    expect_valid(p);
    const double dz = std::fabs(zenith_deg(p) - r.zenith_deg);
    EXPECT_LE(dz, 0.01) << "zenith " << zenith_deg(p) << " vs pvlib " << r.zenith_deg << " for "
                        << r.line;
    max_zenith = std::max(max_zenith, dz);
    if (r.zenith_deg > 0.05) {  // the azimuth of the zenith itself is undefined
      const double da = angle_difference_deg(azimuth_deg(p), r.azimuth_deg);
      EXPECT_LE(da, 0.01) << "azimuth " << azimuth_deg(p) << " vs pvlib " << r.azimuth_deg
                          << " for " << r.line;
      max_azimuth = std::max(max_azimuth, da);
    }
  }
  std::cout << "[ pvlib    ] " << rows.size() << " rows; max |d zenith| = " << max_zenith
            << " deg, max |d azimuth| = " << max_azimuth << " deg\n";
}

// The generator takes ΔT from pvlib's copy of the same polynomials at mid-month.
TEST(SolarPosition, DeltaTMatchesPvlibReference) {
  for (const ReferenceRow& r : read_reference()) {
    const CivilTime c = to_civil(parse_utc_time(r.utc));
    const double y = c.year + (c.month - 0.5) / 12.0;
    EXPECT_NEAR(delta_t_seconds(y), r.delta_t_s, 1e-5) << r.line;
  }
}

TEST(SolarPosition, DeltaTMatchesPublishedValues) {
  // Espenak & Meeus (NASA/TP-2006-214141): ΔT(2000.0) = 63.86 s, ΔT(1900.0) = -2.79 s,
  // ΔT(1950.0) = 29.07 s, and the parabola −20 + 32u² before −500 and after 2150.
  EXPECT_NEAR(delta_t_seconds(2000.0), 63.86, 0.01);
  EXPECT_NEAR(delta_t_seconds(1900.0), -2.79, 0.01);
  EXPECT_NEAR(delta_t_seconds(1950.0), 29.07, 0.01);
  EXPECT_NEAR(delta_t_seconds(-1000.0), -20.0 + 32.0 * 28.2 * 28.2, 1e-6);
  EXPECT_NEAR(delta_t_seconds(3000.0), -20.0 + 32.0 * 11.8 * 11.8, 1e-6);
  EXPECT_THROW(delta_t_seconds(kNaN), InputError);
}

// A mistyped coefficient shows up as a jump where one polynomial hands over to the next.
TEST(SolarPosition, DeltaTIsNearlyContinuousAtPolynomialBoundaries) {
  for (double year : {-500.0, 500.0, 1600.0, 1700.0, 1800.0, 1860.0, 1900.0, 1920.0, 1941.0,
                      1961.0, 1986.0, 2005.0, 2050.0, 2150.0}) {
    EXPECT_NEAR(delta_t_seconds(year - 1e-9), delta_t_seconds(year), 0.5) << "at " << year;
  }
}

TEST(SolarPosition, PolarNightKeepsTheSunDownAllDay) {
  const Site site{89.0, 0.0, 0.0};
  const double start = parse_utc_time("2022-12-21T00:00:00Z").unix_seconds;
  for (int minute = 0; minute < 24 * 60; minute += 10) {
    const SolarPosition p = solar_position(site, UtcTime{start + 60.0 * minute});
    EXPECT_GT(zenith_deg(p), 90.0) << "minute " << minute;
  }
}

TEST(SolarPosition, MidnightSunIsUpAtLocalMidnight) {
  // Local midnight at longitude 0 is 00:00 UTC; at 90° E it is 18:00 UTC the day before.
  const SolarPosition greenwich =
      solar_position({80.0, 0.0, 0.0}, parse_utc_time("2015-06-21T00:00:00Z"));
  const SolarPosition east =
      solar_position({80.0, 90.0, 0.0}, parse_utc_time("2015-06-21T00:00:00+06:00"));
  EXPECT_LT(zenith_deg(greenwich), 90.0);
  EXPECT_LT(zenith_deg(east), 90.0);
  // At local midnight the sun stands low in the north.
  EXPECT_LT(angle_difference_deg(azimuth_deg(greenwich), 0.0), 5.0);
}

TEST(SolarPosition, PolesGiveFinitePositions) {
  const double start = parse_utc_time("2001-01-01T00:00:00Z").unix_seconds;
  for (double lat : {90.0, -90.0}) {
    for (double lon : {-180.0, -90.0, 0.0, 45.0, 180.0}) {
      for (int day = 0; day < 366; day += 5) {
        const UtcTime t{start + 86400.0 * day + 3600.0 * (day % 24)};
        expect_valid(solar_position({lat, lon, 100.0}, t));
      }
    }
  }
}

TEST(SolarPosition, LongitudesOnBothSidesOfTheDateLineAgree) {
  const UtcTime t = parse_utc_time("2077-07-04T06:00:00Z");
  const SolarPosition west = solar_position({-12.5, -180.0, 0.0}, t);
  const SolarPosition east = solar_position({-12.5, 180.0, 0.0}, t);
  EXPECT_NEAR(west.zenith_rad, east.zenith_rad, 1e-12);
  EXPECT_LT(angle_difference_deg(azimuth_deg(west), azimuth_deg(east)), 1e-9);
}

TEST(SolarPosition, RejectsBadInputNamingTheValue) {
  const UtcTime t = parse_utc_time("2020-01-01T00:00:00Z");
  const auto message = [&](const Site& s, UtcTime when, const Atmosphere& a, double dt) {
    try {
      solar_position(s, when, a, dt);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no InputError");
  };
  EXPECT_NE(message({91.0, 0.0, 0.0}, t, {}, kNaN).find("latitude 91"), std::string::npos);
  EXPECT_NE(message({-90.5, 0.0, 0.0}, t, {}, kNaN).find("latitude -90.5"), std::string::npos);
  EXPECT_NE(message({0.0, 181.0, 0.0}, t, {}, kNaN).find("longitude 181"), std::string::npos);
  EXPECT_NE(message({0.0, -180.25, 0.0}, t, {}, kNaN).find("longitude -180.25"),
            std::string::npos);
  EXPECT_NE(message({kNaN, 0.0, 0.0}, t, {}, kNaN).find("latitude nan"), std::string::npos);
  EXPECT_NE(message({0.0, kNaN, 0.0}, t, {}, kNaN).find("longitude nan"), std::string::npos);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_NE(message({0.0, 0.0, inf}, t, {}, kNaN).find("elevation"), std::string::npos);
  EXPECT_NE(message({0.0, 0.0, 0.0}, UtcTime{kNaN}, {}, kNaN).find("time"), std::string::npos);
  EXPECT_NE(message({0.0, 0.0, 0.0}, t, {kNaN, 12.0}, kNaN).find("pressure"), std::string::npos);
  EXPECT_NE(message({0.0, 0.0, 0.0}, t, {1000.0, -300.0}, kNaN).find("temperature -300"),
            std::string::npos);
  EXPECT_NE(message({0.0, 0.0, 0.0}, t, {}, inf).find("delta T"), std::string::npos);
  EXPECT_NO_THROW(solar_position({90.0, 180.0, 0.0}, t));
  EXPECT_NO_THROW(solar_position({-90.0, -180.0, 0.0}, t));
}

TEST(SolarPosition, DefaultDeltaTComesFromThePolynomials) {
  const Site site{48.2, 16.4, 200.0};
  const UtcTime t = parse_utc_time("2003-10-17T19:30:30Z");
  // 2003-10-17T19:30:30 is day 289.81 of 365 in 2003.
  const double year = 2003.0 + (289.0 + (19.5 * 60 + 0.5) / 1440.0) / 365.0;
  const SolarPosition automatic = solar_position(site, t);
  const SolarPosition explicit_dt = solar_position(site, t, {}, delta_t_seconds(year));
  EXPECT_NEAR(automatic.zenith_rad, explicit_dt.zenith_rad, 1e-12);
  EXPECT_NEAR(automatic.azimuth_rad, explicit_dt.azimuth_rad, 1e-12);
}

TEST(SolarPosition, PressureFromElevationFollowsTheStandardAtmosphere) {
  EXPECT_NEAR(pressure_from_elevation_mbar(0.0), 1013.25, 1e-9);
  EXPECT_NEAR(pressure_from_elevation_mbar(1830.14), 811.86, 0.01);
  EXPECT_NEAR(pressure_from_elevation_mbar(8848.0), 314.44, 0.01);
  EXPECT_EQ(pressure_from_elevation_mbar(1e6), 0.0);
  // A non-positive pressure means "derive it from the elevation".
  const Site site{39.742476, -105.1786, 1830.14};
  const UtcTime t = parse_utc_time("2003-10-17T23:40:00Z");  // sun low in the west
  const SolarPosition derived = solar_position(site, t, {0.0, 11.0}, 67.0);
  const SolarPosition given =
      solar_position(site, t, {pressure_from_elevation_mbar(1830.14), 11.0}, 67.0);
  EXPECT_DOUBLE_EQ(derived.zenith_rad, given.zenith_rad);
}

TEST(SolarPosition, RefractionLiftsTheSunOnlyNearOrAboveTheHorizon) {
  const Site site{0.0, 0.0, 0.0};
  const auto zenith_at = [&](const char* when, double pressure) {
    return zenith_deg(solar_position(site, parse_utc_time(when), {pressure, 10.0}, 69.0));
  };
  // Shortly before sunset (~18:07 UTC at the equinox) refraction lifts the sun by ~0.3°.
  const char* low_sun = "2019-03-21T18:00:00Z";
  EXPECT_LT(zenith_at(low_sun, 1010.0) - zenith_at(low_sun, 1e-9), -0.2);
  // An hour later, well below the horizon, SPA applies no refraction at all.
  const char* night = "2019-03-21T19:00:00Z";
  EXPECT_DOUBLE_EQ(zenith_at(night, 1010.0), zenith_at(night, 1e-9));
}

TEST(SolarPosition, StaysInRangeOverAYearAndTheGlobe) {
  const double start = parse_utc_time("1999-01-01T00:00:00Z").unix_seconds;
  for (int i = 0; i < 2000; ++i) {
    const double lat = -90.0 + 180.0 * std::fmod(i * 0.618033988749895, 1.0);
    const double lon = -180.0 + 360.0 * std::fmod(i * 0.414213562373095, 1.0);
    expect_valid(solar_position({lat, lon, 0.0}, UtcTime{start + 15773.0 * i}));
  }
}

}  // namespace
}  // namespace skyleaf
