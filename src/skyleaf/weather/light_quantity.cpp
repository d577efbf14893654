#include "skyleaf/weather/light_quantity.h"

#include "skyleaf/core/error.h"

#include <algorithm>
#include <cmath>

namespace skyleaf {

LightQuantity parse_light_quantity(const std::string& text) {
  if (text == "shortwave") return LightQuantity::kShortwave;
  if (text == "par") return LightQuantity::kPar;
  if (text == "ppfd") return LightQuantity::kPpfd;
  throw InputError("--quantity '" + text + "': expected shortwave, par or ppfd");
}

const char* light_quantity_name(LightQuantity q) {
  switch (q) {
    case LightQuantity::kShortwave: return "shortwave";
    case LightQuantity::kPar: return "par";
    case LightQuantity::kPpfd: return "ppfd";
  }
  return "?";
}

double spitters_diffuse_par_fraction(double kd, double sun_zenith_rad) {
  kd = std::clamp(kd, 0.0, 1.0);
  const double cos_z = std::cos(sun_zenith_rad), sin_z = std::sin(sun_zenith_rad);
  const double rest = 1.0 - kd * kd;
  // cos²(90° − β) cos³ β with β the elevation: cos² z sin³ z.
  return (1.0 + 0.3 * rest) * kd / (1.0 + rest * cos_z * cos_z * sin_z * sin_z * sin_z);
}

ParFactors step_par_factors(double dhi, double direct_horizontal, double sun_zenith_rad) {
  ParFactors f;
  const double global = dhi + direct_horizontal;
  if (!(global > 0.0) || !(dhi > 0.0) || !(direct_horizontal > 0.0)) return f;  // one part only: 0.50 of it
  const double kd = dhi / global;
  const double diffuse_par = spitters_diffuse_par_fraction(kd, sun_zenith_rad);
  f.sky = kParFractionOfShortwave * diffuse_par / kd;
  f.sun = kParFractionOfShortwave * (1.0 - diffuse_par) / (1.0 - kd);
  return f;
}

QuantityUnits quantity_units(LightQuantity q) {
  switch (q) {
    case LightQuantity::kShortwave: return {"W", "W m-2", "MJ", ""};
    case LightQuantity::kPar: return {"W", "W m-2", "MJ", "par_"};
    case LightQuantity::kPpfd: return {"umol s-1", "umol m-2 s-1", "mol", "photon_"};
  }
  throw InputError("unknown light quantity");
}

}  // namespace skyleaf
