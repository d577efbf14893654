// Virtual sensors (trace/sensor_light.h) against the lights themselves: an open sky,
// an opaque roof, a downward sensor, a bar across a half-plane's shadow edge, and
// sensors outside a periodic tile.
#include "scene_builder.h"
#include "test_skies.h"

#include "skyleaf/core/error.h"
#include "skyleaf/trace/periodic_tile.h"
#include "skyleaf/trace/sensor_light.h"
#include "skyleaf/trace/visibility.h"

#include <gtest/gtest.h>

#include <cmath>

namespace skyleaf {
namespace {

// A clear sky with the sun 40° from the zenith in the south-east, p = 64, a ground light.
Sky clear_sky() { return test::sky_of(test::fixed_sun("cie-clear", deg_to_rad(40.0), deg_to_rad(135.0), {}, {}), 64); }

// The same sums the sensor makes, with nothing in the way: Σ E_k max(0, n·d_k) per kind.
SensorLight open_sensor(const std::vector<Light>& lights, const Vec3& n) {
  SensorLight s;
  for (const Light& l : lights) {
    const double e = l.excitance * std::max(0.0, glm::dot(n, l.direction));
    if (l.kind == LightKind::kSun) s.sun_w_m2 += e;
    if (l.kind == LightKind::kSky) s.sky_w_m2 += e;
    if (l.kind == LightKind::kGround) s.ground_w_m2 += e;
  }
  return s;
}

TEST(SensorLight, AnOpenUpwardSensorGetsTheHorizontalIrradianceOfTheLights) {
  const Sky sky = clear_sky();
  test::SceneBuilder b;
  b.add_square({5.0, 5.0, -1.0}, 0.5, "away");  // below and aside: blocks nothing above the sensor
  const EmbreeScene scene(b.mesh);
  const SensorLightResult r = compute_sensor_light({{{0.0, 0.0, 0.5}, {0, 0, 1}}}, sky.lights, scene, 1e-6);
  ASSERT_EQ(r.points.size(), 1u);
  const SensorLight& s = r.points[0];
  const SensorLight expected = open_sensor(sky.lights, {0, 0, 1});
  EXPECT_NEAR(s.sky_w_m2, expected.sky_w_m2, 1e-12 * expected.sky_w_m2);
  EXPECT_NEAR(s.sky_w_m2, sky.budget.lights_horizontal, 1e-12 * sky.budget.lights_horizontal);
  EXPECT_NEAR(s.sun_w_m2, sky.budget.sun_horizontal, 1e-12 * sky.budget.sun_horizontal);
  EXPECT_GT(s.sun_w_m2, 0.0);
  EXPECT_EQ(s.ground_w_m2, 0.0) << "the ground light comes from below the plane";
  EXPECT_EQ(s.sky_w_m2, s.sky_open_w_m2) << "sky gap fraction 1";
  EXPECT_EQ(s.sun_seen_w_m2, r.sun_excitance_w_m2) << "sun gap fraction 1";
  EXPECT_EQ(r.rays, sky.lights.size());
}

TEST(SensorLight, UnderAnOpaqueRoofNoSunReachesIt) {
  const Sky sky = clear_sky();
  test::SceneBuilder b;
  b.add_square({0.0, 0.0, 1.0}, 6.0, "roof");  // covers the sun 40° off the zenith (tan 40° < 3)
  const EmbreeScene scene(b.mesh);
  const SensorLight s = compute_sensor_light({{{0.0, 0.0, 0.0}, {0, 0, 1}}}, sky.lights, scene, 1e-6).points[0];
  EXPECT_EQ(s.sun_w_m2, 0.0);
  EXPECT_EQ(s.sun_seen_w_m2, 0.0) << "sun gap fraction 0";
  EXPECT_GT(s.sky_w_m2, 0.0) << "the sky near the horizon shows under the roof's edge";
  EXPECT_LT(s.sky_w_m2, 0.2 * s.sky_open_w_m2);
}

TEST(SensorLight, ADownwardSensorGetsTheGroundLight) {
  const Sky sky = clear_sky();
  test::SceneBuilder b;
  b.add_square({0.0, 0.0, 2.0}, 6.0, "roof");  // above it: hides the sun, not the ground
  const EmbreeScene scene(b.mesh);
  const SensorLight s = compute_sensor_light({{{0.0, 0.0, 0.5}, {0, 0, -1}}}, sky.lights, scene, 1e-6).points[0];
  const SensorLight expected = open_sensor(sky.lights, {0, 0, -1});
  ASSERT_GT(expected.ground_w_m2, 0.0);
  EXPECT_NEAR(s.ground_w_m2, expected.ground_w_m2, 1e-12 * expected.ground_w_m2);
  EXPECT_EQ(s.sun_w_m2, 0.0);
  EXPECT_EQ(s.sky_w_m2, 0.0);
  EXPECT_EQ(s.sky_open_w_m2, 0.0) << "no sky light faces it: its sky gap fraction is undefined";
  EXPECT_EQ(s.sun_seen_w_m2, 0.0) << "the roof hides the sun whatever the plane";
}

TEST(SensorLight, ABarAcrossAHalfPlanesShadowEdgeSplitsAsTheGeometrySays) {
  // The half-plane x < 0 at z = 1 (20 m wide, far past the bar); the sun 45° from the
  // zenith in the east. A point (x, 0, 0) looks at the sun through (x + 1, 0, 1): shaded
  // for x < −1. The bar's 11 points x = −1.45 … −0.45: 5 shaded, 6 lit.
  const Sky sky = test::sky_of(test::fixed_sun("cie-clear", deg_to_rad(45.0), deg_to_rad(90.0), {}, {}), 64);
  test::SceneBuilder b;
  b.add_patch({-20.0, -10.0, 1.0}, {20.0, 0.0, 0.0}, {0.0, 20.0, 0.0}, 1, "half_plane");
  const EmbreeScene scene(b.mesh);
  std::vector<SensorPoint> bar;
  for (int i = 0; i < 11; ++i) bar.push_back({{-1.45 + 0.1 * i, 0.0, 0.0}, {0, 0, 1}});
  const SensorLightResult r = compute_sensor_light(bar, sky.lights, scene, 1e-6);
  const double sun_open = open_sensor(sky.lights, {0, 0, 1}).sun_w_m2;
  double sun_mean = 0.0, gap_mean = 0.0;
  for (int i = 0; i < 11; ++i) {
    const SensorLight& s = r.points[static_cast<std::size_t>(i)];
    const bool shaded = i < 5;
    EXPECT_EQ(s.sun_w_m2, shaded ? 0.0 : sun_open) << i;
    sun_mean += s.sun_w_m2 / 11.0;
    gap_mean += s.sun_seen_w_m2 / r.sun_excitance_w_m2 / 11.0;
    if (i > 0) {
      EXPECT_GE(s.sky_w_m2, r.points[static_cast<std::size_t>(i - 1)].sky_w_m2) << "more open sky eastward";
    }
  }
  EXPECT_NEAR(sun_mean, 6.0 / 11.0 * sun_open, 1e-12 * sun_open);
  EXPECT_NEAR(gap_mean, 6.0 / 11.0, 1e-12);
  EXPECT_NEAR(sun_open, r.sun_excitance_w_m2 * std::cos(deg_to_rad(45.0)), 1e-12 * sun_open);
}

TEST(SensorLight, InAPeriodicFieldASensorOneTileAwayGetsTheSame) {
  // Origins outside the tile are walked from the column they stand in: the field is
  // infinite, so a sensor shifted by a whole plot gets the same rays' answers.
  const Sky sky = clear_sky();
  test::SceneBuilder b;
  b.add_tilted({0.0, 0.0, 0.5}, 0.4, deg_to_rad(30.0), "a");
  b.add_square({0.2, 0.1, 0.9}, 0.3, "b");
  EmbreeSceneOptions options;
  options.periodic = make_periodic_tile(mesh_bounds(b.mesh), PlotSize{0.5, 0.5});
  const EmbreeScene field(b.mesh, options);
  const Vec3 n = glm::normalize(Vec3{0.3, -0.2, 1.0});
  const std::vector<SensorPoint> points = {{{0.05, 0.07, 0.2}, n}, {{0.05 + 1.5, 0.07 - 2.0, 0.2}, n},
                                           {{0.05, 0.07, 3.0}, n}};
  const SensorLightResult r = compute_sensor_light(points, sky.lights, field, 1e-6);
  EXPECT_EQ(r.points[1].sun_w_m2, r.points[0].sun_w_m2);
  EXPECT_NEAR(r.points[1].sky_w_m2, r.points[0].sky_w_m2, 1e-12 * r.points[0].sky_w_m2);
  EXPECT_LT(r.points[0].sky_w_m2, r.points[0].sky_open_w_m2) << "the field shades a point inside it";
  EXPECT_EQ(r.points[2].sky_w_m2, r.points[2].sky_open_w_m2) << "above the canopy's top nothing blocks the sky";
}

TEST(SensorLight, RefusesANormalThatIsNotUnit) {
  const Sky sky = clear_sky();
  test::SceneBuilder b;
  b.add_square({0.0, 0.0, 1.0}, 1.0, "roof");
  const EmbreeScene scene(b.mesh);
  EXPECT_THROW(compute_sensor_light({{{0.0, 0.0, 0.0}, {0, 0, 2}}}, sky.lights, scene, 1e-6), InputError);
}

}  // namespace
}  // namespace skyleaf
