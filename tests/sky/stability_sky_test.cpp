// Numerical stability at the extremes of the sky (issue 5, docs/stability.md): a span of
// one step and of 100 000 steps, and a sun 0.01° above, on and below the horizon. Every
// result must be finite and agree with the Monte Carlo reference and with the analytic
// answer where there is one.
#include "skyleaf/core/error.h"
#include "skyleaf/trace/leaf_flux.h"
#include "skyleaf/score/leaf_table.h"
#include "skyleaf/study/reference_flux.h"
#include "skyleaf/sky/sky.h"
#include "skyleaf/sky/solar_position.h"
#include "skyleaf/trace/visibility.h"

#include "scene_builder.h"
#include "stability_checks.h"
#include "test_skies.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <optional>
#include <string>

namespace skyleaf {
namespace {

using test::samples;
using test::SceneBuilder;
using test::single_light_reference;

// The whole daylight of the summer solstice at Wageningen (sunrise ≈ 03:20, sunset
// ≈ 20:05 UTC), the span of docs/sky_accuracy.md §2, under a uniform diffuse sky scaled
// to the Bird DHI plus the Bird direct beam. The horizontal diffuse and direct
// irradiances averaged over the span are the same for every sky model (each instant's
// sky is scaled to its DHI), so §2's time-averaging errors apply; the uniform model
// keeps one radiance term, where CIE 12 keeps one per step and costs minutes at
// n = 100 000 (docs/stability.md).
Sky solstice_daylight(int steps, int p) {
  return test::sky_of(test::wageningen_span("uniform", "2026-06-21T03:00Z", "2026-06-21T21:00Z", steps), p);
}

double relative(double value, double reference) { return value / reference - 1.0; }

// (b) n = 1 and n = 100 000: finite, the lights' budget exact (uniform: to rounding), and
// the n = 100 000 sky within the documented time-averaging error of n = 1000.
TEST(StabilitySky, OneAndHundredThousandStepsOverTheLongestDay) {
  const Sky one = solstice_daylight(1, 256), thousand = solstice_daylight(1000, 256),
            most = solstice_daylight(100000, 256);
  for (const Sky* sky : {&one, &thousand, &most}) {
    test::expect_finite(*sky);
    const SkyBudget& b = sky->budget;
    EXPECT_LT(std::abs(b.relative_difference), 1e-9) << sky->conditions.steps << " steps";
    EXPECT_NEAR(b.global_horizontal, b.exact_horizontal + b.sun_horizontal, 1e-12 * b.global_horizontal);
    EXPECT_NEAR(b.ground_excitance, 0.2 * b.global_horizontal, 1e-12 * b.global_horizontal);
    EXPECT_GT(b.sun_horizontal, 0.0);
    EXPECT_EQ(b.faces_dark, 0);
  }
  ASSERT_EQ(most.instants.size(), 100000u);
  double weights = 0.0;
  for (const SkyInstant& s : most.instants) weights += s.weight;
  EXPECT_NEAR(weights, 1.0, 1e-10);
  EXPECT_EQ(one.budget.steps_lit, 1);
  EXPECT_EQ(one.budget.sun_lights, 1);
  // 16.7 h of daylight in an 18 h span: 93 % of the steps are lit.
  EXPECT_NEAR(most.budget.steps_lit / 1e5, 0.93, 0.01);

  // docs/sky_accuracy.md §2 (midpoint rule against n = 20000): n = 1000 is off by 1.48e-8
  // (diffuse) and 1.67e-8 (direct); n = 100 000 by less, so they differ by at most twice that.
  const double diffuse = relative(most.budget.exact_horizontal, thousand.budget.exact_horizontal);
  const double direct = relative(most.budget.sun_horizontal, thousand.budget.sun_horizontal);
  double worst_light = 0.0;
  for (std::size_t k = 0; k < 256; ++k) {
    ASSERT_EQ(most.lights[k].id, thousand.lights[k].id);
    worst_light = std::max(worst_light, std::abs(relative(most.lights[k].excitance, thousand.lights[k].excitance)));
  }
  EXPECT_LT(std::abs(diffuse), 2 * 1.48e-8);
  EXPECT_LT(std::abs(direct), 2 * 1.67e-8);
  EXPECT_LT(worst_light, 2 * 1.48e-8) << "uniform: every face scales with the diffuse";
  // n = 1 (the noon sun for the whole span): +45.0 % diffuse, +97.7 % direct in §2.
  const double diffuse_one = relative(one.budget.exact_horizontal, most.budget.exact_horizontal);
  const double direct_one = relative(one.budget.sun_horizontal, most.budget.sun_horizontal);
  EXPECT_NEAR(diffuse_one, 0.450, 0.005);
  EXPECT_NEAR(direct_one, 0.977, 0.005);
  std::printf("n = 100000 against n = 1000: diffuse %+.2e, direct %+.2e, worst sky light %.2e; "
              "n = 1 against n = 100000: diffuse %+.3f, direct %+.3f; %d sun lights, %d steps lit\n",
              diffuse, direct, worst_light, diffuse_one, direct_one, most.budget.sun_lights, most.budget.steps_lit);
}

// (b) The leaf flux under the n = 100 000 sky: analytic on unshaded leaves, and on leaves
// that shade one another the same as the reference computed for the same sky.
TEST(StabilitySky, HundredThousandStepLeafFluxMatchesTheReference) {
  const Sky sky = solstice_daylight(100000, 4096);
  const double area = 0.01, beta = deg_to_rad(40.0);
  // One leaf per scene, so that neither hides part of the other's sky.
  for (bool tilted : {false, true}) {
    SceneBuilder s;
    tilted ? s.add_tilted({0, 0, 0}, 0.1, beta, "tilted") : s.add_square({0, 0, 0}, 0.1, "flat");
    const FluxResult r = compute_flux(s.mesh, {}, sky.lights, EmbreeScene(s.mesh), samples(16));
    test::expect_finite(r);
    const LeafFlux leaf = leaf_fluxes(s.mesh, r, {}).at(0);
    const Vec3 n = triangle_normal(s.mesh, 0);
    const double sun = test::unshaded_flux(sky.lights, LightKind::kSun, n, area) +
                       test::unshaded_flux(sky.lights, LightKind::kSun, -n, area);
    EXPECT_NEAR(leaf.flux_sun_w, sun, 1e-9 * sun) << "the sun path reaches the whole leaf";
    const double ground = sky.budget.ground_excitance * std::abs(n.z) * area;
    EXPECT_NEAR(leaf.flux_ground_w, ground, 1e-9 * ground);
    // A uniform sky: E_h·(1 + cos β)/2 on the upper face, E_h·(1 − cos β)/2 below; the
    // horizon's cut faces cost −2.1e-4 at p = 4096 (leaf_flux_test bounds p = 16384 by 5e-4).
    const double sky_exact = sky.budget.exact_horizontal * area;
    EXPECT_NEAR(leaf.flux_sky_w, sky_exact, (tilted ? 5e-4 : 1e-9) * sky_exact) << leaf.name;
    std::printf("n = 100000, %s leaf: sky %+.2e of E_h·A, sun %.6f W\n", leaf.name.c_str(),
                relative(leaf.flux_sky_w, sky_exact), leaf.flux_sun_w);
  }

  const Mesh mesh = test::shading_scene(1.0);
  // The sky as in the scene tests (p = 4096: 2e-3 of it). The day's sun shadows cross
  // triangles, where m = 16 stratified points are not exact, but the errors of a moving
  // shadow edge average out over the day: measured −0.16 % ± 0.19 % (1 s.e.) at worst,
  // within the same budget (docs/stability.md).
  const test::Compared c =
      test::compare_with_reference(mesh, {}, sky, EmbreeScene(mesh), 16, 16384, {2e-3, 0.0}, "n = 100000");
  const std::vector<LeafFlux>& disc = c.leaves;
  const ReferenceResult& ref = c.reference;
  std::printf("n = 100000, three leaves: worst |Φ − Φ_ref| / allowed %.2f\n", c.worst);
  for (std::size_t l = 0; l < disc.size(); ++l)
    std::printf("  %s: sky %.6f W ref %.6f ± %.6f (%+.3f %%), sun %.6f W ref %.6f ± %.6f (%+.3f %%)\n",
                disc[l].name.c_str(), disc[l].flux_sky_w, ref.leaves[l].sky_w, ref.leaves[l].sky_se_w,
                100 * relative(disc[l].flux_sky_w, ref.leaves[l].sky_w), disc[l].flux_sun_w, ref.leaves[l].sun_w,
                ref.leaves[l].sun_se_w, 100 * relative(disc[l].flux_sun_w, ref.leaves[l].sun_w));
}

// The clear sky of one step: CIE 12 with the noon sun standing for the whole day.
TEST(StabilitySky, ClearSkyOfOneStep) {
  const Sky sky = test::sky_of(
      test::wageningen_span("cie:12", "2026-06-21T03:00Z", "2026-06-21T21:00Z", 1), 256);
  test::expect_finite(sky);
  EXPECT_EQ(sky.budget.sun_lights, 1);
  std::printf("CIE 12, n = 1: lights against exact horizontal %+.2e\n", sky.budget.relative_difference);
  EXPECT_LT(std::abs(sky.budget.relative_difference), 1e-6);
}

// The instant of the morning of 21 June 2026 at Wageningen when the sun's apparent
// elevation (SPA, refraction included, the default atmosphere of SkyConditions) is
// `elevation_deg`: bisection between 02:00 and 05:00 UTC, where it rises monotonically.
std::string morning_when_sun_at(double elevation_deg) {
  double lo = parse_utc_time("2026-06-21T02:00Z").unix_seconds, hi = parse_utc_time("2026-06-21T05:00Z").unix_seconds;
  for (int i = 0; i < 50; ++i) {  // 3 h / 2^50: far below a microsecond
    const double mid = 0.5 * (lo + hi);
    const double elevation = 90.0 - rad_to_deg(solar_position(test::kWageningen, UtcTime{mid}, Atmosphere{}).zenith_rad);
    (elevation < elevation_deg ? lo : hi) = mid;
  }
  char text[64];
  const CivilTime c = to_civil(UtcTime{0.5 * (lo + hi)});
  std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%09.6fZ", c.year, c.month, c.day, c.hour, c.minute, c.second);
  return text;
}

// A vertical square of side 0.1 m at the origin facing the azimuth `azimuth_rad`.
Mesh vertical_leaf(double azimuth_rad) {
  SceneBuilder s;
  const Vec3 across{-std::cos(azimuth_rad), std::sin(azimuth_rad), 0.0};  // × up = the normal
  s.add_patch(-0.05 * across - Vec3{0, 0, 0.05}, 0.1 * across, {0, 0, 0.1}, 1, "vertical");
  return s.mesh;
}

Mesh horizontal_leaf() {
  SceneBuilder s;
  s.add_square({0, 0, 0}, 0.1, "horizontal");
  return s.mesh;
}

// (d) Scores one unshaded leaf under a sky whose sun is at the horizon, checks that every
// number is finite and that each component matches the reference (sky within 4 s.e. +
// 2e-3 at p = 4096, sun and ground exactly: deltas on an unshaded leaf), and returns it.
LeafFlux score_against_reference(const Mesh& mesh, const Sky& sky, const std::string& what) {
  const test::Compared c = test::compare_with_reference(mesh, {}, sky, EmbreeScene(mesh), 16, 16384, {2e-3, 1e-15}, what);
  const LeafFlux& leaf = c.leaves.at(0);
  std::printf("%s: sky %.6e W (reference %.6e ± %.1e), sun %.6e W, ground %.6e W; worst / allowed %.2f\n",
              what.c_str(), leaf.flux_sky_w, c.reference.leaves[0].sky_w, c.reference.leaves[0].sky_se_w,
              leaf.flux_sun_w, leaf.flux_ground_w, c.worst);
  return leaf;
}

// (d) The sun 0.01° above the horizon, fixed (DHI 20, DNI 100 W/m²) and at the instant
// it stands there (Bird: DNI 54 W/m², DHI 0, the model's diffuse vanishing with cos z):
// a vertical leaf facing it gets the beam at cos 0.01°, a horizontal one at sin 0.01°;
// the sky keeps its budget and matches the reference.
TEST(StabilitySky, SunOneHundredthOfADegreeAboveTheHorizon) {
  const double zenith = deg_to_rad(89.99), area = 0.01;
  const std::string at = morning_when_sun_at(0.01);
  const Sky fixed = test::sky_of(test::fixed_sun("cie:12", zenith, deg_to_rad(90.0), 20.0, 100.0), 4096);
  const Sky instant = test::sky_of(test::wageningen_at("cie:12", at), 4096);
  for (const Sky* sky : {&fixed, &instant}) {
    const std::string what = sky == &fixed ? "fixed sun at 89.99°" : "sun at 89.99° at " + at;
    test::expect_finite(*sky);
    ASSERT_EQ(sky->instants.size(), 1u);
    const SkyInstant& s = sky->instants[0];
    // The instant is written to the microsecond (ISO 8601) and the sun rises 0.003° a
    // second; measured 1.3e-8° off.
    EXPECT_NEAR(rad_to_deg(s.sun_zenith_rad), 89.99, sky == &fixed ? 1e-12 : 1e-6) << what;
    const double z = s.sun_zenith_rad;
    ASSERT_EQ(sky->budget.sun_lights, 1) << what;
    const Light& sun = *std::find_if(sky->lights.begin(), sky->lights.end(),
                                     [](const Light& l) { return l.kind == LightKind::kSun; });
    EXPECT_GT(sun.excitance, 0.0) << what;
    EXPECT_NEAR(sun.direction.z, std::cos(z), 1e-12) << what;
    // docs/sky_accuracy.md and the README: the moment rule within 1e-4 of the exact
    // horizontal irradiance for suns up to 89.9°; here 89.99°.
    EXPECT_LT(std::abs(sky->budget.relative_difference), 1e-4) << what;
    const double beam = sun.excitance * area;
    const LeafFlux vertical = score_against_reference(vertical_leaf(s.sun_azimuth_rad), *sky, what + ", vertical leaf");
    EXPECT_NEAR(vertical.flux_sun_w, beam * std::sin(z), 1e-9 * beam) << "cos 0.01° from its normal";
    EXPECT_GE(vertical.flux_front_w, vertical.flux_sun_w) << "the beam hits the front";
    const LeafFlux flat = score_against_reference(horizontal_leaf(), *sky, what + ", horizontal leaf");
    EXPECT_NEAR(flat.flux_sun_w, beam * std::cos(z), 1e-9 * beam * std::cos(z)) << "cos 89.99°";
    EXPECT_NEAR(flat.flux_sky_w, sky->budget.lights_horizontal * area, 1e-12 * flat.flux_sky_w) << "unshaded: eq. 6 exactly";
    EXPECT_NEAR(flat.flux_ground_w, sky->budget.ground_excitance * area, 1e-12 * flat.flux_ground_w);
    std::printf("%s: DNI %.4f W/m², DHI %.4f W/m², lights against exact horizontal %+.2e\n", what.c_str(),
                s.dni_w_m2, s.dhi_w_m2, sky->budget.relative_difference);
  }
}

// (d) The sun on the horizon (0°) and 0.01° below it. In absolute mode that is night:
// no light at all with the Bird model, and a measured DNI is refused; the paper's
// relative mode evaluates a fixed sun as given, and a measured DHI with the sun set is a
// twilight sky: both finite, non-negative and matching the reference.
TEST(StabilitySky, SunOnAndBelowTheHorizon) {
  const Mesh flat = horizontal_leaf();
  for (double elevation_deg : {0.0, -0.01}) {
    const double zenith = deg_to_rad(90.0 - elevation_deg);
    const std::string what = "sun at " + std::to_string(elevation_deg) + "°";
    std::vector<Sky> night = {test::sky_of(test::fixed_sun("cie:12", zenith, deg_to_rad(90.0), std::nullopt, std::nullopt), 256)};
    if (elevation_deg < 0.0) night.push_back(test::sky_of(test::wageningen_at("cie:12", morning_when_sun_at(elevation_deg)), 256));
    for (const Sky& sky : night) {
      test::expect_finite(sky);
      EXPECT_TRUE(sky.lights.empty()) << what << ": " << sky.lights.size() << " lights";
      EXPECT_EQ(sky.budget.global_horizontal, 0.0) << what;
      EXPECT_EQ(sky.budget.steps_lit, 0) << what;
      const FluxResult r = compute_flux(flat, {}, sky.lights, EmbreeScene(flat), samples(16));
      test::expect_finite(r);
      EXPECT_EQ(r.rays, 0u) << "no ray to a light that carries nothing";
      EXPECT_EQ(r.triangles[0].total_w(), 0.0);
      const ReferenceResult ref = compute_reference_flux(flat, {}, sky, EmbreeScene(flat), single_light_reference(64));
      test::expect_finite(ref);
      EXPECT_EQ(ref.leaves[0].flux_w, 0.0) << what;
    }
    EXPECT_THROW(test::sky_of(test::fixed_sun("cie:12", zenith, 0.0, 20.0, 100.0), 256), InputError) << what;

    SkyConditions relative = test::fixed_sun("cie:12", zenith, deg_to_rad(90.0), std::nullopt, std::nullopt);
    relative.relative = true;
    const Sky twilight_shapes[] = {test::sky_of(relative, 4096),
                                   test::sky_of(test::fixed_sun("cie:12", zenith, deg_to_rad(90.0), 5.0, 0.0), 4096)};
    for (const Sky& sky : twilight_shapes) {
      const std::string kind = what + (sky.conditions.relative ? ", relative mode" : ", DHI 5 W/m² after sunset");
      test::expect_finite(sky);
      EXPECT_EQ(sky.budget.sun_lights, 0) << kind;
      EXPECT_GT(sky.budget.exact_horizontal, 0.0) << kind;
      EXPECT_LT(std::abs(sky.budget.relative_difference), 1e-4) << kind;
      std::printf("%s: lights against exact horizontal %+.2e\n", kind.c_str(), sky.budget.relative_difference);
      const LeafFlux leaf = score_against_reference(flat, sky, kind + ", horizontal leaf");
      EXPECT_NEAR(leaf.flux_sky_w, sky.budget.lights_horizontal * 0.01, 1e-12 * leaf.flux_sky_w);
      score_against_reference(vertical_leaf(deg_to_rad(90.0)), sky, kind + ", vertical leaf");
    }
  }
}

}  // namespace
}  // namespace skyleaf
