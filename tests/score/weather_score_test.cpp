// A plant over weather steps through daylight coefficients, against tracing each
// step's lights directly (compute_flux) on a plant whose leaves shade each other.
#include "skyleaf/core/error.h"
#include "skyleaf/score/weather_score.h"
#include "skyleaf/trace/daylight_coefficients.h"
#include "skyleaf/trace/visibility.h"
#include "skyleaf/weather/epw_reader.h"
#include "tiny_plant.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using namespace skyleaf;

namespace {

const std::string kChicago = std::string(SKYLEAF_SHARED_DIR) + "/weather/USA_IL_Chicago-OHare.Intl.AP.725300_TMY3.epw";

struct WeatherRun {
  WeatherScore score;
  std::vector<double> sun, sky, ground;  // steps × leaves
};

WeatherRun run(const PreparedPlant& plant, const std::vector<uint8_t>& receiver, const WeatherSeries& w,
        const std::vector<std::size_t>& steps, const WeatherScoreOptions& o) {
  WeatherRun r;
  const std::size_t leaves = receiving_leaves(plant.mesh, receiver).size();
  r.score = score_weather(plant, receiver, w, steps, o, [&](const WeatherChunk& c) {
    EXPECT_EQ(c.first * leaves, r.sun.size());  // chunks arrive in order
    r.sun.insert(r.sun.end(), c.sun_w.begin(), c.sun_w.end());
    r.sky.insert(r.sky.end(), c.sky_w.begin(), c.sky_w.end());
    r.ground.insert(r.ground.end(), c.ground_w.begin(), c.ground_w.end());
  });
  return r;
}

}  // namespace

TEST(WeatherScore, UniformWeekEqualsTracingEveryStepDirectly) {
  test::TempDir dir;
  PreparedPlant plant = load_plant(test::write_tiny_plant(dir), MeshLoadOptions{});
  build_scene(plant);
  const std::vector<uint8_t> receiver;  // all
  const WeatherSeries w = read_epw(kChicago);
  const std::vector<std::size_t> steps =
      weather_window(w, parse_utc_time("1979-06-10T00:00Z"), parse_utc_time("1979-06-17T00:00Z"));
  ASSERT_EQ(steps.size(), 168u);
  WeatherScoreOptions o;
  o.sky.model = parse_sky_model("uniform");
  o.sky.faces = 64;
  o.chunk_steps = 50;  // chunks that do not divide the run
  const WeatherRun r = run(plant, receiver, w, steps, o);
  const std::size_t leaves = r.score.leaves.size();
  ASSERT_EQ(leaves, 12u);
  ASSERT_EQ(r.sun.size(), steps.size() * leaves);

  // Direct: each step's lights along the basis directions (where a uniform sky's
  // moments point) traced by compute_flux, summed per leaf.
  const SkyBasis basis = sky_basis(64);
  std::vector<double> direct_total(leaves, 0.0), dc_total(leaves, 0.0);
  double shaded_share = 0.0, lit = 0.0;
  for (std::size_t s = 0; s < steps.size(); ++s) {
    const StepSky sky = weather_step_sky(w, steps[s], basis, o.sky);
    std::vector<Light> lights = step_lights(sky, basis);
    for (Light& l : lights)
      if (l.kind == LightKind::kSky) l.direction = basis.directions[static_cast<std::size_t>(l.id)];
    const FluxResult f = compute_flux(plant.mesh, receiver, lights, *plant.scene, o.flux);
    const std::vector<LeafFlux> table = leaf_fluxes(plant.mesh, f, receiver);
    for (std::size_t l = 0; l < leaves; ++l) {
      const std::size_t i = s * leaves + l;
      const double dc = r.sun[i] + r.sky[i] + r.ground[i];
      EXPECT_NEAR(dc, table[l].flux_w, 1e-9 * std::max(1e-3, table[l].flux_w)) << "step " << s << " leaf " << l;
      EXPECT_NEAR(r.sun[i], table[l].flux_sun_w, 1e-9 * std::max(1e-3, table[l].flux_sun_w));
      direct_total[l] += table[l].flux_w * 3600.0;
      dc_total[l] += dc * 3600.0;
      if (table[l].flux_sun_w > 0.0) {
        lit += 1.0;
        shaded_share += table[l].sunlit_fraction < 1.0;
      }
    }
  }
  for (std::size_t l = 0; l < leaves; ++l) {
    const double energy = r.score.energy_sun_j[l] + r.score.energy_sky_j[l] + r.score.energy_ground_j[l];
    EXPECT_NEAR(energy, direct_total[l], 1e-9 * direct_total[l]);
    EXPECT_NEAR(dc_total[l], direct_total[l], 1e-9 * direct_total[l]);
  }
  EXPECT_GT(shaded_share / lit, 0.1) << "the leaves must shade each other for this test to mean anything";
}

TEST(WeatherScore, PerezDayAgreesWithTracingEachStepsOwnLights) {
  // Under Perez a face's moment leans away from its basis direction: the coefficients
  // trace visibility along the basis, direct tracing along the moment. On a shaded
  // plant the two differ only by that, and the day's energies agree within 1 %.
  test::TempDir dir;
  PreparedPlant plant = load_plant(test::write_tiny_plant(dir), MeshLoadOptions{});
  build_scene(plant);
  const WeatherSeries w = read_epw(kChicago);
  const std::vector<std::size_t> steps =
      weather_window(w, parse_utc_time("1979-06-16T00:00Z"), parse_utc_time("1979-06-17T06:00Z"));
  WeatherScoreOptions o;
  o.sky.faces = 256;
  const WeatherRun r = run(plant, {}, w, steps, o);
  const SkyBasis basis = sky_basis(256);
  const std::size_t leaves = r.score.leaves.size();
  std::vector<double> direct(leaves, 0.0), dc(leaves, 0.0);
  for (std::size_t s = 0; s < steps.size(); ++s) {
    const StepSky sky = weather_step_sky(w, steps[s], basis, o.sky);
    const FluxResult f = compute_flux(plant.mesh, {}, step_lights(sky, basis), *plant.scene, o.flux);
    const std::vector<LeafFlux> table = leaf_fluxes(plant.mesh, f, {});
    for (std::size_t l = 0; l < leaves; ++l) {
      direct[l] += table[l].flux_w;
      dc[l] += r.sun[s * leaves + l] + r.sky[s * leaves + l] + r.ground[s * leaves + l];
    }
  }
  double worst = 0.0;
  for (std::size_t l = 0; l < leaves; ++l) worst = std::max(worst, std::abs(dc[l] / direct[l] - 1.0));
  std::printf("Perez day: daylight coefficients against direct tracing, worst leaf %.2e\n", worst);
  EXPECT_LT(worst, 0.01);
}

TEST(WeatherScore, WindowAndItsErrors) {
  const WeatherSeries w = read_epw(kChicago);
  EXPECT_EQ(weather_window(w, std::nullopt, std::nullopt).size(), 8760u);
  EXPECT_EQ(weather_window(w, parse_utc_time("1979-06-16T06:30Z"), parse_utc_time("1979-06-16T08:00Z")).size(), 2u);
  EXPECT_THROW(weather_window(w, parse_utc_time("2030-01-01T00:00Z"), std::nullopt), InputError);
  EXPECT_THROW(weather_window(w, parse_utc_time("1979-06-17T00:00Z"), parse_utc_time("1979-06-16T00:00Z")), InputError);
}
