#pragma once
/// Splitting measured irradiance when a weather source gives less than GHI, DNI and DHI.
/// Erbs, Klein & Duffie (1982), Solar Energy 28(4):293–302, eq. 1: the diffuse fraction
/// of GHI from the clearness index kt = GHI / (E0 · cos z), with pvlib's guards so the
/// two agree (tests/weather/decomposition_test.cpp): cos z held ≥ 0.065 in kt, kt held
/// in [0, 1], and no beam beyond 87° or where the split would make it negative. Beyond
/// pvlib, the beam is held at the extraterrestrial E0 (the rest of GHI diffuse), which
/// 1/cos z near the horizon can otherwise exceed.
#include <optional>
#include <string>

namespace skyleaf {

enum class DecompositionModel { kErbs, kDirint };
DecompositionModel parse_decomposition_model(const std::string& text);  ///< erbs|dirint; InputError otherwise

struct Decomposition {
  double dni_w_m2 = 0.0, dhi_w_m2 = 0.0;
  double clearness_index = 0.0;  ///< kt
};

/// GHI (W m⁻², ≥ 0) into DNI and DHI for a sun at `zenith_rad` and extraterrestrial
/// normal irradiance `extraterrestrial_w_m2`.
Decomposition erbs_decomposition(double ghi_w_m2, double zenith_rad, double extraterrestrial_w_m2);

/// DIRINT (Perez, Ineichen, Maxwell, Seals & Zelenka 1992, ASHRAE Trans. 98(1):354–369):
/// the DISC beam (Maxwell 1987, SERI/TR-215-3087) scaled by a coefficient binned on the
/// zenith-independent clearness kt', the sun's zenith angle, the change of kt' from the
/// neighbouring steps (Δkt', their mean where both exist) and the precipitable water from
/// the dew point (unknown: its own bin). As pvlib implements it (the coefficient table is
/// pvlib's, dirint_coefficients.inc), checked against it in
/// tests/weather/decomposition_test.cpp. Where pvlib gives no value (a step with neither
/// neighbour), the Δkt' bin "unknown" is used. Beyond pvlib, the beam is held where DNI
/// cos z would exceed GHI (all of GHI direct) and at the extraterrestrial `E0`.
struct DirintStep {
  double ghi_w_m2 = 0.0;
  double zenith_rad = 0.0;  ///< apparent, at the step's middle
  int day_of_year = 1;
  double pressure_pa = 101325.0;
  std::optional<double> dew_point_c;
};

/// kt' of a step, or nullopt with the sun at or below the horizon (no neighbour then).
std::optional<double> dirint_kt_prime(const DirintStep& step);

/// The split of `step` given the kt' of the steps just before and after it (nullopt:
/// none, or the sun down) and the extraterrestrial normal irradiance E0.
Decomposition dirint_decomposition(const DirintStep& step, std::optional<double> kt_prime_before,
                                   std::optional<double> kt_prime_after, double extraterrestrial_w_m2);

/// Standard-atmosphere pressure at `elevation_m` (pvlib's alt2pres).
double pressure_at_elevation_pa(double elevation_m);

}  // namespace skyleaf
