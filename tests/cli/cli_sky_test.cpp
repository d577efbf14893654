// The CLI as a user meets it: exit codes, messages, and the files of `skyleaf sky`.
#include "cli_run.h"

#include "skyleaf/core/version.h"
#include "skyleaf/report/exr.h"
#include "skyleaf/sky/lights_io.h"
#include "test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <sstream>

namespace skyleaf {
namespace {

using Result = test::CliResult;
Result run(const std::vector<std::string>& args) { return test::run_cli(args); }

TEST(CliSky, WritesEveryOutput) {
  test::TempDir dir;
  const std::string out = dir / "sky";
  const Result r = run({"sky", "--lat", "45", "--lon", "7", "--from", "2026-06-21T04:00Z", "--to", "2026-06-21T18:00Z",
                        "--steps", "28", "--lights", "64", "--map-size", "64", "-o", out});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"lights.csv", "sky.json", "sky_radiance.exr", "sky_lights.exr", "sky_radiance.png", "sky_lights.png"})
    EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
  for (const auto& e : std::filesystem::directory_iterator(out))
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << "temporary left behind: " << e.path();

  const LightsFile lights = read_lights_csv(out + "/lights.csv");
  const nlohmann::json j = nlohmann::json::parse(test::read_file(out + "/sky.json"));
  EXPECT_EQ(j["p"], 64);
  EXPECT_EQ(j["light_counts"]["total"], lights.lights.size());
  EXPECT_LT(std::abs(j["relative_difference"].get<double>()), 1e-3);
  EXPECT_GT(j["energy"]["global_horizontal_j_m2"].get<double>(), 1e6);
  EXPECT_EQ(j["inputs"]["steps"], 28);
  EXPECT_EQ(j["version"], skyleaf_version());

  ExrMetadata meta;
  const FloatImage img = read_exr(out + "/sky_radiance.exr", &meta);
  EXPECT_EQ(img.width, 64);
  EXPECT_EQ(img.height, 64);
  bool has_units = false;
  for (const auto& [k, v] : meta.strings) has_units |= k == "skyleaf:units" && v == "W m-2 sr-1";
  EXPECT_TRUE(has_units);
  for (float v : img.pixels) ASSERT_TRUE(std::isfinite(v) && v >= 0.0f);
}

TEST(CliSky, RelativeModeSaysItsUnits) {
  test::TempDir dir;
  const Result r = run({"sky", "--relative", "--model", "paper-clear", "--sun-zenith", "15", "--sun-azimuth", "210",
                        "--map-size", "32", "-o", dir / "rel"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(read_lights_csv(dir / "rel/lights.csv").relative);
  const nlohmann::json j = nlohmann::json::parse(test::read_file(dir / "rel/sky.json"));
  EXPECT_NE(j["units"]["excitance"].get<std::string>().find("Lz"), std::string::npos);
  EXPECT_EQ(j["light_counts"]["sun"], 0);
}

// Bad input: exit code 2, a message naming the problem, and no output at all.
void expect_bad_input(std::vector<std::string> args, const std::string& fragment) {
  test::TempDir dir;
  const std::string out = dir / "never";
  args.insert(args.end(), {"-o", out});
  const Result r = run(args);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(fragment), std::string::npos) << "stderr: " << r.err;
  EXPECT_FALSE(std::filesystem::exists(out)) << "output written despite bad input";
}

TEST(CliSky, BadInputGetsExitCodeTwoAndNoFiles) {
  expect_bad_input({"sky", "--lat", "91"}, "latitude 91");
  expect_bad_input({"sky", "--lat", "-90.5"}, "latitude -90.5");
  expect_bad_input({"sky", "--from", "2026-06-21T12:00Z", "--to", "2026-06-21T11:00Z"}, "must be after --from");
  expect_bad_input({"sky", "--from", "2026-06-21T12:00Z", "--to", "2026-06-21T12:00Z"}, "must be after --from");
  expect_bad_input({"sky", "--lights", "100"}, "nearest valid: 64 256");
  expect_bad_input({"sky", "--lights", "262144"}, "nearest valid: 65536");
  expect_bad_input({"sky", "--albedo", "1.2"}, "--albedo 1.2");
  expect_bad_input({"sky", "--albedo", "-0.1"}, "--albedo -0.1");
  expect_bad_input({"sky", "--model", "sunny"}, "unknown sky model 'sunny'");
  expect_bad_input({"sky", "--at", "2026-13-01T00:00Z"}, "2026-13-01");
  expect_bad_input({"sky", "--at", "yesterday"}, "yesterday");
  expect_bad_input({"sky", "--from", "2026-06-21"}, "both --from and --to");
  expect_bad_input({"sky", "--sun-zenith", "30", "--at", "2026-06-21T12:00Z"}, "cannot be combined");
  expect_bad_input({"sky", "--excitance", "mean"}, "unknown excitance rule");
  expect_bad_input({"sky", "--ground", "grass"}, "unknown ground rule");
  expect_bad_input({"sky", "--steps", "0"}, "--steps 0");
  expect_bad_input({"sky", "--lat", "abc"}, "--lat");
  expect_bad_input({"sky", "--no-such-flag"}, "no-such-flag");
}

TEST(CliSky, TimeZoneMakesTheTimesLocal) {
  test::TempDir dir;
  const auto at_of = [&](std::vector<std::string> args) {
    const std::string out = dir / ("sky" + std::to_string(args.size()) + args.back());
    args.insert(args.begin(), {"sky", "-q", "--lights", "4", "--map-size", "16", "-o", out});
    const Result r = run(args);
    EXPECT_EQ(r.code, 0) << r.err;
    return nlohmann::json::parse(test::read_file(out + "/sky.json"))["inputs"]["at"].get<std::string>();
  };
  EXPECT_EQ(at_of({"--at", "2026-06-21T12:00", "--tz", "Europe/Amsterdam"}), "2026-06-21T10:00:00Z");
  EXPECT_EQ(at_of({"--at", "2026-12-21T12:00", "--tz", "Europe/Amsterdam"}), "2026-12-21T11:00:00Z");
}

TEST(CliSky, TimeZoneErrorsAreBadInput) {
  expect_bad_input({"sky", "--at", "2026-06-21T12:00", "--tz", "Mars/Olympus_Mons"}, "\"Mars/Olympus_Mons\"");
  expect_bad_input({"sky", "--at", "2026-06-21T12:00+02:00", "--tz", "Europe/Amsterdam"}, "has its own UTC offset");
  expect_bad_input({"sky", "--at", "2026-03-29T02:30", "--tz", "Europe/Amsterdam"}, "does not exist in Europe/Amsterdam");
  expect_bad_input({"sky", "--at", "2026-10-25T02:30", "--tz", "Europe/Amsterdam"}, "happens twice");
  expect_bad_input({"sky", "--from", "2026-06-21T06:00", "--to", "2026-06-21T18:00Z", "--tz", "Europe/Amsterdam"},
                   "has its own UTC offset");
  expect_bad_input({"sky", "--tz", "Europe/Amsterdam"}, "needs one of them");
}

TEST(CliSky, MissingOutputAndUnknownCommandAreBadInput) {
  EXPECT_EQ(run({"sky"}).code, 2);
  EXPECT_EQ(run({"frobnicate"}).code, 2);
  EXPECT_EQ(run({}).code, 2);
  EXPECT_EQ(run({"--help"}).code, 0);
  EXPECT_EQ(run({"--version"}).code, 0);
}

TEST(CliSun, PrintsTheSpaTestVector) {
  const Result r = run({"sun", "--lat", "39.742476", "--lon", "-105.1786", "--elevation", "1830.14", "--pressure", "820",
                        "--temperature", "11", "--at", "2003-10-17T12:30:30-07:00", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  // ΔT is computed (≈ 64.6 s) rather than the paper's 67 s: a few 1e-5 degrees.
  EXPECT_NEAR(j["zenith_deg"].get<double>(), 50.11162, 1e-3);
  EXPECT_NEAR(j["azimuth_deg"].get<double>(), 194.34024, 1e-3);
}

TEST(CliSun, SolvesEveryRowOfATimesFile) {
  test::TempDir dir;
  {
    std::ofstream f(dir / "times.csv");
    f << "utc,lat,lon,elevation_m\r\n2026-06-21T12:00Z,0,0,0\r\n2026-12-21T00:00Z,89,0\n";
  }
  const Result r = run({"sun", "--times", dir / "times.csv"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("utc,lat,lon,elevation_m,zenith_deg,azimuth_deg"), std::string::npos);
  std::istringstream lines(r.out);
  std::string line;
  int rows = 0;
  while (std::getline(lines, line)) rows += line.rfind("2026", 0) == 0;
  EXPECT_EQ(rows, 2);
  {
    std::ofstream f(dir / "bad.csv");
    f << "2026-06-21T12:00Z,0,0\n2026-06-21T12:00Z,95,0\n";
  }
  const Result bad = run({"sun", "--times", dir / "bad.csv"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("bad.csv:2"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace skyleaf
