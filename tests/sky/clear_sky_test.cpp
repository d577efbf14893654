#include "skyleaf/sky/clear_sky.h"

#include "skyleaf/core/math.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <sstream>

namespace skyleaf {
namespace {

TEST(ClearSky, MatchesPvlibBird) {
  // tests/data/bird_reference.csv: pvlib.clearsky.bird (scripts/make_bird_reference.py).
  std::istringstream in(test::read_file(test::test_data("bird_reference.csv")));
  std::string line;
  int rows = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 'z') continue;
    double v[8];
    std::istringstream row(line);
    for (double& x : v) {
      std::string cell;
      std::getline(row, cell, ',');
      x = std::stod(cell);
    }
    const double zenith = v[0], doy = v[1], pressure = v[2], extra = v[3], am = v[4];
    EXPECT_NEAR(extraterrestrial_irradiance_w_m2(doy), extra, 1e-9 * extra);
    EXPECT_NEAR(relative_airmass_kasten_young(zenith), am, 1e-12 * am);
    const ClearSkyIrradiance irr = bird_clear_sky(deg_to_rad(zenith), pressure, extra);
    if (zenith > 89.0) {
      // pvlib's Rayleigh fit exceeds a transmittance of 1 there; skyleaf caps it.
      EXPECT_LE(irr.dni_w_m2, v[5]);
      EXPECT_GE(irr.dhi_w_m2, 0.0);
      continue;
    }
    ++rows;
    EXPECT_NEAR(irr.dni_w_m2, v[5], 1e-9 * std::max(1.0, v[5])) << line;
    EXPECT_NEAR(irr.dhi_w_m2, v[6], 1e-9 * std::max(1.0, v[6])) << line;
    EXPECT_NEAR(irr.ghi_w_m2, v[7], 1e-9 * std::max(1.0, v[7])) << line;
  }
  EXPECT_GE(rows, 40);
}

TEST(ClearSky, DarkAtAndBelowTheHorizonAndNeverNegative) {
  for (double z_deg : {90.0, 90.5, 120.0, 180.0}) {
    const ClearSkyIrradiance irr = bird_clear_sky(deg_to_rad(z_deg), 101325.0, 1367.0);
    EXPECT_EQ(irr.dni_w_m2, 0.0);
    EXPECT_EQ(irr.dhi_w_m2, 0.0);
    EXPECT_EQ(irr.ghi_w_m2, 0.0);
  }
  double previous_ghi = 2000.0;
  for (double z_deg = 0.0; z_deg < 90.0; z_deg += 0.01) {
    const ClearSkyIrradiance irr = bird_clear_sky(deg_to_rad(z_deg), 101325.0, 1367.0);
    ASSERT_TRUE(std::isfinite(irr.dni_w_m2) && std::isfinite(irr.dhi_w_m2));
    ASSERT_GE(irr.dni_w_m2, 0.0);
    ASSERT_GE(irr.dhi_w_m2, 0.0);
    ASSERT_LE(irr.ghi_w_m2, previous_ghi + 1e-9) << "GHI must fall as the sun sinks, zenith " << z_deg;
    previous_ghi = irr.ghi_w_m2;
  }
}

}  // namespace
}  // namespace skyleaf
