// `skyleaf score PLANT --weather FILE --optics FILE` (docs/scattering.md, "Over a
// season"): the scattered part per step and leaf in the time series, its sums in
// weather.csv, the energy balance in the summary, and the direct columns exactly those
// of the run without --optics.
#include "cli_run.h"
#include "netcdf_values.h"
#include "test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace skyleaf {
namespace {

const std::string kMaize = std::string(SKYLEAF_SOURCE_DIR) + "/data/plants/maize.obj";
const std::string kChicago = std::string(SKYLEAF_SHARED_DIR) + "/weather/USA_IL_Chicago-OHare.Intl.AP.725300_TMY3.epw";

const char* kOptics =
    "kind,band,leaves,side,reflectance,transmittance\n"
    "band,par,,,,\n"
    "band,far-red,,,,\n"
    "surface,par,leaf.*,,typical,\n"
    "surface,far-red,leaf.*,,typical,\n"
    "other,par,,both,0.1,0\n"
    "other,far-red,,both,0.4,0\n";

std::vector<std::string> weather_run(const std::string& out, std::vector<std::string> extra) {
  std::vector<std::string> a = {"score", kMaize, "--receivers", "leaf.*", "--weather", kChicago, "--from",
                                "1979-06-16T10:00Z", "--to", "1979-06-17T04:00Z", "--lights", "64", "-o", out, "-q"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string c;
  while (std::getline(ss, c, ',')) cells.push_back(c);
  return cells;
}

// weather.csv as columns of numbers by name (the name column left out).
std::map<std::string, std::vector<double>> weather_columns(const std::string& path) {
  std::stringstream ss(test::read_file(path));
  std::string line;
  std::vector<std::string> head;
  std::map<std::string, std::vector<double>> out;
  while (std::getline(ss, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (head.empty()) {
      head = split(line);
      continue;
    }
    const std::vector<std::string> cells = split(line);
    for (std::size_t i = 0; i < head.size(); ++i)
      if (head[i] != "name") out[head[i]].push_back(std::stod(cells.at(i)));
  }
  return out;
}

}  // namespace

TEST(CliScatterWeather, ScatteredPartPerStepSumsToTheTotalsAndBalances) {
  test::TempDir dir;
  test::write_file(dir / "optics.csv", kOptics);
  const test::CliResult plain = test::run_cli(weather_run(dir / "plain", {}));
  ASSERT_EQ(plain.code, 0) << plain.err;
  const test::CliResult r = test::run_cli(weather_run(dir / "out", {"--optics", dir / "optics.csv"}));
  ASSERT_EQ(r.code, 0) << r.err;

  const auto with = test::netcdf_values(dir / "out/maize.timeseries.nc");
  const auto without = test::netcdf_values(dir / "plain/maize.timeseries.nc");
  for (const auto& [name, values] : without) {  // the direct part: exactly the run without --optics
    ASSERT_TRUE(with.count(name)) << name;
    EXPECT_EQ(with.at(name), values) << name;
  }
  const std::size_t steps = with.at("time").size(), leaves = with.at("leaf_id").size();
  ASSERT_EQ(steps, 18u);
  ASSERT_EQ(leaves, 12u);
  const auto table = weather_columns(dir / "out/maize.weather.csv");
  for (const char* band : {"par", "far_red"}) {
    const std::string b = band;
    const std::vector<double>& scattered = with.at(b + "_scattered_w");
    const std::vector<double>& absorbed = with.at(b + "_absorbed_w");
    ASSERT_EQ(scattered.size(), steps * leaves);
    for (std::size_t l = 0; l < leaves; ++l) {
      double sc = 0.0, ab = 0.0;
      for (std::size_t s = 0; s < steps; ++s) {
        sc += scattered[s * leaves + l] * 3600.0;
        ab += absorbed[s * leaves + l] * 3600.0;
      }
      // The table's 9 digits.
      EXPECT_NEAR(sc * 1e-6, table.at(b + "_scattered_mj")[l], 1e-8 * sc * 1e-6) << b << " leaf " << l;
      EXPECT_NEAR(ab * 1e-6, table.at(b + "_absorbed_mj")[l], 1e-8 * ab * 1e-6) << b << " leaf " << l;
      EXPECT_GT(table.at(b + "_scattered_mj")[l], 0.0);
      // Absorbed: at most the incident (direct + scattered).
      EXPECT_LE(table.at(b + "_absorbed_mj")[l],
                (table.at(b + "_direct_mj")[l] + table.at(b + "_scattered_mj")[l]) * (1.0 + 1e-8));
    }
    // Per step: incident = absorbed + escaped + in flight.
    for (std::size_t s = 0; s < steps; ++s) {
      const auto at = [&](const char* term) { return with.at(b + "_scene_" + term + "_w")[s]; };
      const double out = at("absorbed_leaves") + at("absorbed_other") + at("absorbed_ground") + at("escaped") + at("in_flight");
      EXPECT_NEAR(out, at("incident"), 1e-9 * at("incident") + 1e-12) << b << " step " << s;
    }
  }
  // Far-red scatters much more than PAR: its share of the leaves' light.
  double par = 0.0, fr = 0.0, par_d = 0.0, fr_d = 0.0;
  for (std::size_t l = 0; l < leaves; ++l) {
    par += table.at("par_scattered_mj")[l];
    par_d += table.at("par_direct_mj")[l];
    fr += table.at("far_red_scattered_mj")[l];
    fr_d += table.at("far_red_direct_mj")[l];
  }
  EXPECT_GT(fr / fr_d, 3.0 * par / par_d);

  const nlohmann::json j = nlohmann::json::parse(test::read_file(dir / "out/maize.weather.json"));
  ASSERT_TRUE(j.contains("optics"));
  const nlohmann::json& sc = j.at("scattering");
  for (const char* band : {"par", "far-red"}) {
    const nlohmann::json& b = sc.at("bands").at(band);
    EXPECT_LT(b.at("energy").at("balance_error").get<double>(), 1e-9);
    EXPECT_LT(b.at("worst_step_balance_error").get<double>(), 1e-9);
    EXPECT_TRUE(b.at("converged").get<bool>());
    EXPECT_GT(b.at("energy").at("incident_mj").get<double>(), 0.0);
  }
  EXPECT_GT(sc.at("rays").get<double>(), 0.0);
  const nlohmann::json plain_j = nlohmann::json::parse(test::read_file(dir / "plain/maize.weather.json"));
  EXPECT_FALSE(plain_j.contains("scattering"));
}

TEST(CliScatterWeather, BadKnobsExitTwo) {
  test::TempDir dir;
  test::write_file(dir / "optics.csv", kOptics);
  const test::CliResult r = test::run_cli(weather_run(dir / "out", {"--optics", dir / "optics.csv", "--bounces", "-1"}));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--bounces -1"), std::string::npos) << r.err;
}

}  // namespace skyleaf
