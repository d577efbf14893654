// Erbs et al. (1982) against pvlib's implementation (scripts/make_erbs_reference.py):
// 660 cases of GHI, sun zenith angle and day of year, each with pvlib's extraterrestrial
// irradiance as input, so only the model is compared.
#include "skyleaf/core/csv_reader.h"
#include "skyleaf/core/math.h"
#include "skyleaf/weather/decomposition.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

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

TEST(Decomposition, DirintAgreesWithPvlib) {
  // Four contiguous runs of 120 Chicago hours (scripts/make_dirint_reference.py): each
  // hour's Δkt' from its neighbours in the run, with the file's dew point and without.
  const auto rows = read_csv_file(test::test_data("dirint_reference.csv"), false);
  ASSERT_EQ(rows.size(), 481u);
  std::vector<DirintStep> steps;
  std::vector<int> run;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto& c = rows[i].cells;
    DirintStep s;
    s.ghi_w_m2 = std::stod(c[1].text);
    s.zenith_rad = deg_to_rad(std::stod(c[2].text));
    s.day_of_year = std::stoi(c[3].text);
    s.pressure_pa = std::stod(c[4].text);
    s.dew_point_c = std::stod(c[5].text);
    steps.push_back(s);
    run.push_back(std::stoi(c[0].text));
  }
  int compared = 0, beams = 0, held = 0;
  for (int with_dew = 0; with_dew < 2; ++with_dew)
    for (std::size_t i = 0; i < steps.size(); ++i) {
      DirintStep s = steps[i];
      if (!with_dew) s.dew_point_c.reset();
      const auto kt = [&](std::size_t j) { return run[j] == run[i] ? dirint_kt_prime(steps[j]) : std::nullopt; };
      const std::optional<double> before = i > 0 ? kt(i - 1) : std::nullopt;
      const std::optional<double> after = i + 1 < steps.size() ? kt(i + 1) : std::nullopt;
      const Decomposition d = dirint_decomposition(s, before, after, 1412.0);
      const std::string cell = rows[i + 1].cells[with_dew ? 6 : 7].text;
      // pvlib gives NaN with the sun down, and where an hour has no neighbour up.
      if (cell == "nan") {
        EXPECT_EQ(d.dni_w_m2, 0.0) << "row " << i + 2;
        continue;
      }
      const double pvlib_dni = std::stod(cell), cos_z = std::cos(s.zenith_rad);
      EXPECT_NEAR(d.dhi_w_m2 + d.dni_w_m2 * cos_z, s.ghi_w_m2, 1e-9 * (1.0 + s.ghi_w_m2));
      EXPECT_GE(d.dhi_w_m2, 0.0);
      if (pvlib_dni * cos_z > s.ghi_w_m2) {
        // More beam than GHI holds (low suns): all of GHI direct.
        EXPECT_NEAR(d.dni_w_m2 * cos_z, s.ghi_w_m2, 1e-9 * s.ghi_w_m2) << "row " << i + 2;
        ++held;
        continue;
      }
      EXPECT_NEAR(d.dni_w_m2, pvlib_dni, 1e-8 * (1.0 + pvlib_dni)) << "row " << i + 2 << (with_dew ? " dew" : "");
      ++compared;
      beams += pvlib_dni > 1.0;
    }
  std::printf("DIRINT against pvlib: %d hours compared (%d with a beam), %d held at GHI\n", compared, beams, held);
  EXPECT_GT(compared, 400);
  EXPECT_GT(beams, 150);
  EXPECT_EQ(parse_decomposition_model("dirint"), DecompositionModel::kDirint);
}
