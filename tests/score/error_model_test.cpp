// The error model of --tolerance and its inverse, and `skyleaf score --tolerance`.
#include "skyleaf/score/error_model.h"

#include "cli_run.h"
#include "skyleaf/core/error.h"
#include "test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

namespace skyleaf {
namespace {

SkyShare sky_share_of(double diffuse_fraction, bool span, double lit_fraction) {
  SkyShare s;
  s.diffuse_fraction = diffuse_fraction;
  s.span = span;
  s.lit_fraction = lit_fraction;
  return s;
}
const SkyShare kOvercast = sky_share_of(1.0, false, 1.0);
const SkyShare kClearDay = sky_share_of(0.25, true, 0.7);

TEST(ErrorModel, FallsWithEveryKnob) {
  const ErrorModel& m = fitted_error_model();
  for (const SkyShare& s : {kOvercast, kClearDay}) {
    const ErrorEstimate a = estimate_error(m, s, 64, 1, 100);
    EXPECT_GT(a.p95, estimate_error(m, s, 256, 1, 100).p95);
    EXPECT_GE(a.p95, estimate_error(m, s, 64, 16, 100).p95);
    EXPECT_GE(a.p95, a.median);
    EXPECT_GT(a.median, 0.0);
  }
  // n matters only for a span with a sun.
  EXPECT_EQ(estimate_error(m, kOvercast, 64, 1, 10).p95, estimate_error(m, kOvercast, 64, 1, 1000).p95);
  EXPECT_GT(estimate_error(m, kClearDay, 64, 1, 10).p95, estimate_error(m, kClearDay, 64, 1, 1000).p95);
}

TEST(ErrorModel, ChoiceMeetsTheToleranceAtTheLeastCost) {
  const ErrorModel& m = fitted_error_model();
  for (const SkyShare& s : {kOvercast, kClearDay}) {
    double previous_cost = 0.0;
    for (double tol : {0.2, 0.05, 0.02, 0.01, 0.005, 0.002}) {
      const DiscretizationChoice c = choose_discretization(m, s, tol);
      ASSERT_TRUE(c.met) << tol;
      EXPECT_LE(c.estimate.p95, tol);
      EXPECT_GE(c.rays_per_triangle, previous_cost) << "a tighter tolerance never costs less";
      previous_cost = c.rays_per_triangle;
      EXPECT_EQ(c.steps > 0, s.span);
      // No cheaper neighbour meets it: a quarter of the lights, or a fifth fewer steps.
      if (c.lights > 16) {
        EXPECT_GT(estimate_error(m, s, c.lights / 4, c.samples, c.steps).p95, tol);
      }
      const int root = static_cast<int>(std::lround(std::sqrt(c.samples)));
      if (root > 1) {
        EXPECT_GT(estimate_error(m, s, c.lights, (root - 1) * (root - 1), c.steps).p95, tol);
      }
    }
  }
}

TEST(ErrorModel, CoarseLeavesNeedMoreSamplePoints) {
  // A wheat leaf of 20 triangles against a maize leaf of 1 190 (docs/speed_accuracy.md).
  SkyShare wheat = kClearDay, maize = kClearDay;
  wheat.triangles_per_leaf = 20;
  maize.triangles_per_leaf = 1190;
  const ErrorModel& m = fitted_error_model();
  EXPECT_GT(choose_discretization(m, wheat, 0.02).samples, choose_discretization(m, maize, 0.02).samples);
  // The fitted term reproduces the wheat's measured p95 at m = 1 (6.9 %, fine sky) to a tenth.
  EXPECT_NEAR(estimate_error(m, wheat, 4096, 1, 1000).p95, 0.069, 0.007);
  Mesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.triangles = {{0, 1, 2}, {0, 1, 2}, {0, 1, 2}};
  mesh.triangle_leaf = {0, 0, 1};
  mesh.leaves = {{"a", -1, true}, {"b", -1, true}};
  EXPECT_DOUBLE_EQ(triangles_per_leaf(mesh, {}), 1.5);
  EXPECT_DOUBLE_EQ(triangles_per_leaf(mesh, {1, 1, 0}), 2.0);
  EXPECT_DOUBLE_EQ(triangles_per_leaf(mesh, {0, 0, 0}), 1.0);
}

TEST(ErrorModel, ExtremeTolerances) {
  const ErrorModel& m = fitted_error_model();
  const DiscretizationChoice loose = choose_discretization(m, kClearDay, 1.0);
  EXPECT_EQ(loose.lights, 16);
  EXPECT_EQ(loose.samples, 1);
  const DiscretizationChoice tight = choose_discretization(m, kOvercast, 1e-9);
  EXPECT_FALSE(tight.met);
  EXPECT_EQ(tight.lights, 65536);
  EXPECT_THROW(choose_discretization(m, kOvercast, 0.0), InputError);
  EXPECT_THROW(choose_discretization(m, kOvercast, 1.5), InputError);
  EXPECT_THROW(choose_discretization(m, kOvercast, std::nan("")), InputError);
}

TEST(ErrorModel, SkyShares) {
  SkyConditions c;
  c.model = parse_sky_model("cie:12");
  c.site = {51.97, 5.67, 0.0};
  c.timing = SunTiming::kSpan;
  c.from = parse_utc_time("2026-06-21T00:00Z");
  c.to = parse_utc_time("2026-06-22T00:00Z");
  c.steps = 96;
  const SkyShare day = sky_share(c, DiscretizeOptions{});
  EXPECT_TRUE(day.span);
  EXPECT_GT(day.diffuse_fraction, 0.1);
  EXPECT_LT(day.diffuse_fraction, 0.4);
  EXPECT_NEAR(day.lit_fraction, 16.7 / 24.0, 0.03);  // day length at 52° N at the solstice
  c.model = parse_sky_model("cie:1");
  c.timing = SunTiming::kFixed;
  c.sun_zenith_rad = deg_to_rad(50.0);
  c.dhi_w_m2 = 150.0;
  c.dni_w_m2 = 0.0;
  const SkyShare overcast = sky_share(c, DiscretizeOptions{});
  EXPECT_FALSE(overcast.span);
  EXPECT_DOUBLE_EQ(overcast.diffuse_fraction, 1.0);
  // Polar night: nothing is lit; the share is still well defined.
  c = {};
  c.model = parse_sky_model("cie:12");
  c.site = {80.0, 0.0, 0.0};
  c.timing = SunTiming::kSpan;
  c.from = parse_utc_time("2026-12-21T00:00Z");
  c.to = parse_utc_time("2026-12-22T00:00Z");
  c.steps = 24;
  const SkyShare night = sky_share(c, DiscretizeOptions{});
  EXPECT_FALSE(night.span);
  EXPECT_EQ(night.lit_fraction, 0.0);
  EXPECT_DOUBLE_EQ(night.diffuse_fraction, 1.0);
}

TEST(CliScoreTolerance, PicksReportsAndRefusesConflicts) {
  test::TempDir dir;
  {
    std::ofstream f(dir / "plant.obj");
    f << "v -0.5 -0.5 0\nv 0.5 -0.5 0\nv 0.5 0.5 0\nv -0.5 0.5 0\n"
         "v -0.3 -0.3 0.3\nv 0.3 -0.3 0.3\nv 0.3 0.3 0.3\nv -0.3 0.3 0.3\n"
         "g lower\nf 1 2 3 4\ng upper\nf 5 6 7 8\n";
  }
  const std::string plant = dir / "plant.obj";
  const test::CliResult r = test::run_cli({"score", plant, "--model", "cie:1", "--dhi", "150", "--dni", "0",
                                           "--sun-zenith", "50", "--sun-azimuth", "180", "--tolerance", "2", "-o",
                                           dir / "out"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("--tolerance 2 %"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(test::read_file(dir / "out/plant.summary.json"));
  SkyShare share = kOvercast;
  share.triangles_per_leaf = 2.0;  // two quads
  const DiscretizationChoice want = choose_discretization(fitted_error_model(), share, 0.02);
  EXPECT_GE(want.samples, 16) << "two triangles per leaf need many sample points";
  EXPECT_EQ(j["tolerance"]["lights"], want.lights);
  EXPECT_EQ(j["tolerance"]["samples"], want.samples);
  EXPECT_EQ(j["tolerance"]["steps"], 0);
  EXPECT_LE(j["tolerance"]["estimated_p95"].get<double>(), 0.02);
  EXPECT_EQ(j["counts"]["lights"]["sky"].get<int>(), want.lights) << "the sky was made with the chosen p";

  // With --penumbra the choice may sample penumbrae adaptively; it says so.
  const test::CliResult pr = test::run_cli({"score", plant, "--model", "cie:1", "--dhi", "150", "--dni", "0",
                                            "--sun-zenith", "50", "--sun-azimuth", "180", "--tolerance", "2",
                                            "--penumbra", "256", "-o", dir / "out_penumbra"});
  ASSERT_EQ(pr.code, 0) << pr.err;
  SkyShare penumbra_share = share;
  penumbra_share.leaf_triangles = {1.0, 1.0};
  const DiscretizationChoice adaptive = choose_discretization(fitted_error_model(), penumbra_share, 0.02);
  ASSERT_GT(adaptive.penumbra_max, 0);
  EXPECT_NE(pr.out.find("--penumbra " + std::to_string(adaptive.penumbra_max)), std::string::npos) << pr.out;
  const nlohmann::json jp = nlohmann::json::parse(test::read_file(dir / "out_penumbra/plant.summary.json"));
  EXPECT_LT(jp["counts"]["rays"].get<double>(), j["counts"]["rays"].get<double>());

  {
    std::ofstream w(dir / "w.csv");
    w << "time,ghi,dni,dhi\n2026-06-21T10:00Z,800,600,150\n";
  }
  const test::CliResult weather =
      test::run_cli({"score", plant, "--weather", dir / "w.csv", "--penumbra", "16", "-o", dir / "out_weather"});
  EXPECT_EQ(weather.code, 2) << weather.err;
  EXPECT_NE(weather.err.find("--penumbra does not go with --weather"), std::string::npos) << weather.err;

  for (const std::vector<std::string>& bad :
       {std::vector<std::string>{"score", plant, "--tolerance", "1", "--lights", "64"},
        {"score", plant, "--penumbra", "8"},
        {"score", plant, "--penumbra", "16", "--samples", "4"},
        {"score", plant, "--penumbra", "16", "--refine", "0.01", "-p", "64"},
        {"study", plant, "--penumbra", "16"},
        {"study", plant, "--grid-penumbra", "2"},
        {"score", plant, "--tolerance", "1", "--samples", "4"},
        {"score", plant, "--tolerance", "1", "--sky", dir.path().string()},
        {"score", plant, "--tolerance", "0"},
        {"score", plant, "--tolerance", "250"}}) {
    const test::CliResult b = test::run_cli(bad);
    EXPECT_EQ(b.code, 2) << bad.back() << ": " << b.err;
    EXPECT_FALSE(b.err.empty());
  }
}

}  // namespace
}  // namespace skyleaf

namespace skyleaf {
namespace {

SkyShare with_leaves(SkyShare s, std::vector<double> leaves) {
  double all = 0.0;
  for (double t : leaves) all += t;
  s.triangles_per_leaf = all / static_cast<double>(leaves.size());
  s.leaf_triangles = std::move(leaves);
  return s;
}

// The model keeps its promise on open leaves over day-long spans (docs/speed_accuracy.md);
// a run outside that is told so, on stdout and in the summary, and still runs.
TEST(CliScoreTolerance, SaysWhereTheModelMayNotHold) {
  test::TempDir dir;
  {
    std::ofstream f(dir / "plant.obj");  // an open quad, and a closed tetrahedron (a shell leaf)
    f << "v -0.5 -0.5 0\nv 0.5 -0.5 0\nv 0.5 0.5 0\nv -0.5 0.5 0\n"
         "v 0 0 0.3\nv 0.2 0 0.3\nv 0 0.2 0.3\nv 0 0 0.5\n"
         "g open\nf 1 2 3 4\ng shell\nf 5 7 6\nf 5 6 8\nf 6 7 8\nf 7 5 8\n";
  }
  const std::string plant = dir / "plant.obj";
  auto run = [&](const std::string& dni, const std::string& receivers, const std::string& out) {
    std::vector<std::string> args = {"score", plant, "--model", "cie:12", "--dhi", "150", "--dni", dni,
                                     "--sun-zenith", "40", "--sun-azimuth", "180", "--tolerance", "5", "-o", dir / out};
    if (!receivers.empty()) args.insert(args.end(), {"--receivers", receivers});
    const test::CliResult r = test::run_cli(args);
    EXPECT_EQ(r.code, 0) << r.err;
    return std::make_pair(r.out, nlohmann::json::parse(test::read_file(dir / (out + "/plant.summary.json")))["tolerance"]["caveats"]);
  };
  const auto [sun_out, sun] = run("600", "", "sun");
  ASSERT_EQ(sun.size(), 2u) << sun_out;
  EXPECT_NE(sun[0].get<std::string>().find("one instant with a sun"), std::string::npos);
  EXPECT_NE(sun[1].get<std::string>().find("1 of 2 receiving leaves are closed shells"), std::string::npos);
  EXPECT_NE(sun_out.find("--tolerance may not hold: one instant with a sun"), std::string::npos) << sun_out;
  // Overcast (no sun) and only the open leaf receiving: nothing is known against it.
  const auto [open_out, open] = run("0", "open", "open");
  EXPECT_TRUE(open.empty()) << open;
  EXPECT_EQ(open_out.find("may not hold"), std::string::npos) << open_out;
  // The shell counts only when it receives.
  const auto [shell_out, shell] = run("0", "shell", "shell");
  ASSERT_EQ(shell.size(), 1u) << shell_out;
  EXPECT_NE(shell[0].get<std::string>().find("1 of 1 receiving leaves"), std::string::npos);
}

TEST(PenumbraBudget, CoarseLeavesSampleAdaptivelyFineLeavesTraceCentroids) {
  const ErrorModel& m = fitted_error_model();
  DiscretizationChoice c;
  ASSERT_TRUE(choose_penumbra(m, {20.0, 20.0, 5000.0}, 0.005, 1.0, c));
  // g·(T/100)^−γ ≤ 0.005 from T = 100·(g/0.005)^(1/γ).
  EXPECT_NEAR(c.centroid_from_triangles, 100.0 * std::pow(m.samples_p95.amplitude / 0.005, 1.0 / m.samples_p95.exponent),
              1e-9);
  EXPECT_LT(c.centroid_from_triangles, 5000.0);
  EXPECT_GT(c.centroid_from_triangles, 20.0);
  EXPECT_GE(c.penumbra_max, 16);
  EXPECT_LE(c.estimate.p95, 0.005 + 1e-12);
  // A tighter budget needs a larger M; none is enough for a budget of zero.
  DiscretizationChoice tight;
  ASSERT_TRUE(choose_penumbra(m, {20.0}, 0.002, 1.0, tight));
  EXPECT_GT(tight.penumbra_max, c.penumbra_max);
  DiscretizationChoice none;
  EXPECT_FALSE(choose_penumbra(m, {20.0}, 0.0, 1.0, none));
  // A cap bounds M.
  DiscretizationChoice capped;
  EXPECT_FALSE(choose_penumbra(m, {20.0}, 0.002, 1.0, capped, 16));
  EXPECT_EQ(capped.penumbra_max, 16);
}

TEST(PenumbraBudget, ChosenOnlyWhenAskedAndCheaperOnCoarsePlants) {
  const ErrorModel& m = fitted_error_model();
  const SkyShare wheat = with_leaves(kOvercast, std::vector<double>(150, 20.0));
  SkyShare today = wheat;
  today.leaf_triangles.clear();
  const DiscretizationChoice fixed = choose_discretization(m, today, 0.01);
  EXPECT_EQ(fixed.penumbra_max, 0);
  EXPECT_GT(fixed.samples, 1);
  const DiscretizationChoice adaptive = choose_discretization(m, wheat, 0.01);
  EXPECT_GT(adaptive.penumbra_max, 0);
  EXPECT_EQ(adaptive.samples, 1);
  EXPECT_TRUE(adaptive.met);
  EXPECT_LE(adaptive.estimate.p95, 0.01);
  EXPECT_LT(adaptive.rays_per_triangle, fixed.rays_per_triangle);
  // Per mesh triangle: the flags follow the leaves.
  Mesh mesh;
  mesh.leaves = {{"small", -1, true}, {"big", -1, true}};
  mesh.triangle_leaf = {0, 1, 1, 1};
  mesh.triangles.resize(4);
  DiscretizationChoice c = adaptive;
  c.centroid_from_triangles = 3.0;
  EXPECT_EQ(penumbra_centroid_triangles(mesh, {}, c), (std::vector<uint8_t>{0, 1, 1, 1}));
  EXPECT_EQ(penumbra_centroid_triangles(mesh, {1, 1, 1, 0}, c), (std::vector<uint8_t>{0, 0, 0, 0}));
  EXPECT_EQ(leaf_triangle_counts(mesh, {1, 1, 1, 0}), (std::vector<double>{1.0, 2.0}));
}

}  // namespace
}  // namespace skyleaf
