#include "skyleaf/sky/hemisphere_integral.h"

#include "skyleaf/sky/sky_model.h"

#include <gtest/gtest.h>

namespace skyleaf {
namespace {

TEST(HemisphereIntegral, UniformAndOvercastAreAnalytic) {
  const Vec3 sun = direction_from_zenith_azimuth(0.4, 1.0);
  EXPECT_NEAR(horizontal_integral([](const Vec3&) { return 1.0; }, sun), kPi, 1e-13);
  // ∫ (1 + 2 cos θ)/3 cos θ dω = (π + 4π/3)/3 = 7π/9.
  EXPECT_NEAR(horizontal_integral([](const Vec3& d) { return (1.0 + 2.0 * d.z) / 3.0; }, sun), 7.0 * kPi / 9.0, 1e-13);
}

TEST(HemisphereIntegral, QuadraticAboutTheSunIsAnalytic) {
  // ∫ (ω·s)² cos θ dω = (π/4) sin²α + (π/2) cos²α for s at zenith angle α.
  for (double alpha : {0.0, 0.3, 1.2, kHalfPi, 2.0}) {
    const Vec3 s = direction_from_zenith_azimuth(alpha, 0.9);
    const double expected = 0.25 * kPi * std::sin(alpha) * std::sin(alpha) + 0.5 * kPi * std::cos(alpha) * std::cos(alpha);
    const double got = horizontal_integral([&](const Vec3& d) { return glm::dot(d, s) * glm::dot(d, s); }, s);
    EXPECT_NEAR(got, expected, 1e-12) << "alpha " << alpha;
  }
}

TEST(HemisphereIntegral, SkyModelsAreConvergedAtOrderOne) {
  std::vector<SkyModel> models = {parse_sky_model("paper-clear")};
  for (int t = 1; t <= 15; ++t) models.push_back({SkyKind::kCie, t});
  for (const SkyModel& m : models)
    for (double z0_deg : {0.0, 20.0, 60.0, 85.0, 89.9, 95.0}) {
      const Vec3 sun = direction_from_zenith_azimuth(deg_to_rad(z0_deg), 2.5);
      auto l = [&](const Vec3& d) { return m.relative_radiance(d, sun); };
      const double a = horizontal_integral(l, sun, 1), b = horizontal_integral(l, sun, 3);
      EXPECT_NEAR(a, b, 5e-9 * b) << m.name() << " sun zenith " << z0_deg;
    }
}

}  // namespace
}  // namespace skyleaf
