#include "skyleaf/study/tradeoff_study.h"

#include "skyleaf/core/error.h"
#include "skyleaf/study/tradeoff_output.h"
#include "test_util.h"
#include "tiny_plant.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace skyleaf {
namespace {

TradeoffPoint point(const std::string& label, double seconds, double median, double p95) {
  TradeoffPoint p;
  p.label = label;
  p.trace_seconds = seconds;
  p.error.median = median;
  p.error.p95 = p95;
  return p;
}

TEST(TradeoffStudy, ParetoFrontByHand) {
  std::vector<TradeoffPoint> pts{point("fast-bad", 1, 0.10, 0.30), point("mid", 2, 0.05, 0.40),
                                 point("dominated", 3, 0.06, 0.50), point("slow-good", 4, 0.01, 0.02),
                                 point("tie-slower", 4.5, 0.01, 0.02)};
  mark_pareto(pts);
  EXPECT_TRUE(pts[0].pareto_median);
  EXPECT_TRUE(pts[1].pareto_median);
  EXPECT_FALSE(pts[2].pareto_median);  // mid is faster and better
  EXPECT_TRUE(pts[3].pareto_median);
  EXPECT_FALSE(pts[4].pareto_median);  // same error, slower
  EXPECT_TRUE(pts[0].pareto_p95);
  EXPECT_FALSE(pts[1].pareto_p95);  // fast-bad is faster with a smaller p95
  EXPECT_TRUE(pts[3].pareto_p95);
}

TEST(TradeoffStudy, LeafSampleIsDeterministicAndWholeLeaves) {
  const test::TempDir dir;
  const Mesh mesh = load_mesh(test::write_tiny_plant(dir), MeshLoadOptions{}, nullptr);
  const std::vector<uint8_t> all(mesh.triangle_count(), 1);
  EXPECT_EQ(sample_receiver_leaves(mesh, all, 0, 1), all);
  EXPECT_EQ(sample_receiver_leaves(mesh, all, 12, 1), all);
  const std::vector<uint8_t> a = sample_receiver_leaves(mesh, all, 5, 7);
  EXPECT_EQ(a, sample_receiver_leaves(mesh, all, 5, 7));
  EXPECT_NE(a, sample_receiver_leaves(mesh, all, 5, 8));
  std::vector<int> per_leaf(mesh.leaves.size(), -1);
  for (std::size_t t = 0; t < a.size(); ++t) {
    int& v = per_leaf[mesh.triangle_leaf[t]];
    if (v < 0) v = a[t];
    EXPECT_EQ(v, a[t]) << "a leaf is split by the sample";
  }
  EXPECT_EQ(std::count(per_leaf.begin(), per_leaf.end(), 1), 5);
  // Non-receivers never become receivers.
  std::vector<uint8_t> some = all;
  for (std::size_t t = 0; t < some.size(); ++t) some[t] = mesh.triangle_leaf[t] < 3;
  const std::vector<uint8_t> b = sample_receiver_leaves(mesh, some, 2, 1);
  for (std::size_t t = 0; t < b.size(); ++t) EXPECT_LE(b[t], some[t]);
}

TEST(TradeoffStudy, RejectsBadOptions) {
  TradeoffOptions o;
  o.lights = {17};
  EXPECT_THROW(validate(o), InputError);
  o = {};
  o.samples = {3};
  EXPECT_THROW(validate(o), InputError);
  o = {};
  o.steps = {0};
  EXPECT_THROW(validate(o), InputError);
  o = {};
  o.baselines = {"uniform:0"};
  EXPECT_THROW(validate(o), InputError);
  o = {};
  EXPECT_NO_THROW(validate(o));
}

TradeoffOptions clear_morning(int base_steps) {
  TradeoffOptions o;
  o.conditions.model = parse_sky_model("cie:12");
  o.conditions.site = {51.97, 5.67, 0.0};
  o.conditions.timing = SunTiming::kSpan;
  o.conditions.from = parse_utc_time("2026-06-21T06:00Z");
  o.conditions.to = parse_utc_time("2026-06-21T12:00Z");
  o.conditions.steps = base_steps;
  o.sky_label = "clear morning";
  o.lights = {16, 256};
  o.samples = {1, 4};
  o.steps = {3, 30};
  o.step_lights = {16};
  o.max_rays_per_triangle = 256;  // leaves out p = 256, m = 4
  o.baselines = {"uniform:9"};
  o.reference.samples_per_side = 128;
  o.reference.target_relative_se = 0.004;
  o.reference_steps = 600;
  o.reference_diffuse_steps = 60;
  return o;
}

TEST(TradeoffStudy, SweepOnATinyPlantUnderASpan) {
  const test::TempDir dir;
  const std::string plant = test::write_tiny_plant(dir);
  const TradeoffStudy s = run_tradeoff_study(plant, ScoreOptions{}, clear_morning(30));
  EXPECT_TRUE(s.span);
  EXPECT_EQ(s.leaves, 12u);
  EXPECT_FALSE(s.leaf_subset);
  EXPECT_TRUE(s.reference.converged);
  EXPECT_GT(s.diffuse_fraction, 0.05);
  EXPECT_LT(s.diffuse_fraction, 0.6);
  // Grid: (16,1) (16,4) (256,1); n sweep at p = 16: n = 3 (n = 30 is the grid's); baseline.
  ASSERT_EQ(s.points.size(), 5u);
  ASSERT_EQ(s.skipped.size(), 1u);
  EXPECT_EQ(s.skipped[0], "p=256 m=4 n=30");
  auto find = [&](const std::string& label) -> const TradeoffPoint& {
    for (const TradeoffPoint& p : s.points)
      if (p.label == label) return p;
    ADD_FAILURE() << "no point " << label;
    return s.points.front();
  };
  const TradeoffPoint& coarse = find("p=16 m=1 n=30");
  const TradeoffPoint& fine = find("p=256 m=1 n=30");
  const TradeoffPoint& few_steps = find("p=16 m=1 n=3");
  const TradeoffPoint& uniform = find("uniform-9 (reconstruction)");
  for (const TradeoffPoint& p : s.points) {
    EXPECT_TRUE(std::isfinite(p.error.median) && std::isfinite(p.error.p95) && std::isfinite(p.error.total)) << p.label;
    EXPECT_GT(p.rays, 0u) << p.label;
    EXPECT_EQ(p.error.compared, 12u) << p.label;
  }
  // More lights, fewer errors; three time steps miss the sun's path.
  EXPECT_LT(fine.error.median, coarse.error.median);
  EXPECT_GT(few_steps.error.p95, coarse.error.p95);
  EXPECT_GT(uniform.error.median, fine.error.median);
  // The finest sky is close to the reference (its s.e. 0.4 %, the sky's own error ~1 %).
  EXPECT_LT(fine.error.median, 0.03);
  EXPECT_GT(fine.rays, coarse.rays);
  EXPECT_EQ(uniform.family, "baseline");
  EXPECT_TRUE(std::any_of(s.points.begin(), s.points.end(), [](const TradeoffPoint& p) { return p.pareto_median; }));

  // Outputs: one CSV row per point, a picture of three panels.
  const std::string csv = tradeoff_csv(s);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 6);
  EXPECT_EQ(csv.find("nan"), std::string::npos);
  const RgbImage im = tradeoff_plot(s).to_image();
  EXPECT_EQ(im.width, 3 * 640);
  const std::vector<std::string> files = write_tradeoff_outputs(s, dir / "out", "tiny");
  ASSERT_EQ(files.size(), 4u);
  for (const std::string& f : files) EXPECT_TRUE(std::filesystem::exists(f)) << f;
  EXPECT_NE(test::read_file(files[3]).find("\"points\""), std::string::npos);
}

TEST(TradeoffStudy, InstantSkyHasNoStepSweep) {
  const test::TempDir dir;
  const std::string plant = test::write_tiny_plant(dir);
  TradeoffOptions o = clear_morning(30);
  o.conditions.timing = SunTiming::kInstant;
  o.conditions.at = parse_utc_time("2026-06-21T10:00Z");
  o.lights = {16};
  o.samples = {1};
  o.baselines = {};
  o.leaf_sample = 4;
  const TradeoffStudy s = run_tradeoff_study(plant, ScoreOptions{}, o);
  EXPECT_FALSE(s.span);
  ASSERT_EQ(s.points.size(), 1u);
  EXPECT_EQ(s.points[0].steps, 0);
  EXPECT_EQ(s.leaves, 4u);
  EXPECT_EQ(s.leaves_in_plant, 12u);
  EXPECT_TRUE(s.leaf_subset);
}

}  // namespace
}  // namespace skyleaf
