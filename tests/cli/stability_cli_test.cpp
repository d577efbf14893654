// The files skyleaf writes at the extremes of issue 5 (docs/stability.md): 1 mm² leaves
// 10 km from the origin under a sun 0.01° above the horizon, and a sky of 100 000 steps
// at p = 65536. No file may hold NaN or Inf, and what is read back must be what was
// computed.
#include "cli_run.h"

#include "skyleaf/report/exr.h"
#include "skyleaf/trace/leaf_flux.h"
#include "skyleaf/mesh/mesh_io.h"
#include "skyleaf/trace/visibility.h"

#include "scene_builder.h"
#include "stability_checks.h"
#include "test_skies.h"
#include "test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>

namespace skyleaf {
namespace {

// An OBJ with every coordinate to 17 significant digits (write_obj keeps 9: 0.1 mm at
// 10 km), one group per leaf, in triangle order.
void write_exact_obj(const std::string& path, const Mesh& mesh) {
  std::ofstream f(path);
  char buf[96];
  for (const Vec3& p : mesh.positions) {
    std::snprintf(buf, sizeof buf, "v %.17g %.17g %.17g\n", p.x, p.y, p.z);
    f << buf;
  }
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    if (t == 0 || mesh.triangle_leaf[t] != mesh.triangle_leaf[t - 1]) f << "g " << mesh.leaves[mesh.triangle_leaf[t]].name << "\n";
    f << "f " << mesh.triangles[t][0] + 1 << " " << mesh.triangles[t][1] + 1 << " " << mesh.triangles[t][2] + 1 << "\n";
  }
}

// No cell of a text output spells a non-finite number.
void expect_no_nan_text(const std::string& path) {
  std::string text = test::read_file(path);
  ASSERT_FALSE(text.empty()) << path;
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* bad : {"nan", "inf"}) EXPECT_EQ(text.find(bad), std::string::npos) << path << " holds " << bad;
}

// Every number of a JSON document is finite and none is null (nlohmann writes NaN as null).
void expect_finite_json(const nlohmann::json& j, const std::string& where) {
  if (j.is_null()) ADD_FAILURE() << where << " is null";
  if (j.is_number()) {
    EXPECT_TRUE(std::isfinite(j.get<double>())) << where;
  }
  if (j.is_object())
    for (const auto& [key, value] : j.items()) expect_finite_json(value, where + "." + key);
  if (j.is_array())
    for (std::size_t i = 0; i < j.size(); ++i) expect_finite_json(j[i], where + "[" + std::to_string(i) + "]");
}

// `skyleaf score` of the 1 mm scene 10 km out under the sun 0.01° above the horizon: the
// PLY it writes holds the same triangles (their areas to 1e-12) and the fluxes the
// library computes, and no output holds NaN or Inf.
TEST(StabilityCli, ScoresMillimetreLeavesTenKilometresOutAtSunrise) {
  test::TempDir dir;
  Mesh mesh = test::shading_scene(1.0 / 200.0);
  for (Vec3& v : mesh.positions) v += Vec3{1e4, 1e4, 0.0};
  write_exact_obj(dir / "plant.obj", mesh);
  const test::CliResult r = test::run_cli({"score", dir / "plant.obj", "--sun-zenith", "89.99", "--sun-azimuth", "90",
                                           "--dhi", "20", "--dni", "100", "-p", "1024", "--samples", "16", "-o",
                                           dir / "out", "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  expect_no_nan_text(dir / "out/plant.leaves.csv");
  expect_finite_json(nlohmann::json::parse(test::read_file(dir / "out/plant.summary.json")), "summary");

  const Mesh back = load_mesh(dir / "out/plant.ply", {}, nullptr);
  ASSERT_EQ(back.triangle_count(), mesh.triangle_count());
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    EXPECT_NEAR(triangle_area(back, t), triangle_area(mesh, t), 1e-12 * triangle_area(mesh, t)) << "triangle " << t;

  const Sky sky = test::sky_of(test::fixed_sun("cie:12", deg_to_rad(89.99), deg_to_rad(90.0), 20.0, 100.0), 1024);
  const FluxResult expected = compute_flux(mesh, {}, sky.lights, EmbreeScene(mesh), test::samples(16));
  const auto props = read_ply_face_properties(dir / "out/plant.ply");
  bool has_flux = false;
  for (const auto& [name, values] : props) {
    ASSERT_EQ(values.size(), mesh.triangle_count()) << name;
    for (double v : values) EXPECT_TRUE(std::isfinite(v)) << name;
    if (name != "flux_w") continue;
    has_flux = true;
    for (std::size_t t = 0; t < values.size(); ++t)
      EXPECT_NEAR(values[t], expected.triangles[t].total_w(), 1e-12 * expected.triangles[t].total_w()) << t;
  }
  EXPECT_TRUE(has_flux);
}

// `skyleaf sky` over the longest day in 100 000 steps with 65 536 lights, then scored
// from its directory: every light, map pixel and number written is finite.
TEST(StabilityCli, SkyOfAHundredThousandStepsAndTheFinestFaces) {
  test::TempDir dir;
  const test::CliResult sky = test::run_cli({"sky", "--model", "uniform", "--from", "2026-06-21T03:00Z", "--to",
                                             "2026-06-21T21:00Z", "--steps", "100000", "-p", "65536", "--map-size",
                                             "16", "-o", dir / "sky", "-q"});
  ASSERT_EQ(sky.code, 0) << sky.err;
  expect_no_nan_text(dir / "sky/lights.csv");
  const nlohmann::json j = nlohmann::json::parse(test::read_file(dir / "sky/sky.json"));
  expect_finite_json(j, "sky.json");
  EXPECT_LT(std::abs(j["relative_difference"].get<double>()), 1e-9);
  for (const char* map : {"sky_radiance.exr", "sky_lights.exr"}) {
    const FloatImage image = read_exr(dir / ("sky/" + std::string(map)));
    EXPECT_EQ(image.width, 16) << map;
    for (float v : image.pixels) EXPECT_TRUE(std::isfinite(v)) << map;
  }
  write_exact_obj(dir / "plant.obj", test::shading_scene(1.0));
  const test::CliResult score =
      test::run_cli({"score", dir / "plant.obj", "--sky", dir / "sky", "-o", dir / "out", "-q"});
  ASSERT_EQ(score.code, 0) << score.err;
  expect_no_nan_text(dir / "out/plant.leaves.csv");
  expect_finite_json(nlohmann::json::parse(test::read_file(dir / "out/plant.summary.json")), "summary");
}

}  // namespace
}  // namespace skyleaf
