// `skyleaf sky --weather`: the cumulative sky of a weather window, scored with
// `skyleaf score --sky`, against the time series of `skyleaf score --weather` summed over
// the same window on a plant whose leaves shade each other: the two paths trace the
// same directions under the uniform model and must agree to 1e-9; under Perez a face's
// mean moment leans from the fixed direction the time series traces, by ~1e-3.
#include "cli_run.h"
#include "skyleaf/core/csv_reader.h"
#include "test_util.h"
#include "tiny_plant.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

using namespace skyleaf;

namespace {

const std::string kChicago = std::string(SKYLEAF_SHARED_DIR) + "/weather/USA_IL_Chicago-OHare.Intl.AP.725300_TMY3.epw";

std::vector<double> column(const std::string& path, const std::string& name) {
  const auto rows = read_csv_file(path, true);
  std::size_t c = 0;
  while (c < rows[0].cells.size() && rows[0].cells[c].text != name) ++c;
  EXPECT_LT(c, rows[0].cells.size()) << name << " in " << path;
  std::vector<double> out;
  for (std::size_t r = 1; r < rows.size() && c < rows[0].cells.size(); ++r) out.push_back(std::stod(rows[r].cells[c].text));
  return out;
}

// Worst relative difference per leaf between the cumulative sky's score and the summed
// time series, for one model.
double worst_leaf(const test::TempDir& dir, const std::string& plant, const std::string& model) {
  const std::vector<std::string> window = {"--weather", kChicago, "--from", "1979-06-10T00:00Z", "--to",
                                           "1979-06-17T00:00Z", "--model", model, "--lights", "64", "--sun-merge", "0"};
  std::vector<std::string> sky = {"sky", "-o", dir / ("sky_" + model)};
  sky.insert(sky.end(), window.begin(), window.end());
  const auto s = test::run_cli(sky);
  EXPECT_EQ(s.code, 0) << s.err;
  const auto a = test::run_cli({"score", plant, "--sky", dir / ("sky_" + model), "-o", dir / ("a_" + model)});
  EXPECT_EQ(a.code, 0) << a.err;
  std::vector<std::string> series = {"score", plant, "-o", dir / ("b_" + model)};
  series.insert(series.end(), window.begin(), window.end());
  const auto b = test::run_cli(series);
  EXPECT_EQ(b.code, 0) << b.err;
  const std::vector<double> span = column(dir / ("a_" + model + "/tiny.leaves.csv"), "energy_j");
  const std::vector<double> summed = column(dir / ("b_" + model + "/tiny.weather.csv"), "energy_mj");
  const std::vector<double> sunlit = column(dir / ("a_" + model + "/tiny.leaves.csv"), "sunlit_fraction");
  EXPECT_EQ(span.size(), summed.size());
  double worst = 0.0, shaded = 0.0;
  for (std::size_t l = 0; l < span.size() && l < summed.size(); ++l) {
    worst = std::max(worst, std::abs(span[l] / (summed[l] * 1e6) - 1.0));
    shaded += sunlit[l] < 0.95;
  }
  EXPECT_GT(shaded, 2) << "the leaves must shade each other for the comparison to mean anything";
  return worst;
}

}  // namespace

TEST(CliWeatherSky, CumulativeSkyEqualsTheSummedTimeSeries) {
  test::TempDir dir;
  const std::string plant = test::write_tiny_plant(dir);
  const double uniform = worst_leaf(dir, plant, "uniform");
  const double perez = worst_leaf(dir, plant, "perez");
  std::printf("a week at Chicago, cumulative sky against the summed time series: uniform %.1e, perez %.1e\n", uniform,
              perez);
  // Both tables print 9 significant digits: 1e-9 is what the two paths must meet.
  EXPECT_LT(uniform, 1e-9);
  EXPECT_LT(perez, 1e-2);
  std::ifstream in(dir / "sky_perez/sky.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["p"], 64);
  EXPECT_DOUBLE_EQ(j["energy"]["seconds"].get<double>(), 7 * 86400.0);
  EXPECT_EQ(j["window"]["steps"], 168);
  EXPECT_EQ(read_csv_file(dir / "sky_perez/steps.csv", true).size(), 169u);
}

TEST(CliWeatherSky, RefusesWhatTheWeatherGivesAndWritesNothing) {
  test::TempDir dir;
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{"--at", "2026-06-21T12:00Z"}, {"--dhi", "100"}, {"--quantity", "par"},
        {"--ground", "paper"}, {"--lights", "100"}}) {
    std::vector<std::string> args = {"sky", "--weather", kChicago, "-o", dir / "o"};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = test::run_cli(args);
    EXPECT_EQ(r.code, 2) << extra[0] << ": " << r.err;
  }
  EXPECT_EQ(test::run_cli({"sky", "--year", "2001", "-o", dir / "o"}).code, 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "o"));
}
