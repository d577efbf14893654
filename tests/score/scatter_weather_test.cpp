// The scattered part of a weather run from its own coefficients (scatter_weather.h),
// against running the forward transport (score_scatter) on each step's direct light
// traced by compute_flux; the energy balance per step and over the run.
#include "skyleaf/core/error.h"
#include "skyleaf/scatter/optics_file.h"
#include "skyleaf/score/weather_output.h"
#include "skyleaf/score/weather_periods.h"
#include "skyleaf/score/weather_score.h"
#include "skyleaf/trace/visibility.h"
#include "skyleaf/weather/epw_reader.h"
#include "test_util.h"
#include "tiny_plant.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace skyleaf;

namespace {

const std::string kChicago = std::string(SKYLEAF_SHARED_DIR) + "/weather/USA_IL_Chicago-OHare.Intl.AP.725300_TMY3.epw";

// Two bands, faces that differ, a reflecting stem-less plant: every leaf reflects and
// transmits, the other organs (none in the tiny plant) would absorb.
const char* kOptics = R"({"bands": ["par", "nir"],
  "surfaces": [{"leaves": ".*", "optics": {
     "par": {"front": {"reflectance": 0.1, "transmittance": 0.05}, "back": {"reflectance": 0.15, "transmittance": 0.04}},
     "nir": "typical"}}]})";

struct Case {
  test::TempDir dir;
  PreparedPlant plant;
  WeatherSeries w = read_epw(kChicago);
  ScatterSettings settings;
  Case() {
    plant = load_plant(test::write_tiny_plant(dir), MeshLoadOptions{});
    build_scene(plant);
    test::write_file(dir / "optics.json", kOptics);
    settings.optics = read_optics_file(dir / "optics.json");
  }
};

struct WeatherScatterCase {
  WeatherScore score;
  std::vector<double> scatter;  // steps × width
  std::vector<double> direct;   // steps × leaves, shortwave
};

WeatherScatterCase run(const Case& c, const std::vector<std::size_t>& steps, const WeatherScoreOptions& o) {
  WeatherScatterCase r;
  r.score = score_weather(c.plant, {}, c.w, steps, o, [&](const WeatherChunk& chunk) {
    r.scatter.insert(r.scatter.end(), chunk.scatter_w.begin(), chunk.scatter_w.end());
    for (std::size_t i = 0; i < chunk.sun_w.size(); ++i) r.direct.push_back(chunk.sun_w[i] + chunk.sky_w[i] + chunk.ground_w[i]);
  });
  return r;
}

WeatherScoreOptions uniform_options(const ScatterSettings& s) {
  WeatherScoreOptions o;
  o.sky.model = parse_sky_model("uniform");
  o.sky.faces = 64;
  o.chunk_steps = 7;
  o.sun_merge_deg = 0.0;  // every sun at its own place, as compute_flux traces it
  o.scatter = s;
  return o;
}

double rel(double a, double b) { return std::abs(a - b) / std::max(1e-12, std::abs(b)); }

}  // namespace

TEST(ScatterWeather, EachStepEqualsTheTransportOfItsOwnDirectLight) {
  Case c;
  c.settings.max_bounces = 6;    // the same bounces on both sides: both stop at the limit
  c.settings.tolerance = 1e-15;
  const std::vector<std::size_t> steps = weather_window(c.w, parse_utc_time("1979-06-16T10:00Z"), parse_utc_time("1979-06-17T03:00Z"));
  const WeatherScoreOptions o = uniform_options(c.settings);
  const WeatherScatterCase r = run(c, steps, o);
  ASSERT_TRUE(r.score.scatter);
  const WeatherScatterModel& m = r.score.scatter->model;
  const std::size_t leaves = r.score.leaves.size(), width = m.width(), cols = m.columns.count();
  ASSERT_EQ(leaves, 12u);
  ASSERT_EQ(r.scatter.size(), steps.size() * width);
  for (int b : m.bounces) EXPECT_EQ(b, 6);

  const SkyBasis basis = sky_basis(o.sky.faces);
  std::size_t lit = 0;
  double worst = 0.0, scattered_share = 0.0;
  for (std::size_t s = 0; s < steps.size(); ++s) {
    const StepSky sky = weather_step_sky(c.w, steps[s], basis, o.sky);
    std::vector<Light> lights = step_lights(sky, basis);
    if (lights.empty()) continue;
    for (Light& l : lights)
      if (l.kind == LightKind::kSky) l.direction = basis.directions[static_cast<std::size_t>(l.id)];
    const FluxResult f = compute_flux(c.plant.mesh, {}, lights, *c.plant.scene, o.flux);
    const ScatterScore ref = score_scatter(c.plant.mesh, nullptr, *c.plant.scene, f, nullptr, c.settings);
    ++lit;
    for (std::size_t b = 0; b < ref.bands.size(); ++b) {
      const BandTransport& t = ref.bands[b];
      EXPECT_EQ(t.bounces.size(), 6u);
      const double* v = &r.scatter[s * width + b * cols];
      for (std::size_t i = 0; i < leaves; ++i) {
        const LeafScatter& leaf = t.leaves[r.score.leaves[i].leaf];
        const double sc = v[ResponseColumns::leaf_scattered(i)], ab = v[ResponseColumns::leaf_absorbed(i)];
        EXPECT_NEAR(sc, leaf.scattered_w, 1e-9 * std::max(1e-9, leaf.scattered_w)) << "step " << s << " band " << b << " leaf " << i;
        EXPECT_NEAR(ab, leaf.absorbed_w, 1e-9 * std::max(1e-9, leaf.absorbed_w)) << "step " << s << " band " << b << " leaf " << i;
        worst = std::max({worst, rel(sc, leaf.scattered_w), rel(ab, leaf.absorbed_w)});
        if (b == 0) scattered_share = std::max(scattered_share, leaf.scattered_w / std::max(1e-30, leaf.direct_w + leaf.scattered_w));
      }
      const EnergyBalance& e = t.energy;
      const ResponseColumns& rc = m.columns;
      EXPECT_NEAR(v[rc.incident()], e.incident_w, 1e-9 * e.incident_w);
      EXPECT_NEAR(v[rc.absorbed_other()], e.absorbed_other_w, 1e-9 * e.incident_w);
      EXPECT_NEAR(v[rc.absorbed_ground()], e.absorbed_ground_w, 1e-9 * e.incident_w);
      EXPECT_NEAR(v[rc.escaped()], e.escaped_sky_w, 1e-9 * e.incident_w);
      EXPECT_NEAR(v[rc.in_flight()], e.in_flight_w, 1e-9 * e.incident_w);
      const std::vector<double> step(r.scatter.begin() + static_cast<std::ptrdiff_t>(s * width),
                                     r.scatter.begin() + static_cast<std::ptrdiff_t>((s + 1) * width));
      EXPECT_LT(weather_scatter_balance_error(m, step, b), 1e-12);
    }
  }
  std::printf("lit steps %zu, worst relative difference to the per-step transport %.3g, largest PAR scattered share %.3f\n",
              lit, worst, scattered_share);
  EXPECT_GT(lit, 10u);
  EXPECT_GT(scattered_share, 0.02) << "the leaves must light each other for this test to mean anything";
  // Over the run: the sums of the steps, balanced.
  for (std::size_t b = 0; b < m.shares.size(); ++b) {
    EXPECT_LT(weather_scatter_balance_error(m, r.score.scatter->energy_j, b), 1e-12);
    EXPECT_LT(r.score.scatter->worst_step_balance_error[b], 1e-12);
  }
}

TEST(ScatterWeather, ConvergedResponseIsWithinItsToleranceOfManyBounces) {
  Case c;
  const std::vector<std::size_t> steps = weather_window(c.w, parse_utc_time("1979-06-16T15:00Z"), parse_utc_time("1979-06-16T19:00Z"));
  WeatherScoreOptions o = uniform_options(c.settings);
  const WeatherScatterCase loose = run(c, steps, o);  // the default 1e-3
  o.scatter->tolerance = 1e-12;
  const WeatherScatterCase tight = run(c, steps, o);
  const WeatherScatterModel& m = loose.score.scatter->model;
  for (std::size_t b = 0; b < m.shares.size(); ++b) {
    EXPECT_TRUE(m.converged[b]);
    EXPECT_LT(m.bounces[b], tight.score.scatter->model.bounces[b]);
  }
  std::printf("bounces at 1e-3: par %d, nir %d; at 1e-12: %d, %d\n", m.bounces[0], m.bounces[1],
              tight.score.scatter->model.bounces[0], tight.score.scatter->model.bounces[1]);
  const std::size_t width = m.width(), cols = m.columns.count();
  for (std::size_t s = 0; s < steps.size(); ++s)
    for (std::size_t b = 0; b < m.shares.size(); ++b)
      for (std::size_t i = 0; i < m.columns.leaves; ++i) {
        const std::size_t f = s * width + b * cols + ResponseColumns::leaf_scattered(i);
        // Each bounce past the stop adds at most tol of the leaf's incident light and
        // they shrink at least as ρ + τ ≤ 0.8: at most 4 tol of its incident in all.
        const double incident = m.shares[b] * loose.direct[s * m.columns.leaves + i] + tight.scatter[f];
        EXPECT_LE(loose.scatter[f], tight.scatter[f] * (1.0 + 1e-12));
        EXPECT_GE(loose.scatter[f], tight.scatter[f] - 4e-3 * incident) << "step " << s << " band " << b << " leaf " << i;
      }
}

TEST(ScatterWeather, RefusesBadKnobs) {
  Case c;
  const std::vector<std::size_t> steps = weather_window(c.w, parse_utc_time("1979-06-16T15:00Z"), parse_utc_time("1979-06-16T16:00Z"));
  WeatherScoreOptions o = uniform_options(c.settings);
  o.scatter->max_bounces = -1;
  EXPECT_THROW(run(c, steps, o), InputError);
}

TEST(ScatterWeather, SameBitsForOneAndTwoThreads) {
  Case c;
  const std::vector<std::size_t> steps = weather_window(c.w, parse_utc_time("1979-06-16T12:00Z"), parse_utc_time("1979-06-16T20:00Z"));
  const WeatherScoreOptions o = uniform_options(c.settings);
  std::vector<double> one, two;
  {
    tbb::global_control g(tbb::global_control::max_allowed_parallelism, 1);
    one = run(c, steps, o).scatter;
  }
  {
    tbb::global_control g(tbb::global_control::max_allowed_parallelism, 2);
    two = run(c, steps, o).scatter;
  }
  ASSERT_EQ(one.size(), two.size());
  ASSERT_FALSE(one.empty());
  EXPECT_EQ(0, std::memcmp(one.data(), two.data(), one.size() * sizeof(double)));
}

TEST(ScatterWeather, APeriodicFieldLosesNothingSidewaysAndKeepsItsDirectNumbers) {
  // The tiny plant as the 0.5 m tile of a field: the scattering's rays and coefficients
  // walk the field too; the direct numbers and the leaves' segments are those without.
  Case c;
  PreparedPlant tile = load_plant(test::write_tiny_plant(c.dir), MeshLoadOptions{});
  build_scene(tile, PeriodicOptions{PlotSize{0.5, 0.5}});
  const std::vector<std::size_t> steps = weather_window(c.w, parse_utc_time("1979-06-16T12:00Z"), parse_utc_time("1979-06-16T20:00Z"));
  WeatherScoreOptions o = uniform_options(c.settings);
  std::vector<double> direct_with, direct_without, scatter;
  const auto collect = [](std::vector<double>& d, std::vector<double>* sc) {
    return [&d, sc](const WeatherChunk& chunk) {
      for (const std::vector<double>* v : {&chunk.sun_w, &chunk.sky_w, &chunk.ground_w}) d.insert(d.end(), v->begin(), v->end());
      if (sc) sc->insert(sc->end(), chunk.scatter_w.begin(), chunk.scatter_w.end());
    };
  };
  const WeatherScore with = score_weather(tile, {}, c.w, steps, o, collect(direct_with, &scatter));
  o.scatter.reset();
  const WeatherScore without = score_weather(tile, {}, c.w, steps, o, collect(direct_without, nullptr));
  EXPECT_EQ(direct_with, direct_without);
  EXPECT_EQ(with.periodic_segments, without.periodic_segments);
  EXPECT_EQ(with.rays, without.rays);
  const WeatherScatterModel& m = with.scatter->model;
  for (std::size_t b = 0; b < m.shares.size(); ++b) {
    EXPECT_LT(weather_scatter_balance_error(m, with.scatter->energy_j, b), 1e-12);
    const double* e = &with.scatter->energy_j[b * m.columns.count()];
    EXPECT_GT(e[m.columns.incident()], 0.0);
    // A field covering its ground: what leaves the canopy sideways comes back in the next
    // tile, so nothing "other" absorbs it.
    EXPECT_EQ(e[m.columns.absorbed_other()], 0.0);
  }
}

namespace {

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  EXPECT_NE(it, header.end()) << name;
  return static_cast<std::size_t>(it - header.begin());
}

}  // namespace

TEST(ScatterWeather, PeriodTablesHoldEachBandsSumsOfTheirSteps) {
  // Two local days and a bit: each daily cell is the sum of its day's steps (value ×
  // step length, taken here from the chunks), and the year's cells are the run's.
  Case c;
  const std::vector<std::size_t> steps = weather_window(c.w, parse_utc_time("1979-06-16T10:00Z"), parse_utc_time("1979-06-18T08:00Z"));
  const WeatherScoreOptions o = uniform_options(c.settings);
  WeatherPeriods days(c.w, steps, 12, WeatherPeriod::kDay), years(c.w, steps, 12, WeatherPeriod::kYear);
  std::vector<WeatherChunk> chunks;
  const WeatherScore score = score_weather(c.plant, {}, c.w, steps, o, [&](const WeatherChunk& chunk) {
    days.add(chunk);
    years.add(chunk);
    chunks.push_back(chunk);
  });
  ASSERT_TRUE(score.scatter);
  const WeatherScatterModel& m = score.scatter->model;
  const std::size_t leaves = score.leaves.size(), width = m.width(), cols = m.columns.count();
  ASSERT_EQ(leaves, 12u);
  // Per day key and functional: the steps' sums.
  std::map<std::string, std::vector<double>> expect;
  std::map<std::string, std::vector<double>> direct;  // per leaf, shortwave J
  for (const WeatherChunk& chunk : chunks)
    for (std::size_t s = 0; s < chunk.count; ++s) {
      const std::string key = weather_period_key(c.w, steps[chunk.first + s], WeatherPeriod::kDay);
      std::vector<double>& e = expect.try_emplace(key, width, 0.0).first->second;
      std::vector<double>& d = direct.try_emplace(key, leaves, 0.0).first->second;
      for (std::size_t f = 0; f < width; ++f) e[f] += chunk.scatter_w[s * width + f] * chunk.seconds[s];
      for (std::size_t l = 0; l < leaves; ++l) {
        const std::size_t i = s * leaves + l;
        d[l] += (chunk.sun_w[i] + chunk.sky_w[i] + chunk.ground_w[i]) * chunk.seconds[s];
      }
    }
  ASSERT_EQ(expect.size(), 3u);
  const auto table = test::csv_rows(days.csv(score));
  ASSERT_EQ(table.size(), 1 + 3 * leaves);
  const std::vector<std::string>& header = table[0];
  std::size_t checked = 0;
  double scattered_sum = 0.0;
  for (std::size_t b = 0; b < m.shares.size(); ++b) {
    const std::string p = m.settings.optics.bands[b].name;
    const std::size_t cd = column(header, p + "_direct_mj"), cs = column(header, p + "_scattered_mj"),
                      ca = column(header, p + "_absorbed_mj");
    for (std::size_t r = 1; r < table.size(); ++r) {
      const std::size_t l = (r - 1) % leaves;
      const std::vector<double>& e = expect.at(table[r][0]);
      const double sc = e[b * cols + ResponseColumns::leaf_scattered(l)] * 1e-6;
      const double ab = e[b * cols + ResponseColumns::leaf_absorbed(l)] * 1e-6;
      const double di = m.shares[b] * direct.at(table[r][0])[l] * 1e-6;
      // The table's 9 significant digits.
      EXPECT_NEAR(std::stod(table[r][cs]), sc, 1e-8 * sc) << table[r][0] << " leaf " << l << " band " << p;
      EXPECT_NEAR(std::stod(table[r][ca]), ab, 1e-8 * ab) << table[r][0] << " leaf " << l << " band " << p;
      EXPECT_NEAR(std::stod(table[r][cd]), di, 1e-8 * di) << table[r][0] << " leaf " << l << " band " << p;
      scattered_sum += sc;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 2 * 3 * leaves);
  EXPECT_GT(scattered_sum, 0.0);
  // The year: the run's sums, cell for cell as weather.csv writes them.
  const auto year = test::csv_rows(years.csv(score));
  const auto run = test::csv_rows(weather_leaves_csv(score, c.w));
  ASSERT_EQ(year.size(), 1 + leaves);
  for (std::size_t b = 0; b < m.shares.size(); ++b)
    for (const char* part : {"_direct_mj", "_scattered_mj", "_absorbed_mj"}) {
      const std::string name = m.settings.optics.bands[b].name + part;
      const std::size_t cy = column(year[0], name), cr = column(run[0], name);
      for (std::size_t l = 0; l < leaves; ++l) {
        const double a = std::stod(year[1 + l][cy]), e = std::stod(run[1 + l][cr]);
        EXPECT_NEAR(a, e, 1e-8 * std::abs(e)) << name << " leaf " << l;
      }
    }
}

TEST(ScatterWeather, PeriodTablesWithoutOpticsHaveNoScatteredColumns) {
  Case c;
  const std::vector<std::size_t> steps = weather_window(c.w, parse_utc_time("1979-06-16T10:00Z"), parse_utc_time("1979-06-16T20:00Z"));
  WeatherScoreOptions o = uniform_options(c.settings);
  o.scatter.reset();
  WeatherPeriods days(c.w, steps, 12, WeatherPeriod::kDay);
  const WeatherScore score = score_weather(c.plant, {}, c.w, steps, o, [&](const WeatherChunk& chunk) { days.add(chunk); });
  const std::string text = days.csv(score);
  EXPECT_EQ(text.find("scattered"), std::string::npos);
  EXPECT_EQ(test::csv_rows(text)[0].back(), "dli_mol_m2_d");
}

namespace {

// Per band and leaf, the run's standard error of the scattered energy (J) and the
// scattered energy itself, at `rays_per_face` rays.
struct RunErrors {
  std::vector<double> error_j, scattered_j;
  std::size_t groups = 0;
  std::vector<double> step_errors_w;  // per step, band, leaf
  std::vector<double> step_scattered_w;
};

RunErrors run_errors(const Case& c, const std::vector<std::size_t>& steps, int rays_per_face) {
  WeatherScoreOptions o = uniform_options(c.settings);
  o.scatter->rays_per_face = rays_per_face;
  RunErrors r;
  std::size_t gw = 0;
  const WeatherScore score = score_weather(c.plant, {}, c.w, steps, o, [&](const WeatherChunk& chunk) {
    gw = chunk.count ? chunk.scatter_group_w.size() / chunk.count : gw;
    const std::size_t width = chunk.count ? chunk.scatter_w.size() / chunk.count : 0;
    for (std::size_t s = 0; s < chunk.count; ++s) {
      // 2 bands of 12 leaves; the groups known from the width.
      const std::size_t groups = gw / (2 * 12);
      const std::vector<double> e = weather_scatter_errors(2, groups, 12, chunk.scatter_group_w.data() + s * gw);
      r.step_errors_w.insert(r.step_errors_w.end(), e.begin(), e.end());
      for (std::size_t b = 0; b < 2; ++b)
        for (std::size_t i = 0; i < 12; ++i)
          r.step_scattered_w.push_back(chunk.scatter_w[s * width + b * (width / 2) + ResponseColumns::leaf_scattered(i)]);
    }
  });
  const WeatherScatterRun& run = *score.scatter;
  r.groups = run.model.groups;
  r.error_j = weather_scatter_errors(run.model, run.group_energy_j.data());
  for (std::size_t b = 0; b < 2; ++b)
    for (std::size_t i = 0; i < 12; ++i)
      r.scattered_j.push_back(run.energy_j[b * run.model.columns.count() + ResponseColumns::leaf_scattered(i)]);
  return r;
}

}  // namespace

TEST(ScatterWeather, ScatteredErrorIsSetWhereLightScattersAndFallsAsOneOverRootK) {
  Case c;
  const std::vector<std::size_t> steps = weather_window(c.w, parse_utc_time("1979-06-16T10:00Z"), parse_utc_time("1979-06-17T03:00Z"));
  const RunErrors k16 = run_errors(c, steps, 16), k64 = run_errors(c, steps, 64);
  ASSERT_EQ(k16.groups, 4u);
  ASSERT_EQ(k64.groups, 4u);
  ASSERT_EQ(k16.error_j.size(), 24u);
  // Zero-free where light scatters: over the run and at every step.
  for (std::size_t i = 0; i < k64.error_j.size(); ++i) {
    ASSERT_GT(k64.scattered_j[i], 0.0);
    EXPECT_GT(k64.error_j[i], 0.0) << i;
    EXPECT_GT(k16.error_j[i], 0.0) << i;
    EXPECT_LT(k64.error_j[i], 0.5 * k64.scattered_j[i]) << i;
  }
  std::size_t lit = 0;
  for (std::size_t i = 0; i < k64.step_errors_w.size(); ++i) {
    if (k64.step_scattered_w[i] > 0.0) {
      ++lit;
      EXPECT_GT(k64.step_errors_w[i], 0.0) << "step value " << i;
    } else {
      EXPECT_EQ(k64.step_errors_w[i], 0.0) << "step value " << i;
    }
  }
  EXPECT_GT(lit, 100u);
  // 4x the rays: the error falls by √4 = 2. One leaf's ratio is itself a noisy
  // estimate (3 degrees of freedom), so the test holds the ratio of the errors summed
  // over the 24 band-leaf pairs within a loose [1.4, 2.9] (2 / √2 … 2 × √2).
  double e16 = 0.0, e64 = 0.0;
  for (std::size_t i = 0; i < k16.error_j.size(); ++i) {
    e16 += k16.error_j[i];
    e64 += k64.error_j[i];
  }
  std::printf("summed run errors: K=16 %.4g J, K=64 %.4g J, ratio %.3f (1/sqrt(K): 2)\n", e16, e64, e16 / e64);
  EXPECT_GT(e16 / e64, 1.4);
  EXPECT_LT(e16 / e64, 2.9);
}

TEST(ScatterWeather, NoErrorGroupsBelowTwiceTheirRays) {
  Case c;
  const std::vector<std::size_t> steps = weather_window(c.w, parse_utc_time("1979-06-16T15:00Z"), parse_utc_time("1979-06-16T17:00Z"));
  const RunErrors k4 = run_errors(c, steps, 4);
  EXPECT_EQ(k4.groups, 0u);
  for (double e : k4.error_j) EXPECT_EQ(e, 0.0);
}
