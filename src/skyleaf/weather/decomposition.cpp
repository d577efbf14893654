#include "skyleaf/weather/decomposition.h"

#include "skyleaf/core/error.h"
#include "skyleaf/core/math.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>

namespace skyleaf {

namespace {

constexpr double kDirint[6][6][7][5] = {
#include "dirint_coefficients.inc"
};

// DISC's own extraterrestrial irradiance: 1370 W m-2 with Spencer's (1971) distance.
double disc_extraterrestrial(int day_of_year) {
  const double b = kTwoPi * (day_of_year - 1) / 365.0;
  return 1370.0 * (1.00011 + 0.034221 * std::cos(b) + 0.00128 * std::sin(b) + 0.000719 * std::cos(2.0 * b) +
                   7.7e-05 * std::sin(2.0 * b));
}

struct Disc {
  double dni_w_m2 = 0.0, kt = 0.0, air_mass = 0.0;
};

// Maxwell's DISC with pvlib's guards (cos z ≥ 0.065 in kt, kt ≤ 1, air mass ≤ 12, no
// beam beyond 87°); the sun at or below the horizon has no air mass.
std::optional<Disc> disc(const DirintStep& s) {
  const double z_deg = rad_to_deg(s.zenith_rad);
  if (!(z_deg < 90.0)) return std::nullopt;
  Disc d;
  const double e0 = disc_extraterrestrial(s.day_of_year);
  d.kt = std::clamp(s.ghi_w_m2 / (e0 * std::max(std::cos(s.zenith_rad), 0.065)), 0.0, 1.0);
  const double relative = 1.0 / (std::cos(s.zenith_rad) + 0.15 * std::pow(93.885 - z_deg, -1.253));  // Kasten 1966
  const double am = std::min(relative * s.pressure_pa / 101325.0, 12.0);
  d.air_mass = am;
  const double kt = d.kt;
  const bool cloudy = kt <= 0.6;
  const double a = cloudy ? 0.512 + kt * (-1.56 + kt * (2.286 - 2.222 * kt)) : -5.743 + kt * (21.77 + kt * (-27.49 + 11.56 * kt));
  const double b = cloudy ? 0.37 + 0.962 * kt : 41.4 + kt * (-118.5 + kt * (66.05 + 31.9 * kt));
  const double c = cloudy ? -0.28 + kt * (0.932 - 2.048 * kt) : -47.01 + kt * (184.2 + kt * (-222.0 + 73.81 * kt));
  const double knc = 0.866 + am * (-0.122 + am * (0.0121 + am * (-0.000653 + 1.4e-05 * am)));
  d.dni_w_m2 = (knc - (a + b * std::exp(c * am))) * e0;
  if (z_deg > 87.0 || s.ghi_w_m2 < 0.0 || d.dni_w_m2 < 0.0) d.dni_w_m2 = 0.0;
  return d;
}

int bin_of(double v, std::initializer_list<double> upper) {
  int i = 0;
  for (double u : upper) {
    if (v < u) return i;
    ++i;
  }
  return i;
}

}  // namespace

DecompositionModel parse_decomposition_model(const std::string& text) {
  if (text == "erbs") return DecompositionModel::kErbs;
  if (text == "dirint") return DecompositionModel::kDirint;
  throw InputError("--decomposition '" + text + "': expected erbs or dirint");
}

double pressure_at_elevation_pa(double elevation_m) {
  return 100.0 * std::pow((44331.514 - elevation_m) / 11880.516, 1.0 / 0.1902632);
}

std::optional<double> dirint_kt_prime(const DirintStep& s) {
  const std::optional<Disc> d = disc(s);
  if (!d) return std::nullopt;
  return std::clamp(d->kt / (1.031 * std::exp(-1.4 / (0.9 + 9.4 / d->air_mass)) + 0.1), 0.0, 1.0);
}

Decomposition dirint_decomposition(const DirintStep& s, std::optional<double> before, std::optional<double> after,
                                   double extraterrestrial) {
  Decomposition out;
  out.dhi_w_m2 = s.ghi_w_m2;
  const std::optional<Disc> d = disc(s);
  const std::optional<double> kt_prime = dirint_kt_prime(s);
  if (!d || !kt_prime) return out;
  out.clearness_index = d->kt;
  double delta = -1.0;  // unknown: no neighbour
  if (before && after) delta = 0.5 * (std::abs(*kt_prime - *before) + std::abs(*kt_prime - *after));
  else if (before) delta = std::abs(*kt_prime - *before);
  else if (after) delta = std::abs(*kt_prime - *after);
  const int kt_bin = std::min(5, bin_of(*kt_prime, {0.24, 0.4, 0.56, 0.7, 0.8}));
  const int z_bin = bin_of(rad_to_deg(s.zenith_rad), {25.0, 40.0, 55.0, 70.0, 80.0});
  const int delta_bin = delta < 0.0 ? 6 : std::min(5, bin_of(delta, {0.015, 0.035, 0.07, 0.15, 0.3}));
  const int w_bin = s.dew_point_c ? bin_of(std::exp(0.07 * *s.dew_point_c - 0.075), {1.0, 2.0, 3.0}) : 4;
  const double cos_z = std::cos(s.zenith_rad);
  out.dni_w_m2 = d->dni_w_m2 * kDirint[kt_bin][z_bin][delta_bin][w_bin];
  out.dni_w_m2 = std::min({out.dni_w_m2, extraterrestrial, s.ghi_w_m2 / std::max(cos_z, 1e-9)});
  out.dhi_w_m2 = std::max(0.0, s.ghi_w_m2 - out.dni_w_m2 * cos_z);
  return out;
}

Decomposition erbs_decomposition(double ghi, double zenith_rad, double extraterrestrial) {
  Decomposition d;
  const double cos_z = std::cos(zenith_rad);
  d.clearness_index = std::clamp(ghi / (extraterrestrial * std::max(cos_z, 0.065)), 0.0, 1.0);
  const double kt = d.clearness_index;
  double fraction = 1.0 - 0.09 * kt;
  if (kt > 0.22 && kt <= 0.8)
    fraction = 0.9511 - 0.1604 * kt + 4.388 * kt * kt - 16.638 * kt * kt * kt + 12.336 * kt * kt * kt * kt;
  else if (kt > 0.8)
    fraction = 0.165;
  d.dhi_w_m2 = fraction * ghi;
  d.dni_w_m2 = (ghi - d.dhi_w_m2) / cos_z;
  if (rad_to_deg(zenith_rad) > 87.0 || ghi < 0.0 || !(d.dni_w_m2 >= 0.0)) {
    d.dni_w_m2 = 0.0;
    d.dhi_w_m2 = ghi;  // closure: all of GHI is diffuse
  } else if (d.dni_w_m2 > extraterrestrial) {
    // Near the horizon 1/cos z can ask for more beam than arrives above the
    // atmosphere: the beam is held at E0 and the rest of GHI is diffuse (closure kept).
    d.dni_w_m2 = extraterrestrial;
    d.dhi_w_m2 = ghi - extraterrestrial * cos_z;
  }
  return d;
}

}  // namespace skyleaf
