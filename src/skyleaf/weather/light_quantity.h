#pragma once
/// The quantity a weather run reports its light in: global shortwave (W), PAR (W of
/// 400–700 nm) or the photosynthetic photon flux (µmol s⁻¹), and the per-step factors
/// that turn a leaf's shortwave from the sun, the sky and the ground into it.
///
/// PAR is 0.50 of global shortwave (Szeicz 1974, J. Appl. Ecol. 11:617–636; the value
/// of SUCROS and WOFOST), split between diffuse and direct by Spitters et al. (1986,
/// Agric. For. Meteorol. 38:217–229, eqs. 9–10): diffuse light is richer in PAR than
/// the beam, so each step's sky light carries more PAR per watt than its sun. The
/// ground reflects the step's PAR at the broadband albedo (0.50 of its shortwave). A
/// joule of daylight PAR is 4.57 µmol of photons (McCree 1972, Agric. Meteorol.
/// 10:443–453).
#include <string>

namespace skyleaf {

enum class LightQuantity { kShortwave, kPar, kPpfd };

LightQuantity parse_light_quantity(const std::string& text);  ///< shortwave|par|ppfd; InputError otherwise
const char* light_quantity_name(LightQuantity q);

inline constexpr double kParFractionOfShortwave = 0.50;
inline constexpr double kMicromolPerJoulePar = 4.57;

/// Spitters et al. (1986) eqs. 9–10: the diffuse share of PAR from the diffuse share of
/// global shortwave `diffuse_fraction` (DHI / GHI, in [0, 1]) with the sun at zenith
/// angle `sun_zenith_rad`.
double spitters_diffuse_par_fraction(double diffuse_fraction, double sun_zenith_rad);

/// W of PAR per W of shortwave, per part of a step's light.
struct ParFactors {
  double sun = kParFractionOfShortwave, sky = kParFractionOfShortwave, ground = kParFractionOfShortwave;
};

/// The factors of a step with diffuse `dhi_w_m2` and direct horizontal
/// `direct_horizontal_w_m2` (DNI cos z) under the sun at `sun_zenith_rad`: the step's
/// PAR (0.50 of their sum) split by Spitters between its sky and its sun.
ParFactors step_par_factors(double dhi_w_m2, double direct_horizontal_w_m2, double sun_zenith_rad);

/// `shortwave` (W or J) of a part whose PAR factor is `par_factor`, in quantity `q`
/// (W or J; W or J of PAR; µmol s⁻¹ or µmol).
inline double in_quantity(LightQuantity q, double shortwave, double par_factor) {
  if (q == LightQuantity::kShortwave) return shortwave;
  const double par = shortwave * par_factor;
  return q == LightQuantity::kPar ? par : par * kMicromolPerJoulePar;
}

/// Names and units of a quantity in the outputs.
struct QuantityUnits {
  std::string flux;        ///< "W" or "umol s-1"
  std::string irradiance;  ///< "W m-2" or "umol m-2 s-1"
  std::string total;       ///< "MJ" or "mol" (totals are 1e-6 of the J or µmol summed)
  std::string prefix;      ///< of variable and column names: "", "par_", "photon_"
};
QuantityUnits quantity_units(LightQuantity q);

}  // namespace skyleaf
