// `skyleaf compare`: the baseline skies under each basis, a leaf that every sky must
// score alike, the statistics on a hand-worked case, and the command line.
#include "skyleaf/score/compare.h"

#include "cli_run.h"
#include "skyleaf/trace/brute_force_occluder.h"
#include "skyleaf/score/compare_output.h"
#include "skyleaf/sky/discretize.h"
#include "skyleaf/core/error.h"
#include "skyleaf/mesh/mesh_io.h"
#include "skyleaf/sky/sky.h"
#include "skyleaf/trace/visibility.h"
#include "test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace skyleaf {
namespace {

// A clear sky with its sun at 40° from the zenith in the south, and a ground light.
std::vector<Light> clear_sky_lights(double dhi = 100.0, double dni = 700.0) {
  SkyConditions c;
  c.model = parse_sky_model("cie:12");
  c.timing = SunTiming::kFixed;
  c.sun_zenith_rad = deg_to_rad(40.0);
  c.sun_azimuth_rad = deg_to_rad(180.0);
  c.dhi_w_m2 = dhi;
  c.dni_w_m2 = dni;
  DiscretizeOptions o;
  o.lights = 64;
  return make_sky(c, o).lights;
}

const std::vector<std::string> kAllBaselines = {"uniform:1", "uniform:9", "uniform:32", "turtle:16",
                                                "turtle:46", "turtle:46:uoc"};
const CompareBasis kAllBases[] = {CompareBasis::kDiffuseOnly, CompareBasis::kKeepSun, CompareBasis::kGlobal};

CompareOptions options_with(const std::vector<std::string>& names, CompareBasis basis) {
  CompareOptions o;
  for (const std::string& n : names) o.baselines.push_back(parse_baseline(n));
  o.basis = basis;
  return o;
}

TEST(Compare, BaselineSkyHasNEqualLightsAndTheReferencesHorizontalIrradiance) {
  const std::vector<Light> ref = clear_sky_lights();
  const ReferenceBudget b = reference_budget(ref);
  ASSERT_GT(b.sun_lights, 0u);
  ASSERT_GT(b.ground_lights, 0u);
  for (CompareBasis basis : kAllBases)
    for (int n : {1, 9, 32}) {
      const std::vector<Light> sky = baseline_sky(parse_baseline("uniform:" + std::to_string(n)), ref, basis);
      const std::vector<Light> kept = kept_lights(ref, basis);
      ASSERT_EQ(sky.size(), static_cast<std::size_t>(n) + kept.size());
      double own = 0.0;
      for (int k = 0; k < n; ++k) {
        EXPECT_EQ(sky[static_cast<std::size_t>(k)].kind, LightKind::kSky);
        EXPECT_EQ(sky[static_cast<std::size_t>(k)].excitance, sky[0].excitance);
        own += sky[static_cast<std::size_t>(k)].excitance * sky[static_cast<std::size_t>(k)].direction.z;
      }
      const double want =
          b.diffuse_horizontal + (basis == CompareBasis::kGlobal ? b.direct_horizontal : 0.0);
      EXPECT_NEAR(own, want, 1e-12 * want) << compare_basis_name(basis) << " " << n;
      // The kept lights follow unchanged, with fresh ids.
      for (std::size_t k = 0; k < kept.size(); ++k) {
        EXPECT_EQ(sky[static_cast<std::size_t>(n) + k].excitance, kept[k].excitance);
        EXPECT_EQ(sky[static_cast<std::size_t>(n) + k].id, n + static_cast<int>(k));
      }
    }
  EXPECT_EQ(kept_lights(ref, CompareBasis::kDiffuseOnly).size(), 0u);
  EXPECT_EQ(kept_lights(ref, CompareBasis::kKeepSun).size(), b.sun_lights + b.ground_lights);
  EXPECT_EQ(kept_lights(ref, CompareBasis::kGlobal).size(), b.ground_lights);
}

TEST(Compare, AReferenceWithoutDiffuseLightIsAnInputError) {
  const std::vector<Light> sun_only = clear_sky_lights(0.0, 700.0);
  ASSERT_EQ(reference_budget(sun_only).sky_lights, 0u);
  EXPECT_THROW(baseline_sky(parse_baseline("uniform:9"), sun_only, CompareBasis::kDiffuseOnly), InputError);
  EXPECT_THROW(baseline_sky(parse_baseline("uniform:9"), sun_only, CompareBasis::kKeepSun), InputError);
  EXPECT_EQ(baseline_sky(parse_baseline("uniform:9"), sun_only, CompareBasis::kGlobal).size(), 10u)
      << "global spreads the sun over the baseline";
}

// A horizontal square open to the whole sky, and a south-facing vertical one far
// enough away that neither shades the other.
Mesh two_open_leaves() {
  Mesh m;
  auto quad = [&](const std::array<Vec3, 4>& p, const std::string& name) {
    const uint32_t base = static_cast<uint32_t>(m.positions.size());
    m.positions.insert(m.positions.end(), p.begin(), p.end());
    const uint32_t leaf = static_cast<uint32_t>(m.leaves.size());
    m.leaves.push_back({name, -1, true});
    for (const auto& t : {std::array<uint32_t, 3>{base, base + 1, base + 2}, std::array<uint32_t, 3>{base, base + 2, base + 3}}) {
      m.triangles.push_back(t);
      m.triangle_leaf.push_back(leaf);
      m.triangle_source_face.push_back(static_cast<uint32_t>(m.triangle_source_face.size()));
    }
  };
  quad({Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{1, 1, 0}, Vec3{0, 1, 0}}, "flat");
  quad({Vec3{20, 0, 0}, Vec3{21, 0, 0}, Vec3{21, 0, 1}, Vec3{20, 0, 1}}, "upright");
  return m;
}

TEST(Compare, UnshadedHorizontalLeafScoresTheSameUnderEveryBaseline) {
  const Mesh mesh = two_open_leaves();
  const EmbreeScene scene(mesh);
  const std::vector<Light> ref = clear_sky_lights();
  for (CompareBasis basis : kAllBases) {
    const PlantComparison c = compare_mesh(mesh, {}, ref, scene, options_with(kAllBaselines, basis));
    ASSERT_EQ(c.reference.size(), 2u);
    ASSERT_EQ(c.baselines.size(), kAllBaselines.size());
    ASSERT_EQ(c.reference[0].name, "flat");
    for (const BaselineComparison& b : c.baselines) {
      EXPECT_NEAR(b.leaves[0].flux_w, c.reference[0].flux_w, 1e-12 * c.reference[0].flux_w)
          << b.spec.name() << " " << compare_basis_name(basis);
      EXPECT_NEAR(b.relative[0], 0.0, 1e-12);
      // The upright leaf sees the sky sideways: there the layouts do differ.
      EXPECT_GT(std::abs(b.relative[1]), 1e-3) << b.spec.name() << " " << compare_basis_name(basis);
    }
  }
  // What the flat leaf gets, basis by basis: the sky lights' horizontal irradiance,
  // plus the sun's on its top and the ground light on its underside.
  const ReferenceBudget b = reference_budget(ref);
  const PlantComparison diffuse = compare_mesh(mesh, {}, ref, scene, options_with({"uniform:9"}, CompareBasis::kDiffuseOnly));
  EXPECT_NEAR(diffuse.reference[0].flux_w, b.diffuse_horizontal, 1e-12 * b.diffuse_horizontal);
  const PlantComparison keep = compare_mesh(mesh, {}, ref, scene, options_with({"uniform:9"}, CompareBasis::kKeepSun));
  const double all = b.diffuse_horizontal + b.direct_horizontal + b.ground_excitance;
  EXPECT_NEAR(keep.reference[0].flux_w, all, 1e-12 * all);
}

TEST(Compare, TracingInPartsEqualsTracingTheWholeSky) {
  const Mesh mesh = two_open_leaves();
  const BruteForceOccluder occ(mesh);
  const std::vector<Light> ref = clear_sky_lights();
  const PlantComparison c = compare_mesh(mesh, {}, ref, occ, options_with({"uniform:9"}, CompareBasis::kKeepSun));
  const FluxResult whole = compute_flux(mesh, {}, ref, occ, {});
  const FluxResult base = compute_flux(mesh, {}, c.baselines[0].lights, occ, {});
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    EXPECT_NEAR(c.reference_flux.triangles[t].total_w(), whole.triangles[t].total_w(), 1e-12 * whole.triangles[t].total_w());
    EXPECT_NEAR(c.baselines[0].flux.triangles[t].total_w(), base.triangles[t].total_w(), 1e-12 * base.triangles[t].total_w());
    EXPECT_NEAR(c.reference_flux.triangles[t].sun_w, whole.triangles[t].sun_w, 1e-9);
  }
  EXPECT_EQ(c.rays, whole.rays + base.rays - compute_flux(mesh, {}, kept_lights(ref, CompareBasis::kKeepSun), occ, {}).rays);
}

TEST(Compare, StatisticsOnAHandWorkedCase) {
  // Four leaves of 1 m². Reference flux {10, 20, 0, 40}, baseline {12, 12, 1, 40}.
  // Relative differences {+0.2, −0.4, undefined, 0}: |.| sorted {0, 0.2, 0.4} →
  // median 0.2, p95: h = 2·0.95 = 1.9 → 0.2 + 0.9·0.2 = 0.38, max 0.4; one of three over.
  // Totals 70 → 65: −1/14. Ranks (1 = brightest): reference {3, 2, 4, 1}, baseline
  // {2.5, 2.5, 4, 1}; about the mean 2.5: (.5 −.5 1.5 −1.5)·(0 0 1.5 −1.5) = 4.5,
  // Σa² = 5, Σb² = 4.5 → ρ = √0.9. Rank changes {.5, .5, 0, 0} > 0.1·4 = 0.4: half.
  // Top ⌈0.4⌉ = 1 leaf: leaf 3 under both → overlap 1.
  const LeafComparisonStats s = compare_leaf_values({10, 20, 0, 40}, {12, 12, 1, 40}, {1, 1, 1, 1}, 0.10, 0.10);
  EXPECT_EQ(s.leaves, 4u);
  EXPECT_EQ(s.leaves_compared, 3u);
  EXPECT_DOUBLE_EQ(s.reference_total_w, 70.0);
  EXPECT_DOUBLE_EQ(s.baseline_total_w, 65.0);
  EXPECT_NEAR(s.total_relative_difference, -5.0 / 70.0, 1e-15);
  EXPECT_NEAR(s.median_abs_relative, 0.2, 1e-15);
  EXPECT_NEAR(s.p95_abs_relative, 0.38, 1e-15);
  EXPECT_NEAR(s.max_abs_relative, 0.4, 1e-15);
  EXPECT_NEAR(s.share_over_scored, 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(s.spearman, std::sqrt(0.9), 1e-15);
  EXPECT_DOUBLE_EQ(s.rank_move_threshold, 0.4);
  EXPECT_DOUBLE_EQ(s.share_rank_moved, 0.5);
  EXPECT_EQ(s.top_k, 1u);
  EXPECT_DOUBLE_EQ(s.top_overlap, 1.0);
}

TEST(Compare, RanksAreByIrradianceNotFlux) {
  // Leaf 1 has twice the flux on four times the area: less light per m².
  const LeafComparisonStats s = compare_leaf_values({10, 20, 30}, {10, 20, 30}, {1, 4, 1}, 0.5, 0.1);
  EXPECT_DOUBLE_EQ(s.spearman, 1.0);
  // Baseline: leaf 1 now 44 W on 4 m² = 11 W/m², above leaf 0: ranks {2,3,1} → {3,2,1},
  // ρ = 0.5 by irradiance; by flux the ranks would be {3,2,1} → {3,1,2}, also 0.5, but the
  // top-2 sets differ: by irradiance {2,0} → {2,1} (overlap ½), by flux {2,1} → {1,2} (1).
  const LeafComparisonStats t = compare_leaf_values({10, 20, 30}, {10, 44, 30}, {1, 4, 1}, 0.5, 0.1);
  EXPECT_NEAR(t.spearman, 0.5, 1e-15);
  EXPECT_EQ(t.top_k, 2u);
  EXPECT_DOUBLE_EQ(t.top_overlap, 0.5);
}

TEST(Compare, OptionsAreValidated) {
  CompareOptions o;
  EXPECT_THROW(validate(o), InputError);
  o = options_with({"uniform:9", "turtle:46:soc", "turtle:46"}, CompareBasis::kDiffuseOnly);
  EXPECT_THROW(validate(o), InputError) << "turtle:46 and turtle:46:soc are the same sky";
}

// ---- the command line ----

using Result = test::CliResult;
Result run(const std::vector<std::string>& args) { return test::run_cli(args); }

// Two leaves: the upper one shades the lower one's centroids (as in cli_score_test).
const char* kTwoLeaves =
    "v -0.5 -0.5 0\nv 0.5 -0.5 0\nv 0.5 0.5 0\nv -0.5 0.5 0\n"
    "v -0.3 -0.3 0.3\nv 0.3 -0.3 0.3\nv 0.3 0.3 0.3\nv -0.3 0.3 0.3\n"
    "g lower\nf 1 2 3 4\ng upper\nf 5 6 7 8\n";

void write(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
}

TEST(CliCompare, WritesTableStatisticsPlotAndMesh) {
  test::TempDir dir;
  write(dir / "plant.obj", kTwoLeaves);
  const Result r = run({"compare", dir / "plant.obj", "--sun-zenith", "30", "--dhi", "100", "--dni", "800", "-p", "64",
                        "--baseline", "uniform:9", "-b", "turtle:46", "--keep-sun", "-o", dir / "out", "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"plant.compare.csv", "plant.compare.json", "plant.compare.png", "plant.compare.ply"})
    EXPECT_TRUE(std::filesystem::exists(dir / ("out/" + std::string(f)))) << f;
  const nlohmann::json j = nlohmann::json::parse(test::read_file(dir / "out/plant.compare.json"));
  EXPECT_EQ(j["basis"]["name"], "keep-sun");
  ASSERT_EQ(j["baselines"].size(), 2u);
  EXPECT_EQ(j["baselines"][0]["label"], "uniform-9 (reconstruction)");
  EXPECT_EQ(j["baselines"][0]["lights"]["sky"], 9);
  EXPECT_EQ(j["baselines"][0]["lights"]["sun"], 1);
  EXPECT_EQ(j["baselines"][1]["label"], "turtle-46 SOC (CARIBU)");
  EXPECT_EQ(j["baselines"][0]["stats"]["leaves"], 2);
  // The upper leaf is open to the sky and horizontal: no baseline changes it.
  const std::string csv = test::read_file(dir / "out/plant.compare.csv");
  EXPECT_NE(csv.find("# basis keep-sun"), std::string::npos);
  std::istringstream lines(csv);
  std::string line;
  int rows = 0;
  while (std::getline(lines, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("leaf_id", 0) == 0) continue;
    ++rows;
    std::vector<std::string> c;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) c.push_back(cell);
    ASSERT_EQ(c.size(), 6u + 2u * 4u) << line;
    if (c[1] == "upper") {
      EXPECT_NEAR(std::stod(c[8]), 0.0, 1e-9) << line;
      EXPECT_NEAR(std::stod(c[12]), 0.0, 1e-9) << line;
    }
  }
  EXPECT_EQ(rows, 2);
  const auto props = read_ply_face_properties(dir / "out/plant.compare.ply");
  bool has_rel = false;
  for (const auto& [name, values] : props) {
    has_rel |= name == "uniform_9_relative_difference";
    EXPECT_EQ(values.size(), 4u) << name;
  }
  EXPECT_TRUE(has_rel);
}

TEST(CliCompare, ReadsASkyDirectoryAndRefusesSkyFlagsWithIt) {
  test::TempDir dir;
  write(dir / "plant.obj", kTwoLeaves);
  ASSERT_EQ(run({"sky", "-q", "--at", "2026-06-21T10:00Z", "-p", "64", "--map-size", "16", "-o", dir / "sky"}).code, 0);
  const Result r = run({"compare", dir / "plant.obj", "--sky", dir / "sky", "-o", dir / "out", "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(test::read_file(dir / "out/plant.compare.json"));
  ASSERT_EQ(j["baselines"].size(), 2u) << "uniform:9 and uniform:32 by default";
  EXPECT_EQ(j["baselines"][1]["name"], "uniform:32");
  EXPECT_EQ(j["basis"]["name"], "diffuse-only");
  const Result both = run({"compare", dir / "plant.obj", "--sky", dir / "sky", "--lat", "10", "-o", dir / "out2"});
  EXPECT_EQ(both.code, 2);
  EXPECT_NE(both.err.find("cannot be combined"), std::string::npos) << both.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out2"));
}

TEST(CliCompare, BadInputGetsExitCodeTwoAndNoOutput) {
  test::TempDir dir;
  write(dir / "plant.obj", kTwoLeaves);
  const std::vector<std::vector<std::string>> cases = {
      {"--baseline", "uniform:0"},
      {"--baseline", "turtle:17"},
      {"--baseline", "foo"},
      {"--baseline", "uniform:9", "--baseline", "uniform:9"},
      {"--keep-sun", "--global"},
      {"--receivers", "leaf_.*"},
      {"--samples", "3"},
      {"--dhi", "0", "--dni", "800"},  // a sun and no diffuse light: nothing to compare
  };
  for (const std::vector<std::string>& extra : cases) {
    std::vector<std::string> args = {"compare", dir / "plant.obj", "--sun-zenith", "30", "-p", "16", "-o", dir / "out"};
    args.insert(args.end(), extra.begin(), extra.end());
    const Result r = run(args);
    EXPECT_EQ(r.code, 2) << extra[0] << " " << extra[1] << ": " << r.err;
    EXPECT_FALSE(r.err.empty());
    EXPECT_FALSE(std::filesystem::exists(dir / "out")) << extra[1] << ": output written despite bad input";
  }
  const Result missing = run({"compare", dir / "none.obj", "--sun-zenith", "30", "-o", dir / "out"});
  EXPECT_EQ(missing.code, 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(CliCompare, BundledPlantUnderTurtleAndUniform) {
  const std::string rosette = test::test_data("../../data/plants/rosette.obj");
  if (!std::filesystem::exists(rosette)) GTEST_SKIP() << "no " << rosette;
  test::TempDir dir;
  const Result r = run({"compare", rosette, "--receivers", "leaf.*", "--at", "2026-06-21T11:00Z", "-p", "64", "-b",
                        "uniform:9", "-b", "uniform:32", "-b", "turtle:46", "--global", "-o", dir / "out", "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(test::read_file(dir / "out/rosette.compare.json"));
  EXPECT_EQ(j["reference"]["receiving_leaves"], 16);
  for (const auto& b : j["baselines"]) {
    EXPECT_EQ(b["stats"]["leaves"], 16);
    EXPECT_EQ(b["stats"]["top_k"], 2);
    const double rho = b["stats"]["spearman"].get<double>();
    EXPECT_GE(rho, -1.0);
    EXPECT_LE(rho, 1.0);
  }
}

}  // namespace
}  // namespace skyleaf
