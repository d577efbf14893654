#include "skyleaf/sky/sky_radiance.h"

#include <gtest/gtest.h>

namespace skyleaf {
namespace {

TEST(SkyRadiance, TabulatedIndicatrixMatchesTheClosedForm) {
  std::vector<SkyModel> models = {parse_sky_model("paper-clear")};
  for (int t = 1; t <= 15; ++t) models.push_back({SkyKind::kCie, t});
  for (const SkyModel& m : models) {
    const SkyRadiance r(m, {SkyRadiance::term(m, {0, 0, 1}, 1.0)});
    double worst = 0.0, at = 0.0;
    for (int i = 0; i <= 200000; ++i) {
      // Dense near γ = 0, where the exponential is sharpest, and out to γ = π.
      const double gamma = kPi * std::pow(i / 200000.0, 2.0);
      const double exact = m.indicatrix(gamma);
      const double err = std::abs(r.indicatrix(std::cos(gamma)) - exact) / exact;
      if (err > worst) {
        worst = err;
        at = gamma;
      }
    }
    EXPECT_LT(worst, 2e-7) << m.name() << " worst at gamma " << at;
  }
}

TEST(SkyRadiance, AveragedSkyIsTheWeightedSumOfItsInstants) {
  const SkyModel m = parse_sky_model("cie:9");
  const Vec3 s1 = direction_from_zenith_azimuth(0.3, 1.0), s2 = direction_from_zenith_azimuth(1.2, 4.0);
  const SkyRadiance both(m, {SkyRadiance::term(m, s1, 0.25), SkyRadiance::term(m, s2, 0.75)});
  for (double th = 0.0; th < kHalfPi; th += 0.2)
    for (double az = 0.0; az < kTwoPi; az += 0.5) {
      const Vec3 d = direction_from_zenith_azimuth(th, az);
      const double expected = 0.25 * m.relative_radiance(d, s1) + 0.75 * m.relative_radiance(d, s2);
      EXPECT_NEAR(both.radiance(d), expected, 2e-7 * expected);
    }
  EXPECT_EQ(both.radiance({0, 0, -1}), 0.0) << "nothing below the horizon";
}

TEST(SkyRadiance, ModelsWithoutIndicatrixCollapseToOneTerm) {
  const SkyModel m = parse_sky_model("overcast");
  const SkyRadiance r(m, {SkyRadiance::term(m, {0, 0, 1}, 2.0), SkyRadiance::term(m, {1, 0, 0}, 3.0)});
  EXPECT_EQ(r.terms().size(), 1u);
  EXPECT_DOUBLE_EQ(r.radiance({0, 0, 1}), 5.0);
}

}  // namespace
}  // namespace skyleaf
