#include "skyleaf/sky/clear_sky.h"

#include "skyleaf/core/math.h"

#include <algorithm>
#include <cmath>

namespace skyleaf {

double extraterrestrial_irradiance_w_m2(double day_of_year) {
  const double b = kTwoPi * (day_of_year - 1.0) / 365.0;
  return 1367.0 * (1.00011 + 0.034221 * std::cos(b) + 0.00128 * std::sin(b) +
                   0.000719 * std::cos(2.0 * b) + 0.000077 * std::sin(2.0 * b));
}

double relative_airmass_kasten_young(double zenith_deg) {
  const double z = std::min(zenith_deg, 90.0);
  return 1.0 / (std::cos(deg_to_rad(z)) + 0.50572 * std::pow(96.07995 - z, -1.6364));
}

ClearSkyIrradiance bird_clear_sky(double zenith_rad, double pressure_pa, double dni_extra_w_m2,
                                  const BirdAtmosphere& a) {
  ClearSkyIrradiance out;
  const double zenith_deg = rad_to_deg(zenith_rad);
  if (!(zenith_deg < 90.0)) return out;
  const double am = relative_airmass_kasten_young(zenith_deg);
  const double am_p = am * pressure_pa / 101325.0;

  // The Rayleigh fit turns non-physical (transmittance > 1) for am_p above ~29, i.e.
  // within about a degree of the horizon; a transmittance never exceeds 1.
  const double t_rayleigh =
      std::min(1.0, std::exp(-0.0903 * std::pow(am_p, 0.84) * (1.0 + am_p - std::pow(am_p, 1.01))));
  const double am_o3 = a.ozone_cm * am;
  const double t_ozone = 1.0 - 0.1611 * am_o3 * std::pow(1.0 + 139.48 * am_o3, -0.3034) -
                         0.002715 * am_o3 / (1.0 + 0.044 * am_o3 + 0.0003 * am_o3 * am_o3);
  const double t_gases = std::exp(-0.0127 * std::pow(am_p, 0.26));
  const double am_h2o = am * a.precipitable_water_cm;
  const double t_water =
      1.0 - 2.4959 * am_h2o / (std::pow(1.0 + 79.034 * am_h2o, 0.6828) + 6.385 * am_h2o);
  // Broadband aerosol optical depth (Bird & Hulstrom 1980).
  const double tau = 0.27583 * a.aod_380nm + 0.35 * a.aod_500nm;
  const double t_aerosol =
      std::exp(-std::pow(tau, 0.873) * (1.0 + tau - std::pow(tau, 0.7088)) * std::pow(am, 0.9108));
  const double t_aa = 1.0 - 0.1 * (1.0 - am + std::pow(am, 1.06)) * (1.0 - t_aerosol);
  const double rs = 0.0685 + (1.0 - a.asymmetry) * (1.0 - t_aerosol / t_aa);

  const double dni = 0.9662 * dni_extra_w_m2 * t_aerosol * t_water * t_gases * t_ozone * t_rayleigh;
  const double cos_z = std::cos(zenith_rad);
  const double direct_h = dni * cos_z;
  const double scattered = dni_extra_w_m2 * cos_z * 0.79 * t_ozone * t_gases * t_water * t_aa *
                           (0.5 * (1.0 - t_rayleigh) + a.asymmetry * (1.0 - t_aerosol / t_aa)) /
                           (1.0 - am + std::pow(am, 1.02));
  const double ghi = (direct_h + scattered) / (1.0 - a.ground_albedo * rs);
  out.dni_w_m2 = std::max(0.0, dni);
  out.ghi_w_m2 = std::max(0.0, ghi);
  out.dhi_w_m2 = std::max(0.0, ghi - direct_h);
  if (!std::isfinite(out.dni_w_m2) || !std::isfinite(out.dhi_w_m2)) out = {};
  return out;
}

}  // namespace skyleaf
