// `skyleaf sky` and `skyleaf score` when their output cannot be written: a disk that
// fills (RLIMIT_FSIZE in a child running the binary, so writes fail with EFBIG) and an
// output folder that cannot be made (its parent is a regular file; root ignores
// permissions, so that is how a test gets an unusable folder). Each exits 1 (IoError,
// apps/cli.cpp) naming the file or folder; every output completed before the fault
// stays whole, an older output of the same name is left untouched, and no temporary or
// half-written file is left under a final name.
#include "child_process.h"
#include "cli_run.h"
#include "skyleaf/report/exr.h"
#include "skyleaf/sky/lights_io.h"
#include "skyleaf/mesh/mesh_io.h"
#include "test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace skyleaf {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

// Every file of `dir` by name, with its bytes.
std::map<std::string, std::string> snapshot(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out[e.path().filename().string()] = test::read_file(e.path().string());
  return out;
}

void expect_no_temporaries(const std::string& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << "left behind: " << e.path();
}

std::vector<std::string> sky_args(const std::string& zenith, const std::string& dir) {
  return {"sky", "--sun-zenith", zenith, "--sun-azimuth", "180", "--dhi", "100", "--dni", "800",
          "-p",  "64",           "--map-size", "64", "-o", dir, "-q"};
}

// At p = 64 with 64-pixel maps lights.csv is ~7 kB, sky.json ~2 kB and
// sky_radiance.exr ~15 kB (written third): a 10 kB limit stops the run there.
constexpr rlim_t kSkyLimit = 10000;

TEST(CliOutputFaults, SkyOnAFullDiskKeepsWhatItFinishedAndTheOldMaps) {
  TempDir dir;
  const std::string out = dir / "sky";
  ASSERT_EQ(test::run_cli(sky_args("60", out)).code, 0);
  const auto before = snapshot(out);
  ASSERT_EQ(before.size(), 6u);
  ASSERT_GT(before.at("sky_radiance.exr").size(), kSkyLimit);
  ASSERT_LT(before.at("lights.csv").size(), kSkyLimit);

  const test::BinaryResult r = test::run_binary_with_file_limit(sky_args("20", out), kSkyLimit, dir / "err.txt");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("cannot write EXR '" + out + "/sky_radiance.exr'"), std::string::npos) << r.err;
  expect_no_temporaries(out);
  const auto after = snapshot(out);
  EXPECT_EQ(after.size(), 6u);
  // Written before the fault: the new sky's, complete.
  EXPECT_NE(after.at("lights.csv"), before.at("lights.csv"));
  EXPECT_FALSE(read_lights_csv(out + "/lights.csv").lights.empty());
  EXPECT_NEAR(nlohmann::json::parse(after.at("sky.json"))["inputs"]["sun_zenith_deg"].get<double>(), 20.0, 1e-9);
  // Not reached: the old run's, byte for byte, and still readable.
  for (const char* name : {"sky_radiance.exr", "sky_radiance.png", "sky_lights.exr", "sky_lights.png"})
    EXPECT_EQ(after.at(name), before.at(name)) << name;
  EXPECT_EQ(read_exr(out + "/sky_radiance.exr").width, 64);
}

TEST(CliOutputFaults, ScoreOnAFullDiskKeepsTheFinishedPlantsAndTheOldMesh) {
  TempDir dir;
  test::write_file(dir / "small.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\ng blade\nf 1 2 3 4\n");
  const std::string big = std::string(SKYLEAF_TEST_DATA) + "/../../data/plants/rosette.obj";
  const std::string sky = dir / "sky";
  ASSERT_EQ(test::run_cli(sky_args("30", sky)).code, 0);
  const std::string out = dir / "out";
  // A first, complete run of the big plant, whose mesh the failing run must not touch.
  ASSERT_EQ(test::run_cli({"score", big, "--sky", sky, "-o", out, "-q"}).code, 0);
  const std::string old_ply = test::read_file(out + "/rosette.ply");
  ASSERT_GT(old_ply.size(), 100000u);  // ~250 kB: over the limit below

  const test::BinaryResult r = test::run_binary_with_file_limit(
      {"score", dir / "small.obj", big, "--sky", sky, "--samples", "4", "-o", out, "-q"}, 100000, dir / "err.txt");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("cannot write '" + out + "/rosette.ply'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("File too large"), std::string::npos) << r.err;
  expect_no_temporaries(out);
  // The plant scored before the fault: all three outputs, complete.
  EXPECT_EQ(load_mesh(out + "/small.ply", {}, nullptr).triangle_count(), 2u);
  EXPECT_NE(test::read_file(out + "/small.leaves.csv").find("\n0,component_0,2,1,"), std::string::npos);  // 1 m2
  EXPECT_EQ(nlohmann::json::parse(test::read_file(out + "/small.summary.json"))["inputs"]["samples_per_triangle"], 4);
  // The plant it failed on: the old mesh is the old run's, byte for byte.
  EXPECT_EQ(test::read_file(out + "/rosette.ply"), old_ply);
}

TEST(CliOutputFaults, AnOutputFolderThatCannotBeMadeFailsBeforeAnyWork) {
  TempDir dir;
  test::write_file(dir / "plain", "a regular file where a folder should go");
  test::write_file(dir / "plant.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n");
  const std::string bad = dir / "plain/out";
  for (const std::vector<std::string>& args :
       {sky_args("30", bad), std::vector<std::string>{"score", dir / "plant.obj", "--sun-zenith", "30", "--dhi",
                                                      "100", "--dni", "800", "-p", "16", "-o", bad, "-q"}}) {
    const test::CliResult r = test::run_cli(args);
    EXPECT_EQ(r.code, 1) << args[0] << ": " << r.err;
    EXPECT_NE(r.err.find("cannot use output directory '" + bad + "': '" + (dir / "plain") + "' is not a directory"),
              std::string::npos)
        << r.err;
  }
  EXPECT_EQ(test::read_file(dir / "plain"), "a regular file where a folder should go");
}

}  // namespace
}  // namespace skyleaf
