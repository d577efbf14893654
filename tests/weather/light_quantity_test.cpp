// PAR and photons from shortwave: the Spitters et al. (1986) diffuse share of PAR
// against pvlib's diffuse_par_spitters (scripts/make_spitters_reference.py), and the
// per-step factors, which move PAR between sky and sun without changing its total.
#include "skyleaf/core/csv_reader.h"
#include "skyleaf/core/error.h"
#include "skyleaf/core/math.h"
#include "skyleaf/weather/light_quantity.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <string>

using namespace skyleaf;

TEST(LightQuantity, SpittersAgreesWithPvlib) {
  const auto rows = read_csv_file(test::test_data("spitters_reference.csv"), false);
  ASSERT_EQ(rows.size(), 81u);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto& c = rows[i].cells;
    const double zenith = deg_to_rad(std::stod(c[0].text)), kd = std::stod(c[1].text);
    EXPECT_NEAR(spitters_diffuse_par_fraction(kd, zenith), std::stod(c[2].text), 1e-12) << "row " << i + 1;
  }
}

TEST(LightQuantity, StepFactorsKeepHalfOfTheGlobalAndEnrichTheSky) {
  for (double zenith_deg : {5.0, 30.0, 60.0, 85.0})
    for (double dhi : {20.0, 100.0, 300.0})
      for (double beam : {10.0, 200.0, 700.0}) {
        const ParFactors f = step_par_factors(dhi, beam, deg_to_rad(zenith_deg));
        EXPECT_NEAR(f.sky * dhi + f.sun * beam, 0.5 * (dhi + beam), 1e-12 * (dhi + beam));
        EXPECT_GE(f.sky, 0.5 - 1e-12);  // diffuse light is richer in PAR
        EXPECT_LE(f.sun, 0.5 + 1e-12);
        EXPECT_GT(f.sun, 0.0);
        EXPECT_EQ(f.ground, 0.5);
      }
  // One part alone: 0.50 of it.
  EXPECT_EQ(step_par_factors(100.0, 0.0, 0.5).sky, 0.5);
  EXPECT_EQ(step_par_factors(0.0, 100.0, 0.5).sun, 0.5);
  EXPECT_DOUBLE_EQ(in_quantity(LightQuantity::kPpfd, 10.0, 0.5), 10.0 * 0.5 * 4.57);
  EXPECT_EQ(in_quantity(LightQuantity::kShortwave, 10.0, 0.5), 10.0);
  EXPECT_THROW(parse_light_quantity("lux"), InputError);
}
