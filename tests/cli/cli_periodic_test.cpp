// `skyleaf score --periodic [--plot X,Y]`: a plant as one tile of a field, and bad plots.
#include "cli_run.h"
#include "test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace skyleaf {
namespace {

const std::string kMaize = std::string(SKYLEAF_SOURCE_DIR) + "/data/plants/maize.obj";

nlohmann::json summary(const std::string& path) { return nlohmann::json::parse(test::read_file(path)); }

TEST(CliPeriodic, APlantInAFieldGetsLessThanAlone) {
  test::TempDir dir;
  const std::vector<std::string> sky = {"--sun-zenith", "40", "--sun-azimuth", "120", "-p", "16", "-q"};
  std::vector<std::string> alone = {"score", kMaize, "-o", dir / "alone"};
  alone.insert(alone.end(), sky.begin(), sky.end());
  std::vector<std::string> field = {"score", kMaize, "--periodic", "--plot", "0.2,0.75", "-o", dir / "field"};
  field.insert(field.end(), sky.begin(), sky.end());
  const test::CliResult a = test::run_cli(alone), f = test::run_cli(field);
  ASSERT_EQ(a.code, 0) << a.err;
  ASSERT_EQ(f.code, 0) << f.err;
  const nlohmann::json field_summary = summary(dir / "field/maize.summary.json");
  const double flux_alone = summary(dir / "alone/maize.summary.json")["total"]["flux_w"].get<double>();
  const double flux_field = field_summary["total"]["flux_w"].get<double>();
  EXPECT_LT(flux_field, 0.9 * flux_alone) << "neighbours 0.2 m and 0.75 m away shade it";
  EXPECT_GT(flux_field, 0.0);
  EXPECT_EQ(field_summary["inputs"]["visibility"], "embree/periodic");
  EXPECT_EQ(field_summary["periodic"]["plot_x_m"], 0.2);
  EXPECT_GT(field_summary["periodic"]["segments_per_ray"].get<double>(), 1.0) << "a 40° sun wraps";
}

TEST(CliPeriodic, ASceneIsATileToo) {
  // The maize as a one-mesh scene in a periodic field gets what the plant file gets.
  test::TempDir dir;
  test::write_file(dir / "one.json", "{\"meshes\": [{\"path\": \"" + kMaize + "\", \"role\": \"receiver\"}]}");
  const std::vector<std::string> sky = {"--sun-zenith", "40", "--sun-azimuth", "120", "-p", "16", "-q",
                                        "--periodic", "--plot", "0.2,0.75"};
  std::vector<std::string> plant = {"score", kMaize, "-o", dir / "plant"};
  std::vector<std::string> scene = {"score", "--scene", dir / "one.json", "-o", dir / "scene"};
  plant.insert(plant.end(), sky.begin(), sky.end());
  scene.insert(scene.end(), sky.begin(), sky.end());
  const test::CliResult p = test::run_cli(plant), s = test::run_cli(scene);
  ASSERT_EQ(p.code, 0) << p.err;
  ASSERT_EQ(s.code, 0) << s.err;
  const nlohmann::json a = summary(dir / "plant/maize.summary.json"), b = summary(dir / "scene/one.summary.json");
  EXPECT_EQ(b["inputs"]["visibility"], "embree/periodic");
  EXPECT_DOUBLE_EQ(b["total"]["flux_w"].get<double>(), a["total"]["flux_w"].get<double>());
}

TEST(CliPeriodic, BadPlotsAreExitTwoAndWriteNothing) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--periodic", "--plot", "0,0.75"}, "finite length > 0"},
      {{"--periodic", "--plot", "-0.2,0.75"}, "finite length > 0"},
      {{"--periodic", "--plot", "nan,0.75"}, "finite length > 0"},
      {{"--periodic", "--plot", "0.2,inf"}, "finite length > 0"},
      {{"--periodic", "--plot", "0.2,0.5"}, "less than a third"},
      {{"--periodic", "--plot", "0.2"}, "must be X,Y"},
      {{"--plot", "0.2,0.75"}, "give --periodic too"},
  };
  for (const auto& [flags, fragment] : cases) {
    test::TempDir dir;
    std::vector<std::string> args = {"score", kMaize, "--sun-zenith", "30", "-p", "16", "-o", dir / "out"};
    args.insert(args.end(), flags.begin(), flags.end());
    const test::CliResult r = test::run_cli(args);
    EXPECT_EQ(r.code, 2) << flags.back() << ": " << r.err;
    EXPECT_NE(r.err.find(fragment), std::string::npos) << flags.back() << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out")) << flags.back();
  }
}

}  // namespace
}  // namespace skyleaf
