#include "skyleaf/sky/sky_radiance.h"

#include "skyleaf/sky/perez_sky.h"

#include <gtest/gtest.h>

#include <cmath>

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

TEST(SkyRadiance, OnDemandEntriesAreTheTablesOwnNumbers) {
  // A weather step evaluates its sky at a few thousand nodes and builds no table: the
  // two entries an evaluation needs are made as the table makes them, bit for bit.
  PerezSky perez = perez_sky(180.0, 420.0, deg_to_rad(50.0), 1360.0);
  SkyModel p{SkyKind::kPerez, 0};
  p.perez = perez;
  for (const SkyModel& m : {p, SkyModel{SkyKind::kCie, 12}, parse_sky_model("paper-clear")}) {
    const Vec3 sun = direction_from_zenith_azimuth(deg_to_rad(50.0), 2.0);
    const SkyRadiance filled(m, {SkyRadiance::term(m, sun, 1.0)}, SharpTable::kFilled);
    const SkyRadiance on_demand(m, {SkyRadiance::term(m, sun, 1.0)}, SharpTable::kOnDemand);
    for (int i = 0; i <= 20000; ++i) {
      const double cg = -1.0 + 2.0 * std::pow(i / 20000.0, 0.5);
      ASSERT_EQ(filled.indicatrix(cg), on_demand.indicatrix(cg)) << m.name() << " cos gamma " << cg;
    }
    const Vec3 d = direction_from_zenith_azimuth(0.7, 2.3);
    EXPECT_EQ(filled.radiance(d), on_demand.radiance(d));
    EXPECT_GT(filled.radiance(d), 0.0);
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
