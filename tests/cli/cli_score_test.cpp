// `skyleaf score` as a user meets it: the files it writes, and bad input refused
// with exit code 2 and no output.
#include "cli_run.h"

#include "skyleaf/mesh/mesh_io.h"
#include "test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace skyleaf {
namespace {

using Result = test::CliResult;
Result run(const std::vector<std::string>& args) { return test::run_cli(args); }

void write(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
}

// Two leaves: a 1 m square at z = 0 and a 0.6 m one above it that covers both of the
// lower leaf's triangle centroids (±1/6 m), the sample points at m = 1.
const char* kTwoLeaves =
    "v -0.5 -0.5 0\nv 0.5 -0.5 0\nv 0.5 0.5 0\nv -0.5 0.5 0\n"
    "v -0.3 -0.3 0.3\nv 0.3 -0.3 0.3\nv 0.3 0.3 0.3\nv -0.3 0.3 0.3\n"
    "g lower\nf 1 2 3 4\ng upper\nf 5 6 7 8\n";

TEST(CliScore, WritesTheMeshTableSummaryAndPicture) {
  test::TempDir dir;
  write(dir / "plant.obj", kTwoLeaves);
  const Result r = run({"score", dir / "plant.obj", "--sun-zenith", "0", "--dhi", "100", "--dni", "800", "-p", "64",
                        "--ground", "none", "--render", "-o", dir / "out", "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"plant.ply", "plant.leaves.csv", "plant.summary.json", "plant.png"})
    EXPECT_TRUE(std::filesystem::exists(dir / ("out/" + std::string(f)))) << f;

  const nlohmann::json j = nlohmann::json::parse(test::read_file(dir / "out/plant.summary.json"));
  EXPECT_EQ(j["faces"]["in_file"], 2);
  EXPECT_EQ(j["faces"]["scored"], 2);
  EXPECT_EQ(j["counts"]["triangles"], 4);
  EXPECT_EQ(j["counts"]["receiving_leaves"], 2);
  // The upper leaf is unshaded: its flux is (DHI + DNI)·A; the lower one is in its
  // shadow at both sample points.
  std::istringstream csv(test::read_file(dir / "out/plant.leaves.csv"));
  std::string line;
  double upper_flux = -1, lower_sun = -1;
  while (std::getline(csv, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("leaf_id", 0) == 0) continue;
    std::vector<std::string> c;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) c.push_back(cell);
    if (c[1] == "upper") upper_flux = std::stod(c[4]);
    if (c[1] == "lower") lower_sun = std::stod(c[6]);
  }
  EXPECT_NEAR(upper_flux, 900.0 * 0.36, 1e-6 * 900.0 * 0.36);
  EXPECT_EQ(lower_sun, 0.0) << "the upper leaf shades the lower one's sample points";

  const auto props = read_ply_face_properties(dir / "out/plant.ply");
  bool has_flux = false;
  for (const auto& [name, values] : props) {
    has_flux |= name == "flux_w";
    EXPECT_EQ(values.size(), 4u) << name;
    for (double v : values) EXPECT_TRUE(std::isfinite(v)) << name;
  }
  EXPECT_TRUE(has_flux);
}

TEST(CliScore, ReadsASkyDirectory) {
  test::TempDir dir;
  write(dir / "plant.obj", kTwoLeaves);
  ASSERT_EQ(run({"sky", "-q", "--at", "2026-06-21T10:00Z", "-p", "64", "--map-size", "16", "-o", dir / "sky"}).code, 0);
  const Result r = run({"score", dir / "plant.obj", "--sky", dir / "sky", "-o", dir / "out", "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  const Result both = run({"score", dir / "plant.obj", "--sky", dir / "sky", "--lat", "10", "-o", dir / "out2"});
  EXPECT_EQ(both.code, 2);
  EXPECT_NE(both.err.find("cannot be combined"), std::string::npos) << both.err;
}

void expect_bad_plant(const std::string& name, const std::string& content, const std::string& fragment,
                      std::vector<std::string> extra = {}) {
  test::TempDir dir;
  const std::string path = dir / name;
  if (!content.empty()) write(path, content);
  std::vector<std::string> args = {"score", path, "--sun-zenith", "30", "-p", "16", "-o", dir / "out"};
  args.insert(args.end(), extra.begin(), extra.end());
  const Result r = run(args);
  EXPECT_EQ(r.code, 2) << name << ": " << r.err;
  EXPECT_NE(r.err.find(fragment), std::string::npos) << name << ": stderr " << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out")) << name << ": output written despite bad input";
}

TEST(CliScore, BadInputGetsExitCodeTwoAndNoOutput) {
  expect_bad_plant("missing.obj", "", "does not exist");
  expect_bad_plant("plant.stl", "solid x\nendsolid x\n", ".stl");
  expect_bad_plant("nan.obj", "v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n", "nan.obj");
  expect_bad_plant("empty.obj", "v 0 0 0\nv 1 0 0\n", "no faces");
  expect_bad_plant("truncated.ply",
                   "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                   "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n",
                   "truncated.ply");
  expect_bad_plant("plant.obj", kTwoLeaves, "matches none", {"--receivers", "leaf_.*"});
  expect_bad_plant("plant.obj", kTwoLeaves, "not a square", {"--samples", "3"});
  expect_bad_plant("plant.obj", kTwoLeaves, "--up", {"--up", "x"});
  expect_bad_plant("plant.obj", kTwoLeaves, "unit", {"--unit", "inch"});
  expect_bad_plant("plant.obj", kTwoLeaves, "view", {"--view", "sideways"});
}

TEST(CliScore, ReceiversSelectLeavesAndTheRestStillShade) {
  test::TempDir dir;
  write(dir / "plant.obj", kTwoLeaves);
  const Result r = run({"score", dir / "plant.obj", "--sun-zenith", "0", "--dhi", "0", "--dni", "1000", "-p", "16",
                        "--ground", "none", "--receivers", "low.*", "-o", dir / "out", "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string csv = test::read_file(dir / "out/plant.leaves.csv");
  EXPECT_EQ(csv.find(",upper,"), std::string::npos);
  EXPECT_NE(csv.find(",lower,"), std::string::npos);
  EXPECT_NE(csv.find("0,lower,2,1,0,0,"), std::string::npos) << "shaded by the non-receiving upper leaf:\n" << csv;
}

TEST(CliScore, ScoresARealPlantWithEveryFaceAccountedFor) {
  const std::string sorghum = std::string(SKYLEAF_SHARED_DIR) + "/plants/sorghum_mccormick_phenomenal/segmentedMesh.ply";
  if (!std::filesystem::exists(sorghum)) GTEST_SKIP() << "no shared plants at " << sorghum;
  test::TempDir dir;
  const Result r = run({"score", sorghum, "--unit", "mm", "--at", "2026-06-21T11:00Z", "-p", "64", "-o", dir / "out", "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(test::read_file(dir / "out/segmentedMesh.summary.json"));
  const auto& f = j["faces"];
  const std::size_t skipped = f["skipped"]["zero_area"].get<std::size_t>() + f["skipped"]["repeated_index"].get<std::size_t>() +
                              f["skipped"]["too_few_corners"].get<std::size_t>();
  EXPECT_EQ(f["in_file"].get<std::size_t>(), 63742u);
  EXPECT_EQ(f["scored"].get<std::size_t>() + skipped, 63742u);
  EXPECT_GT(j["total"]["flux_w"].get<double>(), 0.0);
}

}  // namespace
}  // namespace skyleaf
