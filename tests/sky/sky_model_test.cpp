#include "skyleaf/sky/sky_model.h"

#include "skyleaf/core/error.h"

#include <gtest/gtest.h>

#include <cmath>

namespace skyleaf {
namespace {

// The paper's eq. 4 written out independently of sky_model.cpp.
double paper_eq4(double theta, double gamma, double z0) {
  auto f = [](double g) { return 0.91 + 10.0 * std::exp(-3.0 * g) + 0.45 * std::cos(g) * std::cos(g); };
  return f(gamma) * (1.0 - std::exp(-0.32 / std::cos(theta))) / (f(z0) * (1.0 - std::exp(-0.32)));
}

TEST(SkyModel, PaperClearIsEquation4) {
  const SkyModel m = parse_sky_model("paper-clear");
  for (double z0_deg : {0.0, 15.0, 45.0, 75.0, 89.0}) {
    const Vec3 sun = direction_from_zenith_azimuth(deg_to_rad(z0_deg), deg_to_rad(180.0));
    for (double th_deg = 0.0; th_deg < 89.5; th_deg += 7.3) {
      for (double az_deg = 0.0; az_deg < 360.0; az_deg += 31.0) {
        const Vec3 d = direction_from_zenith_azimuth(deg_to_rad(th_deg), deg_to_rad(az_deg));
        const double gamma = std::acos(std::clamp(glm::dot(d, sun), -1.0, 1.0));
        const double expected = paper_eq4(deg_to_rad(th_deg), gamma, deg_to_rad(z0_deg));
        EXPECT_NEAR(m.relative_radiance(d, sun), expected, 1e-12 * expected) << th_deg << " " << az_deg;
      }
    }
  }
}

TEST(SkyModel, CieClearEqualsPaperToRounding) {
  // CIE type 12's constant 1 − 10·exp(−3π/2) = 0.91012 is the paper's 0.91 rounded.
  const SkyModel cie = parse_sky_model("cie-clear");
  const SkyModel paper = parse_sky_model("paper-clear");
  EXPECT_EQ(cie.name(), "cie:12");
  double worst = 0.0;
  for (double z0_deg = 0.0; z0_deg <= 90.0; z0_deg += 10.0) {
    const Vec3 sun = direction_from_zenith_azimuth(deg_to_rad(z0_deg), 0.3);
    for (double th_deg = 0.0; th_deg <= 90.0; th_deg += 5.0)
      for (double az_deg = 0.0; az_deg < 360.0; az_deg += 20.0) {
        const Vec3 d = direction_from_zenith_azimuth(deg_to_rad(th_deg), deg_to_rad(az_deg));
        const double a = cie.relative_radiance(d, sun), b = paper.relative_radiance(d, sun);
        worst = std::max(worst, std::abs(a - b) / b);
      }
  }
  EXPECT_LT(worst, 2.5e-4) << "CIE 12 vs paper eq. 4, worst relative difference " << worst;
}

TEST(SkyModel, CieTableMatchesTheStandard) {
  // Spot checks against CIE S 011/E:2003 table 1.
  EXPECT_EQ(cie_coefficients(1).a, 4.0);
  EXPECT_EQ(cie_coefficients(1).b, -0.7);
  EXPECT_EQ(cie_coefficients(7).e, 0.30);
  EXPECT_EQ(cie_coefficients(12).b, -0.32);
  EXPECT_EQ(cie_coefficients(13).c, 16.0);
  EXPECT_EQ(cie_coefficients(15).c, 24.0);
  EXPECT_EQ(cie_coefficients(15).d, -2.8);
  EXPECT_THROW(cie_coefficients(0), InputError);
  EXPECT_THROW(cie_coefficients(16), InputError);
}

TEST(SkyModel, ZenithIsOneForEverySunAndModel) {
  std::vector<SkyModel> models = {parse_sky_model("uniform"), parse_sky_model("paper-clear"),
                                  parse_sky_model("paper-overcast")};
  for (int t = 1; t <= 15; ++t) models.push_back({SkyKind::kCie, t});
  for (const SkyModel& m : models)
    for (double z0_deg : {0.0, 30.0, 89.9, 90.0, 120.0, 180.0}) {
      const Vec3 sun = direction_from_zenith_azimuth(deg_to_rad(z0_deg), 1.0);
      EXPECT_NEAR(m.relative_radiance({0, 0, 1}, sun), 1.0, 1e-14) << m.name() << " sun " << z0_deg;
    }
}

TEST(SkyModel, UniformAndOvercastAreAnalytic) {
  const SkyModel u = parse_sky_model("uniform"), o = parse_sky_model("overcast");
  const Vec3 sun{0, 0, 1};
  for (double th = 0.0; th <= kHalfPi; th += 0.1) {
    const Vec3 d = direction_from_zenith_azimuth(th, 2.0);
    EXPECT_DOUBLE_EQ(u.relative_radiance(d, sun), 1.0);
    EXPECT_NEAR(o.relative_radiance(d, sun), (1.0 + 2.0 * std::cos(th)) / 3.0, 1e-15);
  }
}

TEST(SkyModel, FiniteEverywhereIncludingHorizonAndSunBelow) {
  std::vector<SkyModel> models = {parse_sky_model("uniform"), parse_sky_model("paper-clear"),
                                  parse_sky_model("paper-overcast")};
  for (int t = 1; t <= 15; ++t) models.push_back({SkyKind::kCie, t});
  const double suns[] = {0.0, 1e-9, 45.0, 89.99, 90.0, 90.01, 135.0, 180.0};
  // Sky points at the zenith, on the horizon (cos θ = 0 exactly, and a rounding
  // negative), just below it, and at the sun itself.
  for (const SkyModel& m : models)
    for (double z0_deg : suns) {
      const Vec3 sun = direction_from_zenith_azimuth(deg_to_rad(z0_deg), 0.7);
      std::vector<Vec3> points = {{0, 0, 1}, {1, 0, 0}, {0, -1, 0}, {1, 0, -1e-17}, {0.6, 0.8, 6e-17}, sun};
      for (double th = 0.0; th <= 90.0; th += 2.5)
        for (double az = 0.0; az < 360.0; az += 15.0)
          points.push_back(direction_from_zenith_azimuth(deg_to_rad(th), deg_to_rad(az)));
      for (const Vec3& d : points) {
        const double l = m.relative_radiance(d, sun);
        ASSERT_TRUE(std::isfinite(l) && l >= 0.0) << m.name() << " sun " << z0_deg << " point " << d.x << "," << d.y
                                                  << "," << d.z << " -> " << l;
      }
    }
}

TEST(SkyModel, ParsesNamesAndRejectsOthers) {
  EXPECT_EQ(parse_sky_model("cie:7").cie_type, 7);
  EXPECT_EQ(parse_sky_model("cie-overcast").cie_type, 1);
  EXPECT_EQ(parse_sky_model("overcast").kind, SkyKind::kPaperOvercast);
  for (const char* bad : {"cie:0", "cie:16", "cie:", "cie:3x", "sunny", ""}) {
    try {
      parse_sky_model(bad);
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("expected one of"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace skyleaf
