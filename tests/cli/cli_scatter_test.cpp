// `skyleaf score --optics FILE`: leaves that reflect and transmit (docs/scattering.md).
// The energy balance read back from the summary, the leaves' columns against the
// summary's totals, ρ = τ = 0 giving the direct-only numbers bit for bit, R:FR in its
// physical range, a leaf above a reflecting ground against the open ground's light, and
// the refused combinations (exit 2, the message checked).
#include "cli_run.h"
#include "skyleaf/report/exr.h"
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

std::vector<std::string> score(const std::string& plant, const std::string& out, std::vector<std::string> extra) {
  std::vector<std::string> a = {"score", plant, "-o", out, "--sun-zenith", "30", "--sun-azimuth", "150", "-p", "16", "-q"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

nlohmann::json summary(const std::string& path) { return nlohmann::json::parse(test::read_file(path)); }

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string c;
  while (std::getline(ss, c, ',')) cells.push_back(c);
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

// The table's data lines (no comments), the header first.
std::vector<std::string> table_lines(const std::string& path) {
  std::vector<std::string> lines;
  std::stringstream ss(test::read_file(path));
  std::string line;
  while (std::getline(ss, line))
    if (!line.empty() && line[0] != '#') lines.push_back(line);
  return lines;
}

struct Table {
  std::map<std::string, std::size_t> column;
  std::vector<std::vector<std::string>> rows;
  double at(std::size_t row, const std::string& name) const {
    const auto it = column.find(name);
    EXPECT_NE(it, column.end()) << name;
    return it == column.end() ? 0.0 : std::stod(rows[row].at(it->second));
  }
};

Table read_table(const std::string& path) {
  const std::vector<std::string> lines = table_lines(path);
  Table t;
  const std::vector<std::string> head = split(lines.at(0));
  for (std::size_t i = 0; i < head.size(); ++i) t.column[head[i]] = i;
  for (std::size_t i = 1; i < lines.size(); ++i) t.rows.push_back(split(lines[i]));
  return t;
}

// Four bands: PAR and NIR with typical leaves, red and far-red (the R:FR pair).
const char* kOptics =
    "kind,band,share,nm_min,nm_max,leaves,side,reflectance,transmittance\n"
    "band,par,,,,,,,\n"
    "band,nir,,,,,,,\n"
    "band,red,,,,,,,\n"
    "band,far-red,,,,,,,\n"
    "surface,par,,,,.*,,typical,\n"
    "surface,nir,,,,.*,,typical,\n"
    "surface,red,,,,.*,both,0.06,0.03\n"
    "surface,far-red,,,,.*,both,0.45,0.4\n";

TEST(CliScatter, TheMaizeBalancesItsEnergyAndItsLeavesAddUpToTheSummary) {
  test::TempDir dir;
  const std::string optics = dir / "optics.csv";
  test::write_file(optics, kOptics);
  const test::CliResult r = test::run_cli(score(kMaize, dir / "out", {"--optics", optics}));
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string csv_text = test::read_file(dir / "out/maize.leaves.csv");
  for (const char* bad : {"nan", "inf"}) EXPECT_EQ(csv_text.find(bad), std::string::npos) << bad;
  const nlohmann::json j = summary(dir / "out/maize.summary.json");
  ASSERT_TRUE(j.contains("optics"));
  const nlohmann::json& bands = j.at("scattering").at("bands");
  const Table t = read_table(dir / "out/maize.leaves.csv");
  ASSERT_EQ(t.rows.size(), j.at("counts").at("receiving_leaves").get<std::size_t>());
  const bool every_leaf_receives = j.at("counts").at("leaves") == j.at("counts").at("receiving_leaves");
  for (const char* band : {"par", "nir", "red", "far-red"}) {
    SCOPED_TRACE(band);
    const nlohmann::json& b = bands.at(band);
    const nlohmann::json& e = b.at("energy");
    EXPECT_LE(e.at("balance_error").get<double>(), 1e-6);
    const double incident = e.at("incident_w");
    const double sum = e.at("absorbed_leaves_w").get<double>() + e.at("absorbed_other_w").get<double>() +
                       e.at("absorbed_ground_w").get<double>() + e.at("escaped_sky_w").get<double>() +
                       e.at("in_flight_w").get<double>();
    EXPECT_NEAR(sum, incident, 1e-6 * incident) << "recomputed from the summary's own numbers";
    EXPECT_TRUE(b.at("converged").get<bool>());
    EXPECT_GE(b.at("bounces").size(), 1u);
    std::string p = band;
    if (p == "far-red") p = "far_red";
    double absorbed = 0.0, scattered = 0.0;
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
      const double direct = t.at(i, p + "_direct_sun_w") + t.at(i, p + "_direct_sky_w") + t.at(i, p + "_direct_ground_w");
      const double share = b.at("share");
      EXPECT_NEAR(direct, share * t.at(i, "flux_w"), 1e-7 * (1.0 + direct)) << "the direct split adds up";
      const double inc = t.at(i, p + "_incident_w");
      EXPECT_NEAR(inc, direct + t.at(i, p + "_scattered_w"), 1e-6 * inc);
      EXPECT_LE(t.at(i, p + "_absorbed_w"), inc * (1.0 + 1e-7));
      EXPECT_GE(t.at(i, p + "_scattered_error_w"), 0.0);
      const double front = t.at(i, p + "_scattered_front_w"), back = t.at(i, p + "_scattered_back_w");
      EXPECT_NEAR(front + back, t.at(i, p + "_scattered_w"), 1e-8 * (1e-9 + t.at(i, p + "_scattered_w")));  // 9 digits each
      EXPECT_GE(front, 0.0);
      EXPECT_GE(back, 0.0);
      absorbed += t.at(i, p + "_absorbed_w");
      scattered += t.at(i, p + "_scattered_w");
    }
    EXPECT_GT(scattered, 0.0);
    const double leaves_w = e.at("absorbed_leaves_w");
    EXPECT_LE(absorbed, leaves_w * (1.0 + 1e-6));
    if (every_leaf_receives) {
      EXPECT_NEAR(absorbed, leaves_w, 1e-6 * leaves_w);
    }
  }
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    EXPECT_NEAR(t.at(i, "par_absorbed_umol_s"), 4.57 * t.at(i, "par_absorbed_w"), 1e-6 * t.at(i, "par_absorbed_umol_s"));
    const double rfr = t.at(i, "red_far_red");
    EXPECT_GT(rfr, 0.1);
    EXPECT_LT(rfr, 2.0);
  }
  // Far-red scatters about eight times as much as red: the shaded leaves' R:FR falls.
  double lowest = 10.0;
  for (std::size_t i = 0; i < t.rows.size(); ++i) lowest = std::min(lowest, t.at(i, "red_far_red"));
  EXPECT_LT(lowest, 1.1);
  // The PLY holds each band's absorbed power per face.
  const std::string ply = test::read_file(dir / "out/maize.ply");
  for (const char* prop : {"par_absorbed_w", "nir_absorbed_w", "red_absorbed_w", "far_red_absorbed_w"})
    EXPECT_NE(ply.find(std::string("property double ") + prop), std::string::npos) << prop;
}

TEST(CliScatter, BlackLeavesGiveTheDirectOnlyNumbersBitForBit) {
  test::TempDir dir;
  const std::string optics = dir / "black.csv";
  test::write_file(optics,
                   "kind,band,leaves,side,reflectance,transmittance\n"
                   "band,par,,,,\n"
                   "surface,par,.*,both,0,0\n");
  const test::CliResult plain = test::run_cli(score(kMaize, dir / "plain", {}));
  const test::CliResult black = test::run_cli(score(kMaize, dir / "black", {"--optics", optics}));
  ASSERT_EQ(plain.code, 0) << plain.err;
  ASSERT_EQ(black.code, 0) << black.err;
  const std::vector<std::string> a = table_lines(dir / "plain/maize.leaves.csv");
  const std::vector<std::string> b = table_lines(dir / "black/maize.leaves.csv");
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_GT(b[i].size(), a[i].size());
    EXPECT_EQ(b[i].substr(0, a[i].size() + 1), a[i] + ",") << "line " << i << ": the existing columns unchanged";
  }
  const Table t = read_table(dir / "black/maize.leaves.csv");
  const double share = summary(dir / "black/maize.summary.json").at("scattering").at("bands").at("par").at("share");
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    EXPECT_EQ(t.at(i, "par_scattered_w"), 0.0);
    EXPECT_NEAR(t.at(i, "par_absorbed_w"), share * t.at(i, "flux_w"), 1e-7 * t.at(i, "flux_w"));
  }
  EXPECT_EQ(t.column.count("red_far_red"), 0u) << "no R:FR without both bands";
}

// A 0.2 m square leaf, face up, 0.5 m above a ground of albedo 0.3 and black itself:
// its back receives what the ground reflects, ρg·E_open·A for an open ground filling
// its lower view, less the leaf's own shadow (a few per cent at this height).
TEST(CliScatter, ALeafAboveAReflectingGroundGetsTheGroundsLight) {
  test::TempDir dir;
  const std::string leaf = dir / "leaf.obj";
  test::write_file(leaf,
                   "g leaf\nv -0.1 -0.1 0.5\nv 0.1 -0.1 0.5\nv 0.1 0.1 0.5\nv -0.1 0.1 0.5\nf 1 2 3\nf 1 3 4\n");
  const std::string optics = dir / "optics.csv";
  test::write_file(optics,
                   "kind,band,leaves,side,reflectance,transmittance\n"
                   "band,par,,,,\n"
                   "surface,par,.*,both,0,0\n"
                   "ground,par,,,0.3,\n");
  const test::CliResult r = test::run_cli(score(leaf, dir / "out",
                                                {"--optics", optics, "--ground-plane", "0", "--ground-size", "20,20",
                                                 "--ground-cells", "64"}));
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = summary(dir / "out/leaf.summary.json");
  const nlohmann::json& par = j.at("scattering").at("bands").at("par");
  EXPECT_LE(par.at("energy").at("balance_error").get<double>(), 1e-6);
  const double share = par.at("share");
  const double open = j.at("ground_plane").at("mean_irradiance_w_m2").at("open_total");
  // The summary names the albedo the plane scattered with: the optics file's, per band.
  EXPECT_EQ(j.at("ground_plane").at("albedo").at("per_band").at("par").get<double>(), 0.3);
  // So does the map's header, and not the sky's broadband albedo (0.2 by default).
  skyleaf::ExrMetadata meta;
  skyleaf::read_exr(dir / "out/leaf.ground.exr", &meta);
  std::map<std::string, double> numbers(meta.numbers.begin(), meta.numbers.end());
  EXPECT_EQ(numbers.count("skyleafAlbedo"), 0u);
  ASSERT_EQ(numbers.count("skyleafAlbedo_par"), 1u);
  EXPECT_EQ(numbers.at("skyleafAlbedo_par"), 0.3);
  const Table t = read_table(dir / "out/leaf.leaves.csv");
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.at(0, "par_direct_ground_w"), 0.0) << "the transport carries the ground, not the direct pass";
  const double expected = 0.3 * share * open * 0.04;
  const double got = t.at(0, "par_scattered_w");
  EXPECT_GT(got, 0.85 * expected);
  EXPECT_LT(got, 1.02 * expected);
}

TEST(CliScatter, BadCombinationsExitTwoWithAClearMessage) {
  test::TempDir dir;
  const std::string optics = dir / "optics.csv";
  test::write_file(optics, kOptics);
  struct Case {
    std::vector<std::string> extra;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{"--optics", dir / "missing.csv"}, "--optics: file '"},
      {{"--bounces", "3"}, "--bounces sets the scattering: it needs --optics FILE"},
      {{"--scatter-rays", "8"}, "--scatter-rays sets the scattering: it needs --optics FILE"},
      {{"--scatter-tol", "0.01"}, "--scatter-tol sets the scattering: it needs --optics FILE"},
      {{"--optics", optics, "--refine", "0.01"}, "--optics does not go with --refine yet"},
      {{"--optics", optics, "--scatter-rays", "0"}, "--scatter-rays 0: give at least 1 ray per face"},
      {{"--optics", optics, "--scatter-tol", "2"}, "--scatter-tol"},
      {{"--optics", optics, "--ground-plane", "--ground", "physical"}, "does not go with --ground RULE"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = score(kMaize, dir / "out", c.extra);
    if (c.message.find("--refine") != std::string::npos)
      for (std::size_t i = 0; i + 1 < args.size(); ++i)
        if (args[i] == "-p") args[i + 1] = "64";  // --refine needs p >= 64
    const test::CliResult r = test::run_cli(args);
    EXPECT_EQ(r.code, 2) << c.message << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
  }
}

TEST(CliScatter, BatchRowsScatterAsScoreDoes) {
  // A row with optics writes the same leaves table as `skyleaf score` with the same
  // flags; the batch's leaves.csv keeps the columns every row has; a weather row with
  // optics runs too; a weather run in parts with optics is refused (its parts do not
  // merge their scattering yet).
  test::TempDir dir;
  const std::string optics = dir / "optics.csv";
  test::write_file(optics, kOptics);
  const std::string weather = std::string(SKYLEAF_SHARED_DIR) + "/weather/USA_IL_Chicago-OHare.Intl.AP.725300_TMY3.epw";
  test::write_file(dir / "jobs.csv",
                   "id,plant,lights,sun-zenith,sun-azimuth,optics,scatter-rays,weather,from,to\n"
                   "a," + kMaize + ",16,30,150,optics.csv,32,,,\n"
                   "b," + kMaize + ",16,30,150,,,,,\n"
                   "w," + kMaize + ",16,,,optics.csv,16," + weather + ",1979-06-16T15:00Z,1979-06-16T18:00Z\n");
  const test::CliResult r = test::run_cli({"batch", dir / "jobs.csv", "-o", dir / "out", "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  const test::CliResult one = test::run_cli(score(kMaize, dir / "one", {"--optics", optics, "--scatter-rays", "32"}));
  ASSERT_EQ(one.code, 0) << one.err;
  const Table row = read_table(dir / "out/rows/a/maize.leaves.csv"), alone = read_table(dir / "one/maize.leaves.csv");
  ASSERT_EQ(row.rows.size(), alone.rows.size());
  EXPECT_EQ(row.column, alone.column);
  for (std::size_t i = 0; i < row.rows.size(); ++i) EXPECT_EQ(row.rows[i], alone.rows[i]) << "leaf " << i;
  const Table merged = read_table(dir / "out/leaves.csv");
  EXPECT_EQ(merged.rows.size(), 2 * alone.rows.size());
  EXPECT_EQ(merged.column.count("par_scattered_w"), 0u);
  for (std::size_t i = 0; i < alone.rows.size(); ++i) EXPECT_EQ(merged.at(i, "flux_w"), alone.at(i, "flux_w"));
  const nlohmann::json w = summary(dir / "out/rows/w/maize.weather.json");
  EXPECT_LT(w.at("scattering").at("bands").at("par").at("energy").at("balance_error").get<double>(), 1e-9);

  test::write_file(dir / "parts.csv", "id,plant,optics,weather,from,to,part-of\n"
                   "p1," + kMaize + ",optics.csv," + weather + ",1979-06-16T15:00Z,1979-06-16T16:00Z,run\n");
  const test::CliResult parts = test::run_cli({"batch", dir / "parts.csv", "-o", dir / "parts", "-q"});
  EXPECT_NE(parts.code, 0);
  EXPECT_NE((parts.err + test::read_file(dir / "parts/failures.csv")).find("does not merge its scattering yet"), std::string::npos)
      << parts.err;
}

}  // namespace
}  // namespace skyleaf
