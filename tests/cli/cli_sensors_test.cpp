// `skyleaf score --sensors FILE`: the sensors table beside the leaves (plant, scene,
// periodic), the leaves untouched by it, and bad sensor files refused.
#include "cli_run.h"
#include "test_util.h"

#include "skyleaf/core/csv_reader.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace skyleaf {
namespace {

const std::string kMaize = std::string(SKYLEAF_SOURCE_DIR) + "/data/plants/maize.obj";
const std::vector<std::string> kSky = {"--sun-zenith", "20", "--sun-azimuth", "150", "-p", "16", "-q"};

// A point inside the maize, one far aside (above its top), one above it and a bar through it.
const std::string kSensors =
    "name,x,y,z,nx,ny,nz,x2,y2,z2,points\n"
    "inside,0.02,0.05,0.6,0,0,1,,,,\n"
    "aside,20,0,3,0,0,1,,,,\n"
    "above,0,0,5,0,0,1,,,,\n"
    "bar,-0.5,0,0.3,0,0,1,0.5,0,0.3,11\n";

// The sensors table's rows, keyed by sensor name and point ("" for a point or a mean).
std::map<std::string, std::map<std::string, std::string>> sensor_rows(const std::string& path) {
  const std::vector<CsvRecord> records = parse_csv(test::read_file(path), path, true);
  std::map<std::string, std::map<std::string, std::string>> rows;
  for (std::size_t r = 1; r < records.size(); ++r) {
    std::map<std::string, std::string> row;
    for (std::size_t c = 0; c < records[0].cells.size(); ++c) row[records[0].cells[c].text] = records[r].cells[c].text;
    rows[row["sensor"] + "/" + row["kind"] + row["point"]] = row;
  }
  return rows;
}

double number(const std::map<std::string, std::string>& row, const std::string& column) {
  return std::stod(row.at(column));
}

std::vector<std::string> score_args(const std::vector<std::string>& head, const std::string& out) {
  std::vector<std::string> a = head;
  a.insert(a.end(), {"-o", out});
  a.insert(a.end(), kSky.begin(), kSky.end());
  return a;
}

TEST(CliSensors, SensorsLeaveTheLeavesBitIdentical) {
  test::TempDir dir;
  test::write_file(dir / "sensors.csv", kSensors);
  const test::CliResult without = test::run_cli(score_args({"score", kMaize}, dir / "without"));
  const test::CliResult with = test::run_cli(score_args({"score", kMaize, "--sensors", dir / "sensors.csv"}, dir / "with"));
  ASSERT_EQ(without.code, 0) << without.err;
  ASSERT_EQ(with.code, 0) << with.err;
  EXPECT_EQ(test::read_file(dir / "with/maize.leaves.csv"), test::read_file(dir / "without/maize.leaves.csv"));
  EXPECT_EQ(test::read_file(dir / "with/maize.ply"), test::read_file(dir / "without/maize.ply"));
  EXPECT_FALSE(std::filesystem::exists(dir / "without/maize.sensors.csv"));

  const auto rows = sensor_rows(dir / "with/maize.sensors.csv");
  EXPECT_EQ(rows.size(), 3u + 11u + 1u);
  const auto& aside = rows.at("aside/point");
  EXPECT_EQ(number(aside, "sun_gap_fraction"), 1.0);
  EXPECT_EQ(number(aside, "sky_gap_fraction"), 1.0);
  EXPECT_EQ(number(rows.at("above/point"), "irradiance_w_m2"), number(aside, "irradiance_w_m2"));
  EXPECT_LT(number(rows.at("inside/point"), "sky_gap_fraction"), 1.0) << "leaves above it";
  double mean = 0.0;
  for (int i = 0; i < 11; ++i) mean += number(rows.at("bar/bar" + std::to_string(i)), "irradiance_w_m2") / 11.0;
  EXPECT_NEAR(number(rows.at("bar/bar_mean"), "irradiance_w_m2"), mean, 1e-8 * mean);

  const nlohmann::json summary = nlohmann::json::parse(test::read_file(dir / "with/maize.summary.json"));
  EXPECT_EQ(summary["sensors"]["table"], "maize.sensors.csv");
  EXPECT_EQ(summary["sensors"]["points"], 14);
  EXPECT_EQ(summary["counts"]["rays"], nlohmann::json::parse(test::read_file(dir / "without/maize.summary.json"))["counts"]["rays"]);
}

TEST(CliSensors, UnderARoofOccluderOfASceneNoSunArrives) {
  test::TempDir dir;
  // A 4 m roof at 3 m over the maize: hides a sun 20° off the zenith from 1 m east of the
  // plant (beside its stem, so the ray down to the ground is open).
  test::write_file(dir / "roof.obj", "o roof\nv -2 -2 3\nv 2 -2 3\nv 2 2 3\nv -2 2 3\nf 1 2 3 4\n");
  test::write_file(dir / "scene.json", "{\"meshes\": [{\"path\": \"" + kMaize + "\"}, {\"path\": \"roof.obj\", "
                                       "\"role\": \"occluder\"}]}");
  test::write_file(dir / "sensors.csv", "name,x,y,z,nx,ny,nz\nunder,1,0,0.05,0,0,1\ndown,1,0,0.05,0,0,-1\n");
  const test::CliResult r =
      test::run_cli(score_args({"score", "--scene", dir / "scene.json", "--sensors", dir / "sensors.csv"}, dir / "out"));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = sensor_rows(dir / "out/scene.sensors.csv");
  EXPECT_EQ(number(rows.at("under/point"), "sun_w_m2"), 0.0);
  EXPECT_EQ(number(rows.at("under/point"), "sun_gap_fraction"), 0.0);
  EXPECT_GT(number(rows.at("down/point"), "ground_w_m2"), 0.0);
  EXPECT_EQ(number(rows.at("down/point"), "sky_w_m2"), 0.0);
  EXPECT_EQ(rows.at("down/point").at("sky_gap_fraction"), "") << "no sky light faces it";
}

TEST(CliSensors, InAPeriodicFieldAboveTheCanopyTheSkyIsOpen) {
  test::TempDir dir;
  test::write_file(dir / "sensors.csv", "name,x,y,z,nx,ny,nz\nabove,0,0,5,0,0,1\naside,20,0,0.1,0,0,1\n");
  const test::CliResult r = test::run_cli(
      score_args({"score", kMaize, "--periodic", "--plot", "0.2,0.75", "--sensors", dir / "sensors.csv"}, dir / "out"));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = sensor_rows(dir / "out/maize.sensors.csv");
  EXPECT_EQ(number(rows.at("above/point"), "sky_gap_fraction"), 1.0);
  EXPECT_LT(number(rows.at("aside/point"), "sky_gap_fraction"), 1.0) << "20 m away is still inside the field";
}

TEST(CliSensors, BadSensorFilesAreExitTwoAndWriteNothing) {
  const std::string h = "name,x,y,z,nx,ny,nz,x2,y2,z2,points\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {h + "a,0,0,zz,0,0,1,,,,\n", "s.csv:2:7: z 'zz' is not a finite number"},
      {h + "a,0,0,0,0,0,0,,,,\n", "s.csv:2: the normal"},
      {h + "a,0,0,0,0,0,1,1,0,0,1\n", "s.csv:2:21: points '1'"},
      {"name,x,y,z,nx,ny,nz,kind\n", "s.csv:1:21: unknown column 'kind'"},
      {h + "a,0,0,0,0,0,1,,,,\na,0,0,1,0,0,1,,,,\n", "s.csv:3:1: sensor name 'a' twice"},
  };
  for (const auto& [text, fragment] : cases) {
    test::TempDir dir;
    test::write_file(dir / "s.csv", text);
    const test::CliResult r = test::run_cli(score_args({"score", kMaize, "--sensors", dir / "s.csv"}, dir / "out"));
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find(fragment), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out")) << fragment;
  }
  test::TempDir dir;
  const test::CliResult missing = test::run_cli(score_args({"score", kMaize, "--sensors", dir / "none.csv"}, dir / "out"));
  EXPECT_EQ(missing.code, 2) << missing.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

}  // namespace
}  // namespace skyleaf
