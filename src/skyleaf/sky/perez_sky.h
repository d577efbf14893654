#pragma once
/// The Perez all-weather sky (R. Perez, R. Seals, J. Michalsky, "All-weather model for
/// sky luminance distribution — preliminary configuration and validation", Solar
/// Energy 50(3):235–245, 1993, with its erratum, Solar Energy 51(5):423): the relative
/// radiance L ∝ (1 + a·exp(b / cos θ)) · (1 + c·exp(d·γ) + e·cos²γ), whose five
/// coefficients follow from the sky's clearness ε and brightness Δ (Perez et al. 1990,
/// Solar Energy 44(5):271–289, eqs. 1–2) and the sun's zenith angle Z, in eight ε bins
/// (table 1 of the 1993 paper).
///
/// Choices where the papers leave room are those of Radiance's gendaymtx (NREL/Radiance
/// src/gen/gendaymtx.c), so that the two can be compared: Z is held in [3°, 90°]; Δ is
/// held ≥ 0.01, and ≥ 0.2 in bins 2–4; ε ≤ 11.9; the air mass is Kasten's (1966).
namespace skyleaf {

struct PerezSky {
  double clearness = 1.0;   ///< ε, ≥ 1
  double brightness = 0.0;  ///< Δ, as used (after the limits above)
  int bin = 1;              ///< 1 (overcast, ε < 1.065) … 8 (clear, ε ≥ 6.2)
  double a = 0.0, b = 0.0, c = 0.0, d = 0.0, e = 0.0;
  /// The fit gave no positive radiance anywhere above the horizon (it can, for dim
  /// skies at low Δ): the instant's sky is then uniform, as gendaymtx makes it, and
  /// a..e are 0.
  bool uniform_fallback = false;
};

/// Kasten's (1966) relative optical air mass at a sun zenith angle (radians); the
/// Perez model's own choice.
double kasten_air_mass(double sun_zenith_rad);

/// The Perez sky of one instant: diffuse horizontal and direct normal irradiance
/// (W m⁻²; dhi > 0), the apparent sun zenith angle and the extraterrestrial normal
/// irradiance of the day (clear_sky.h).
PerezSky perez_sky(double dhi_w_m2, double dni_w_m2, double sun_zenith_rad, double extraterrestrial_w_m2);

}  // namespace skyleaf
