#pragma once
/// The instants a sky is averaged over (model.md §7): sun position, share of the
/// span, irradiances and the scale that turns the relative model into radiance.
#include "skyleaf/sky/sky_conditions.h"
#include "skyleaf/sky/sky_radiance.h"

#include <optional>
#include <vector>

namespace skyleaf {

struct SkyInstant {
  bool has_time = false;
  UtcTime time;                 ///< midpoint of the step (kInstant, kSpan)
  double weight = 1.0;          ///< share of the span; weights sum to 1
  Vec3 sun{0, 0, 1};            ///< unit direction toward the sun, ENU
  double sun_zenith_rad = 0.0;  ///< apparent
  double sun_azimuth_rad = 0.0;
  double dhi_w_m2 = 0.0;        ///< diffuse horizontal (absolute mode)
  double dni_w_m2 = 0.0;        ///< direct normal (absolute mode)
  /// ∫ (L/Lz) cos θ dω of the model for this sun, by hemisphere_integral (0 if dark).
  double relative_horizontal = 0.0;
  /// L = radiance_scale · L/Lz: Lz in W m⁻² sr⁻¹ (DHI / relative_horizontal), or 1
  /// in relative mode; 0 when this instant is dark (night counts as zero).
  double radiance_scale = 0.0;
  /// A Perez sky's coefficients for this instant (set when the model is kPerez and
  /// the instant is lit).
  std::optional<PerezSky> perez;
};

/// The model as evaluated at `instant`: `model` itself, or a Perez model with the
/// instant's coefficients.
SkyModel instant_model(const SkyModel& model, const SkyInstant& instant);

/// The instants of `conditions` (validated first). Apparent sun zenith ≥ 90° is night:
/// in absolute mode it carries nothing; in relative mode a span's night steps carry
/// nothing, while a fixed sun is always evaluated as given.
std::vector<SkyInstant> sky_timeline(const SkyConditions& conditions);

/// The time-averaged diffuse radiance of a timeline: Σ_i w_i s_i L_i/Lz.
SkyRadiance averaged_radiance(const SkyModel& model, const std::vector<SkyInstant>& instants);

/// Σ_i w_i s_i ∫ L_i/Lz cos θ dω: the exact horizontal irradiance of the averaged sky
/// (W m⁻², or Lz in relative mode).
double exact_diffuse_horizontal(const std::vector<SkyInstant>& instants);

}  // namespace skyleaf
