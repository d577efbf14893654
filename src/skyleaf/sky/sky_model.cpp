#include "skyleaf/sky/sky_model.h"

#include "skyleaf/core/error.h"

#include <algorithm>
#include <array>
#include <cstdlib>

namespace skyleaf {
namespace {

// CIE S 011/E:2003 table 1 (also Darula & Kittler 2002; Radiance gendaylit).
constexpr std::array<CieCoefficients, 15> kCie = {{
    {4.0, -0.70, 0.0, -1.0, 0.00, "overcast, steep gradation towards zenith, azimuthal uniformity"},
    {4.0, -0.70, 2.0, -1.5, 0.15, "overcast, steep gradation, slight brightening towards the sun"},
    {1.1, -0.80, 0.0, -1.0, 0.00, "overcast, moderately graded, azimuthal uniformity"},
    {1.1, -0.80, 2.0, -1.5, 0.15, "overcast, moderately graded, slight brightening towards the sun"},
    {0.0, -1.00, 0.0, -1.0, 0.00, "sky of uniform luminance"},
    {0.0, -1.00, 2.0, -1.5, 0.15, "partly cloudy, no gradation towards zenith, slight brightening towards the sun"},
    {0.0, -1.00, 5.0, -2.5, 0.30, "partly cloudy, no gradation towards zenith, brighter circumsolar region"},
    {0.0, -1.00, 10.0, -3.0, 0.45, "partly cloudy, no gradation towards zenith, distinct solar corona"},
    {-1.0, -0.55, 2.0, -1.5, 0.15, "partly cloudy, with the obscured sun"},
    {-1.0, -0.55, 5.0, -2.5, 0.30, "partly cloudy, with brighter circumsolar region"},
    {-1.0, -0.55, 10.0, -3.0, 0.45, "white-blue sky with distinct solar corona"},
    {-1.0, -0.32, 10.0, -3.0, 0.45, "CIE standard clear sky, low illuminance turbidity"},
    {-1.0, -0.32, 16.0, -3.0, 0.30, "CIE standard clear sky, polluted atmosphere"},
    {-1.0, -0.15, 16.0, -3.0, 0.30, "cloudless turbid sky with broad solar corona"},
    {-1.0, -0.15, 24.0, -2.8, 0.15, "white-blue turbid sky with broad solar corona"},
}};

// exp(d·π/2) of each type, the indicatrix's constant term.
const std::array<double, 15> kCieExpHalfPi = [] {
  std::array<double, 15> out{};
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = std::exp(kCie[i].d * kHalfPi);
  return out;
}();

}  // namespace

const CieCoefficients& cie_coefficients(int type) {
  if (type < 1 || type > 15)
    throw InputError("CIE standard sky type " + std::to_string(type) + " does not exist (expected 1..15)");
  return kCie[static_cast<std::size_t>(type - 1)];
}

std::string SkyModel::name() const {
  switch (kind) {
    case SkyKind::kUniform: return "uniform";
    case SkyKind::kPaperClear: return "paper-clear";
    case SkyKind::kPaperOvercast: return "paper-overcast";
    case SkyKind::kCie: return "cie:" + std::to_string(cie_type);
    case SkyKind::kPerez: return "perez";
  }
  return "?";
}

double SkyModel::gradation(double cos_theta) const {
  const double c = std::clamp(cos_theta, 0.0, 1.0);
  switch (kind) {
    case SkyKind::kUniform: return 1.0;
    case SkyKind::kPaperOvercast: return (1.0 + 2.0 * c) / 3.0;
    case SkyKind::kPaperClear:
      // exp(-0.32 / c) underflows to 0 well before c reaches 0; c == 0 is the horizon limit.
      return c > 0.0 ? 1.0 - std::exp(-0.32 / c) : 1.0;
    case SkyKind::kCie: {
      const CieCoefficients& k = kCie[static_cast<std::size_t>(cie_type - 1)];
      return c > 0.0 ? 1.0 + k.a * std::exp(k.b / c) : 1.0;  // every b < 0
    }
    case SkyKind::kPerez:
      // Some bins fit b > 0, which grows without bound at the horizon: cos θ is held
      // ≥ 0.01 (θ ≤ 89.4°). Negative radiance, which the fits allow, is held at 0.
      return std::max(0.0, 1.0 + perez.a * std::exp(perez.b / std::max(c, 0.01)));
  }
  return 1.0;
}

double SkyModel::indicatrix(double gamma_rad, double cg) const {
  switch (kind) {
    case SkyKind::kUniform:
    case SkyKind::kPaperOvercast: return 1.0;
    case SkyKind::kPaperClear: return 0.91 + 10.0 * std::exp(-3.0 * gamma_rad) + 0.45 * cg * cg;
    case SkyKind::kCie: {
      const std::size_t i = static_cast<std::size_t>(cie_type - 1);
      const CieCoefficients& k = kCie[i];
      if (k.c == 0.0) return 1.0 + k.e * cg * cg;
      return 1.0 + k.c * (std::exp(k.d * gamma_rad) - kCieExpHalfPi[i]) + k.e * cg * cg;
    }
    case SkyKind::kPerez: return std::max(0.0, 1.0 + perez.c * std::exp(perez.d * gamma_rad) + perez.e * cg * cg);
  }
  return 1.0;
}

double SkyModel::zenith_normalisation(const Vec3& sun) const {
  const double zenith = indicatrix(safe_acos(sun.z)) * gradation(1.0);
  // A Perez sky may be dark at the zenith; it is scaled to DHI, not to Lz, anyway.
  if (kind == SkyKind::kPerez && !(zenith > 0.0)) return 1.0;
  return zenith;
}

double SkyModel::relative_radiance(const Vec3& sky, const Vec3& sun) const {
  const double g = gradation(sky.z);
  if (!depends_on_sun()) return g / gradation(1.0);
  const double cg = std::clamp(glm::dot(sky, sun), -1.0, 1.0);
  return indicatrix(std::acos(cg), cg) * g / zenith_normalisation(sun);
}

SkyModel parse_sky_model(const std::string& text) {
  if (text == "uniform") return {SkyKind::kUniform, 0};
  if (text == "paper-clear" || text == "clear") return {SkyKind::kPaperClear, 0};
  if (text == "paper-overcast" || text == "overcast") return {SkyKind::kPaperOvercast, 0};
  if (text == "cie-clear") return {SkyKind::kCie, 12};
  if (text == "cie-overcast") return {SkyKind::kCie, 1};
  if (text == "perez") return {SkyKind::kPerez, 0};
  if (text.rfind("cie:", 0) == 0) {
    const std::string digits = text.substr(4);
    char* end = nullptr;
    const long type = std::strtol(digits.c_str(), &end, 10);
    if (!digits.empty() && end && *end == '\0' && type >= 1 && type <= 15)
      return {SkyKind::kCie, static_cast<int>(type)};
  }
  std::string names;
  for (const std::string& n : sky_model_names()) names += (names.empty() ? "" : ", ") + n;
  throw InputError("unknown sky model '" + text + "' (expected one of: " + names + ")");
}

std::vector<std::string> sky_model_names() {
  return {"uniform", "paper-clear", "clear", "paper-overcast", "overcast",
          "cie-clear", "cie-overcast", "cie:1 … cie:15", "perez"};
}

}  // namespace skyleaf
