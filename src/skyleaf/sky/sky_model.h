#pragma once
/// Relative sky radiance distributions (model.md §3): the founding paper's clear and
/// overcast skies, a uniform sky, and the 15 CIE standard general skies.
///
/// Every model has the form L/Lz = f(γ)·φ(θ) / (f(z0)·φ(0)) with θ the zenith angle of
/// the sky point, z0 that of the sun and γ the angle between them: a gradation φ and an
/// indicatrix f. Uniform and overcast have f ≡ 1.
#include "skyleaf/core/math.h"
#include "skyleaf/sky/perez_sky.h"

#include <string>
#include <vector>

namespace skyleaf {

enum class SkyKind {
  kUniform,        ///< L = Lz everywhere.
  kPaperClear,     ///< The paper's eq. 4 (CIE 1973 clear sky), literal constants.
  kPaperOvercast,  ///< L = Lz (1 + 2 cos θ) / 3 (Moon & Spencer, the paper's §4.1).
  kCie,            ///< CIE S 011/E:2003 standard general sky, types 1..15.
  /// Perez et al. 1993 all-weather sky (perez_sky.h): its coefficients come from each
  /// instant's DHI, DNI and sun, so one model serves one instant.
  kPerez,
};

/// Parameters of one CIE standard general sky (CIE S 011/E:2003, ISO 15469:2004,
/// table 1): gradation φ(θ) = 1 + a·exp(b / cos θ), indicatrix
/// f(γ) = 1 + c·(exp(d·γ) − exp(d·π/2)) + e·cos²γ.
struct CieCoefficients {
  double a, b, c, d, e;
  const char* description;
};

/// The coefficients of CIE type 1..15. Throws InputError outside that range.
const CieCoefficients& cie_coefficients(int type);

/// A sky radiance model: a closed set, named as on the command line.
struct SkyModel {
  SkyKind kind = SkyKind::kCie;
  int cie_type = 12;
  /// kPerez: the coefficients of the instant (all zero, a uniform sky, until resolved
  /// by the sky's time line).
  PerezSky perez{};

  /// The canonical name: "uniform", "paper-clear", "paper-overcast", "cie:N", "perez".
  std::string name() const;
  /// Whether the distribution depends on the sun (has an indicatrix).
  bool depends_on_sun() const {
    return kind == SkyKind::kPaperClear || kind == SkyKind::kCie || kind == SkyKind::kPerez;
  }

  /// Gradation φ(θ) from cos θ; cos θ is clamped to [0, 1] so the horizon stays finite.
  double gradation(double cos_theta) const;
  /// Indicatrix f(γ) from the angle γ ∈ [0, π] between sun and sky point and its
  /// cosine (passed in because callers have it: cos(acos(x)) was a third of the cost).
  double indicatrix(double gamma_rad, double cos_gamma) const;
  /// The same from γ alone.
  double indicatrix(double gamma_rad) const { return indicatrix(gamma_rad, std::cos(gamma_rad)); }
  /// L / Lz at the unit sky direction `sky` for the unit sun direction `sun`.
  double relative_radiance(const Vec3& sky, const Vec3& sun) const;
  /// f(z0)·φ(0): the zenith value that L/Lz is normalised by.
  double zenith_normalisation(const Vec3& sun) const;
};

/// Parses "uniform", "paper-clear" (alias "clear"), "paper-overcast" (alias
/// "overcast"), "cie:1" … "cie:15", "cie-clear" (= cie:12), "cie-overcast" (= cie:1),
/// "perez".
/// Throws InputError listing the valid names.
SkyModel parse_sky_model(const std::string& text);

/// All valid model names, for help texts.
std::vector<std::string> sky_model_names();

}  // namespace skyleaf
