#include "skyleaf/sky/perez_sky.h"

#include "skyleaf/core/error.h"
#include "skyleaf/core/math.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace skyleaf {

namespace {

// Perez, Seals & Michalsky 1993, table 1: per ε bin, a1 a2 a3 a4, b1 … b4, c1 … c4,
// d1 … d4, e1 … e4, where x = x1 + x2·Z + Δ·(x3 + x4·Z) (Z in radians), except c and
// d of bin 1 (eqs. 7 and 8 of the paper, see perez_sky()).
constexpr std::array<std::array<double, 20>, 8> kCoefficients = {{
    {1.3525, -0.2576, -0.2690, -1.4366, -0.7670, 0.0007, 1.2734, -0.1233, 2.8000, 0.6004, 1.2375, 1.0000,
     1.8734, 0.6297, 0.9738, 0.2809, 0.0356, -0.1246, -0.5718, 0.9938},
    {-1.2219, -0.7730, 1.4148, 1.1016, -0.2054, 0.0367, -3.9128, 0.9156, 6.9750, 0.1774, 6.4477, -0.1239,
     -1.5798, -0.5081, -1.7812, 0.1080, 0.2624, 0.0672, -0.2190, -0.4285},
    {-1.1000, -0.2515, 0.8952, 0.0156, 0.2782, -0.1812, -4.5000, 1.1766, 24.7219, -13.0812, -37.7000, 34.8438,
     -5.0000, 1.5218, 3.9229, -2.6204, -0.0156, 0.1597, 0.4199, -0.5562},
    {-0.5484, -0.6654, -0.2672, 0.7117, 0.7234, -0.6219, -5.6812, 2.6297, 33.3389, -18.3000, -62.2500, 52.0781,
     -3.5000, 0.0016, 1.1477, 0.1062, 0.4659, -0.3296, -0.0876, -0.0329},
    {-0.6000, -0.3566, -2.5000, 2.3250, 0.2937, 0.0496, -5.6812, 1.8415, 21.0000, -4.7656, -21.5906, 7.2492,
     -3.5000, -0.1554, 1.4062, 0.3988, 0.0032, 0.0766, -0.0656, -0.1294},
    {-1.0156, -0.3670, 1.0078, 1.4051, 0.2875, -0.5328, -3.8500, 3.3750, 14.0000, -0.9999, -7.1406, 7.5469,
     -3.4000, -0.1078, -1.0750, 1.5702, -0.0672, 0.4016, 0.3017, -0.4844},
    {-1.0000, 0.0211, 0.5025, -0.5119, -0.3000, 0.1922, 0.7023, -1.6317, 19.0000, -5.0000, 1.2438, -1.9094,
     -4.0000, 0.0250, 0.3844, 0.2656, 1.0468, -0.3788, -2.4517, 1.4656},
    {-1.0500, 0.0289, 0.4260, 0.3590, -0.3250, 0.1156, 0.7781, 0.0025, 31.0625, -14.5000, -46.1148, 55.3750,
     -7.2312, 0.4050, 13.3500, 0.6234, 1.5000, -0.6426, 1.8564, 0.5636},
}};

// Upper bounds of the ε bins (Perez et al. 1990, table 1).
constexpr std::array<double, 7> kBinUpper = {1.065, 1.230, 1.500, 1.950, 2.800, 4.500, 6.200};

// Perez et al. 1990, eq. 1: κ = 1.041 for Z in radians.
constexpr double kKappa = 1.041;

}  // namespace

double kasten_air_mass(double sun_zenith_rad) {
  return 1.0 / (std::cos(sun_zenith_rad) + 0.15 * std::pow(93.885 - rad_to_deg(sun_zenith_rad), -1.253));
}

PerezSky perez_sky(double dhi_w_m2, double dni_w_m2, double sun_zenith_rad, double extraterrestrial_w_m2) {
  if (!(dhi_w_m2 > 0.0) || !(dni_w_m2 >= 0.0) || !std::isfinite(dhi_w_m2 + dni_w_m2) || !(extraterrestrial_w_m2 > 0.0))
    throw InputError("Perez sky: needs DHI > 0 and DNI ≥ 0 W/m2 (got DHI " + std::to_string(dhi_w_m2) + ", DNI " +
                     std::to_string(dni_w_m2) + ")");
  const double z = std::clamp(sun_zenith_rad, deg_to_rad(3.0), deg_to_rad(90.0));
  const double z3 = z * z * z;
  PerezSky s;
  s.clearness = std::min(((dhi_w_m2 + dni_w_m2) / dhi_w_m2 + kKappa * z3) / (1.0 + kKappa * z3), 11.9);
  s.brightness = std::max(dhi_w_m2 * kasten_air_mass(z) / extraterrestrial_w_m2, 0.01);
  s.bin = 1 + static_cast<int>(std::upper_bound(kBinUpper.begin(), kBinUpper.end(), s.clearness) - kBinUpper.begin());
  // Radiance's floor on Δ in the intermediate bins keeps their fits within their data.
  if (s.clearness > 1.065 && s.clearness < 2.8) s.brightness = std::max(s.brightness, 0.2);
  const auto& k = kCoefficients[static_cast<std::size_t>(s.bin - 1)];
  const double delta = s.brightness;
  const auto fit = [&](int i) { return k[i] + k[i + 1] * z + delta * (k[i + 2] + k[i + 3] * z); };
  s.a = fit(0);
  s.b = fit(4);
  s.e = fit(16);
  if (s.bin == 1) {
    s.c = std::exp(std::pow(delta * (k[8] + k[9] * z), k[10])) - k[11];
    s.d = -std::exp(delta * (k[12] + k[13] * z)) + k[14] + delta * k[15];
  } else {
    s.c = fit(8);
    s.d = fit(12);
  }
  return s;
}

}  // namespace skyleaf
