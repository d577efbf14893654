#pragma once
/// Clear-sky irradiance: the Bird & Hulstrom model (R. E. Bird, R. L. Hulstrom,
/// "A simplified clear sky model for direct and diffuse insolation on horizontal
/// surfaces", SERI/TR-642-761, 1981), in the form pvlib.clearsky.bird implements.

namespace skyleaf {

/// Atmosphere of the Bird model. Defaults are the model's usual mid-latitude values.
struct BirdAtmosphere {
  double aod_380nm = 0.15;            ///< aerosol optical depth at 380 nm
  double aod_500nm = 0.10;            ///< aerosol optical depth at 500 nm
  double precipitable_water_cm = 1.5;
  double ozone_cm = 0.3;
  double asymmetry = 0.85;            ///< aerosol forward-scattering ratio
  double ground_albedo = 0.2;         ///< for the multiple-reflection term
};

/// Irradiances of a clear sky, W m⁻².
struct ClearSkyIrradiance {
  double dni_w_m2 = 0.0;  ///< direct normal
  double dhi_w_m2 = 0.0;  ///< diffuse horizontal
  double ghi_w_m2 = 0.0;  ///< global horizontal = DHI + DNI cos z
};

/// Extraterrestrial normal irradiance on a day of the year (Spencer 1971, with a
/// solar constant of 1367 W m⁻²).
double extraterrestrial_irradiance_w_m2(double day_of_year);

/// Relative optical air mass (Kasten & Young 1989); zenith in degrees < 90.
double relative_airmass_kasten_young(double zenith_deg);

/// Bird clear-sky irradiance for an apparent sun zenith angle (radians), a pressure
/// (Pa) and an extraterrestrial irradiance. Zero when the sun is at or below the
/// horizon. Never NaN or negative.
ClearSkyIrradiance bird_clear_sky(double zenith_rad, double pressure_pa, double dni_extra_w_m2,
                                  const BirdAtmosphere& atmosphere = {});

}  // namespace skyleaf
