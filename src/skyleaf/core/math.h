#pragma once
/// Vectors, angles and the one frame convention of skyleaf.
///
/// World frame: x = east, y = north, z = up (ENU), right-handed. Zenith angle θ from +z;
/// azimuth φ clockwise from north (north = 0, east = π/2), as in solar-position
/// literature. A light's direction points from the scene toward the light.
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>

namespace skyleaf {

using Vec3 = glm::dvec3;

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kTwoPi = 2.0 * kPi;
inline constexpr double kHalfPi = 0.5 * kPi;

inline constexpr double deg_to_rad(double deg) { return deg * (kPi / 180.0); }
inline constexpr double rad_to_deg(double rad) { return rad * (180.0 / kPi); }

/// acos with its argument clamped to [-1, 1], so rounding never yields NaN.
inline double safe_acos(double x) { return std::acos(std::clamp(x, -1.0, 1.0)); }

/// Unit direction for a zenith angle and an azimuth (clockwise from north), ENU.
inline Vec3 direction_from_zenith_azimuth(double zenith_rad, double azimuth_rad) {
  const double s = std::sin(zenith_rad);
  return {s * std::sin(azimuth_rad), s * std::cos(azimuth_rad), std::cos(zenith_rad)};
}

/// Zenith angle in [0, π] of a unit direction.
inline double zenith_of(const Vec3& d) { return safe_acos(d.z); }

/// Azimuth in [0, 2π) clockwise from north of a direction; 0 for the zenith itself.
inline double azimuth_of(const Vec3& d) {
  if (d.x == 0.0 && d.y == 0.0) return 0.0;
  const double a = std::atan2(d.x, d.y);
  return a < 0.0 ? a + kTwoPi : a;
}

/// Wraps an angle in degrees into [0, 360).
inline double wrap_degrees(double deg) {
  double w = std::fmod(deg, 360.0);
  if (w < 0.0) w += 360.0;
  return w >= 360.0 ? 0.0 : w;
}

}  // namespace skyleaf
