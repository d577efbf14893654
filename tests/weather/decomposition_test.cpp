// Erbs et al. (1982) against pvlib's implementation (scripts/make_erbs_reference.py):
// 660 cases of GHI, sun zenith angle and day of year, each with pvlib's extraterrestrial
// irradiance as input, so only the model is compared.
#include "skyleaf/core/csv_reader.h"
#include "skyleaf/core/math.h"
#include "skyleaf/weather/decomposition.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace skyleaf;

TEST(Decomposition, ErbsAgreesWithPvlib) {
  const auto rows = read_csv_file(test::test_data("erbs_reference.csv"), false);
  ASSERT_EQ(rows.size(), 661u);
  int beams = 0, capped = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto& c = rows[i].cells;
    const double ghi = std::stod(c[0].text), zenith = deg_to_rad(std::stod(c[1].text));
    const double e0 = std::stod(c[3].text), pvlib_dni = std::stod(c[4].text);
    const Decomposition d = erbs_decomposition(ghi, zenith, e0);
    if (pvlib_dni > e0) {
      // Where pvlib asks for more beam than arrives above the atmosphere, skyleaf holds it at E0.
      EXPECT_DOUBLE_EQ(d.dni_w_m2, e0) << "row " << i + 1;
      ++capped;
    } else {
      EXPECT_NEAR(d.dni_w_m2, pvlib_dni, 1e-8 * (1.0 + d.dni_w_m2)) << "row " << i + 1;
      EXPECT_NEAR(d.dhi_w_m2, std::stod(c[5].text), 1e-8 * (1.0 + d.dhi_w_m2)) << "row " << i + 1;
    }
    EXPECT_NEAR(d.clearness_index, std::stod(c[6].text), 1e-11) << "row " << i + 1;
    // Closure: GHI = DHI + DNI cos z, always.
    EXPECT_NEAR(d.dhi_w_m2 + d.dni_w_m2 * std::cos(zenith), ghi, 1e-9 * (1.0 + ghi));
    beams += d.dni_w_m2 > 0.0;
  }
  EXPECT_GT(beams, 300);
  // Only grid points whose GHI is more than the split can put in a beam below E0 (low
  // suns with a large GHI, 140 of 660, none of them a real sky) are held.
  EXPECT_EQ(capped, 140);
}
