#pragma once
/// Splitting measured irradiance when a weather source gives less than GHI, DNI and DHI.
/// Erbs, Klein & Duffie (1982), Solar Energy 28(4):293–302, eq. 1: the diffuse fraction
/// of GHI from the clearness index kt = GHI / (E0 · cos z), with pvlib's guards so the
/// two agree (tests/weather/decomposition_test.cpp): cos z held ≥ 0.065 in kt, kt held
/// in [0, 1], and no beam beyond 87° or where the split would make it negative. Beyond
/// pvlib, the beam is held at the extraterrestrial E0 (the rest of GHI diffuse), which
/// 1/cos z near the horizon can otherwise exceed.
namespace skyleaf {

struct Decomposition {
  double dni_w_m2 = 0.0, dhi_w_m2 = 0.0;
  double clearness_index = 0.0;  ///< kt
};

/// GHI (W m⁻², ≥ 0) into DNI and DHI for a sun at `zenith_rad` and extraterrestrial
/// normal irradiance `extraterrestrial_w_m2`.
Decomposition erbs_decomposition(double ghi_w_m2, double zenith_rad, double extraterrestrial_w_m2);

}  // namespace skyleaf
