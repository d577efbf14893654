#include "skyleaf/sky/sky_timeline.h"

#include "skyleaf/core/error.h"
#include "skyleaf/sky/sky.h"

#include <gtest/gtest.h>

namespace skyleaf {
namespace {

SkyConditions span(double lat, double lon, const char* from, const char* to, int steps, bool relative = false) {
  SkyConditions c;
  c.model = parse_sky_model("cie:12");
  c.relative = relative;
  c.site = {lat, lon, 0.0};
  c.timing = SunTiming::kSpan;
  c.from = parse_utc_time(from);
  c.to = parse_utc_time(to);
  c.steps = steps;
  return c;
}

TEST(SkyTimeline, MidpointStepsWithEqualWeights) {
  const std::vector<SkyInstant> t = sky_timeline(span(52, 5, "2026-06-21T08:00Z", "2026-06-21T10:00Z", 4));
  ASSERT_EQ(t.size(), 4u);
  const double from = parse_utc_time("2026-06-21T08:00Z").unix_seconds;
  for (int i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(t[static_cast<std::size_t>(i)].time.unix_seconds, from + (i + 0.5) * 1800.0);
    EXPECT_DOUBLE_EQ(t[static_cast<std::size_t>(i)].weight, 0.25);
    EXPECT_GT(t[static_cast<std::size_t>(i)].dhi_w_m2, 0.0);
  }
}

TEST(SkyTimeline, OneStepEqualsTheInstantAtTheMidpoint) {
  const SkyConditions s = span(40, -3, "2026-03-20T10:00Z", "2026-03-20T12:00Z", 1);
  SkyConditions i = s;
  i.timing = SunTiming::kInstant;
  i.at = parse_utc_time("2026-03-20T11:00Z");
  DiscretizeOptions o;
  const Sky a = make_sky(s, o), b = make_sky(i, o);
  ASSERT_EQ(a.lights.size(), b.lights.size());
  for (std::size_t k = 0; k < a.lights.size(); ++k) {
    EXPECT_DOUBLE_EQ(a.lights[k].excitance, b.lights[k].excitance);
    EXPECT_EQ(a.lights[k].direction, b.lights[k].direction);
  }
}

TEST(SkyTimeline, NightCountsAsZero) {
  // Local midnight at 5° E: the sun is far below the horizon; nothing is emitted.
  const Sky night = make_sky(span(52, 5, "2026-06-20T23:00Z", "2026-06-21T00:30Z", 10), DiscretizeOptions{});
  EXPECT_TRUE(night.lights.empty());
  EXPECT_EQ(night.budget.exact_horizontal, 0.0);
  EXPECT_EQ(night.budget.relative_difference, 0.0);
  // A relative sky over the same night carries nothing either.
  EXPECT_TRUE(make_sky(span(52, 5, "2026-06-20T23:00Z", "2026-06-21T00:30Z", 10, true), DiscretizeOptions{}).lights.empty());
}

TEST(SkyTimeline, PolarNightAndMidnightSun) {
  const Sky polar_night = make_sky(span(80, 15, "2026-12-21T00:00Z", "2026-12-22T00:00Z", 48), DiscretizeOptions{});
  EXPECT_TRUE(polar_night.lights.empty());
  const std::vector<SkyInstant> midnight_sun = sky_timeline(span(80, 15, "2026-06-21T00:00Z", "2026-06-22T00:00Z", 48));
  for (const SkyInstant& s : midnight_sun) {
    EXPECT_LT(s.sun_zenith_rad, kHalfPi) << format_utc_time(s.time);
    EXPECT_GT(s.dhi_w_m2, 0.0);
  }
  // Both poles at once: north in polar day, south in polar night.
  EXPECT_FALSE(make_sky(span(90, 0, "2026-06-21T00:00Z", "2026-06-22T00:00Z", 24), DiscretizeOptions{}).lights.empty());
  EXPECT_TRUE(make_sky(span(-90, 0, "2026-06-21T00:00Z", "2026-06-22T00:00Z", 24), DiscretizeOptions{}).lights.empty());
}

TEST(SkyTimeline, AbsoluteSkyReproducesTheClearSkyIrradiance) {
  const SkyConditions c = span(45, 10, "2026-06-21T05:00Z", "2026-06-21T17:00Z", 48);
  const Sky sky = make_sky(c, DiscretizeOptions{});
  double dhi = 0.0, direct = 0.0;
  for (const SkyInstant& s : sky.instants) {
    dhi += s.weight * s.dhi_w_m2;
    direct += s.weight * s.dni_w_m2 * std::cos(s.sun_zenith_rad);
  }
  EXPECT_NEAR(sky.budget.exact_horizontal, dhi, 1e-9 * dhi);
  EXPECT_NEAR(sky.budget.lights_horizontal, dhi, 1e-4 * dhi);
  EXPECT_NEAR(sky.budget.sun_horizontal, direct, 1e-9 * direct);
  EXPECT_GT(sky.budget.sun_lights, 1);
}

TEST(SkyTimeline, SunBelowTheHorizonWithADniIsAnError) {
  SkyConditions c;
  c.timing = SunTiming::kFixed;
  c.sun_zenith_rad = deg_to_rad(95.0);
  c.dhi_w_m2 = 10.0;
  c.dni_w_m2 = 100.0;
  EXPECT_THROW(sky_timeline(c), InputError);
  c.dni_w_m2 = 0.0;  // twilight: a diffuse sky with the sun below the horizon is fine
  const Sky twilight = make_sky(c, DiscretizeOptions{});
  EXPECT_NEAR(twilight.budget.exact_horizontal, 10.0, 1e-9);
  EXPECT_EQ(twilight.budget.sun_lights, 0);
}

TEST(SkyTimeline, SunOnTheHorizonAndAtTheZenithAreDefined) {
  for (double z : {0.0, 89.99, 90.0}) {
    SkyConditions c;
    c.timing = SunTiming::kFixed;
    c.sun_zenith_rad = deg_to_rad(z);
    const Sky s = make_sky(c, DiscretizeOptions{});
    for (const Light& l : s.lights) ASSERT_TRUE(std::isfinite(l.excitance));
    EXPECT_TRUE(std::isfinite(s.budget.relative_difference));
    if (z == 90.0) {
      EXPECT_TRUE(s.lights.empty()) << "the sun on the horizon: Bird gives no light";
    }
  }
}

TEST(SkyTimeline, RejectsBadConditions) {
  SkyConditions c = span(52, 5, "2026-06-21T10:00Z", "2026-06-21T09:00Z", 10);
  EXPECT_THROW(validate(c), InputError);
  c = span(91, 5, "2026-06-21T08:00Z", "2026-06-21T09:00Z", 10);
  EXPECT_THROW(validate(c), InputError);
  c = span(52, 181, "2026-06-21T08:00Z", "2026-06-21T09:00Z", 10);
  EXPECT_THROW(validate(c), InputError);
  c = span(52, 5, "2026-06-21T08:00Z", "2026-06-21T09:00Z", 0);
  EXPECT_THROW(validate(c), InputError);
}

}  // namespace
}  // namespace skyleaf
