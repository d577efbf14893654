#pragma once
/// A parallel light: the unit of every sky skyleaf hands to the visibility pass.
#include "skyleaf/core/math.h"

#include <string>

namespace skyleaf {

enum class LightKind { kSky, kSun, kGround };

/// "sky", "sun" or "ground".
const char* light_kind_name(LightKind kind);
/// Inverse of light_kind_name; throws InputError for anything else.
LightKind parse_light_kind(const std::string& name);

struct Light {
  int id = 0;                 ///< sky: face index in the hierarchy; sun and ground follow
  LightKind kind = LightKind::kSky;
  Vec3 direction{0, 0, 1};    ///< unit, ENU, from the scene toward the light
  double excitance = 0.0;     ///< E_k: W m⁻² on a plane facing it (or Lz·sr, relative)
  double solid_angle_sr = 0;  ///< the sky patch the light stands for (the sun's disk, the ground's 2π)
};

/// Solid angle of the sun's disk (mean angular radius 0.2666°), steradians.
inline constexpr double kSunDiskSolidAngleSr = 6.7993e-5;

}  // namespace skyleaf
