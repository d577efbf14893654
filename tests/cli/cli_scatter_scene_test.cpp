// `--optics` on a scene with instanced copies (docs/scattering.md, "Instances and
// periodic tiles"): the copies are written out and scatter with their own optics, so a
// plant and one instanced copy give the same leaves as the same scene with the copy as a
// mesh of its own, bit for bit; and the copy's light reaches the plant.
#include "cli_run.h"
#include "test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace skyleaf {
namespace {

// Two leaves: a horizontal square and one tilted toward the copy's side (east).
const char* kPlant =
    "g top\nv -0.1 -0.1 1\nv 0.1 -0.1 1\nv 0.1 0.1 1\nv -0.1 0.1 1\nf 1 2 3\nf 1 3 4\n"
    "g side\nv 0.05 -0.1 0.7\nv 0.15 -0.1 0.9\nv 0.15 0.1 0.9\nv 0.05 0.1 0.7\nf 5 6 7\nf 5 7 8\n";

const char* kOptics =
    "kind,band,leaves,side,reflectance,transmittance\n"
    "band,par,,,,\n"
    "band,nir,,,,\n"
    "surface,par,.*,both,0.1,0.05\n"
    "surface,nir,.*,both,0.45,0.4\n";

std::vector<std::string> score(const std::string& scene, const std::string& out, std::vector<std::string> extra) {
  std::vector<std::string> a = {"score", "--scene", scene, "-o", out, "--sun-zenith", "30", "--sun-azimuth", "150",
                                "-p", "16", "-q"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

// Per leaf name (of the rows of mesh "plant", instance 0), the named columns' cells.
std::map<std::string, std::map<std::string, std::string>> leaves(const std::string& path) {
  std::stringstream ss(test::read_file(path));
  std::string line;
  std::vector<std::string> head;
  std::map<std::string, std::map<std::string, std::string>> out;
  while (std::getline(ss, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream l(line);
    std::string c;
    while (std::getline(l, c, ',')) cells.push_back(c);
    if (head.empty()) {
      head = cells;
      continue;
    }
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < head.size() && i < cells.size(); ++i) row[head[i]] = cells[i];
    out[row["name"]] = row;
  }
  return out;
}

}  // namespace

TEST(CliScatterScene, AnInstancedCopyScattersAsTheSameCopyWrittenOut) {
  test::TempDir dir;
  test::write_file(dir / "plant.obj", kPlant);
  test::write_file(dir / "optics.csv", kOptics);
  test::write_file(dir / "two.csv", "x,y\n0,0\n0.25,0\n");
  test::write_file(dir / "one.csv", "x,y\n0,0\n");
  test::write_file(dir / "instanced.json", R"({"meshes": [{"path": "plant.obj", "instances": "two.csv"}]})");
  test::write_file(dir / "alone.json", R"({"meshes": [{"path": "plant.obj", "instances": "one.csv"}]})");
  test::write_file(dir / "written.json", R"({"meshes": [{"path": "plant.obj", "instances": "one.csv"},
      {"path": "plant.obj", "name": "copy", "role": "occluder", "transform": {"translate": [0.25, 0, 0]}}]})");
  const std::vector<std::string> optics = {"--optics", dir / "optics.csv"};
  // Copy 1 instanced without --optics (only copy 0 receives).
  const test::CliResult plain = test::run_cli(score(dir / "instanced.json", dir / "plain", {"--instances", "0"}));
  ASSERT_EQ(plain.code, 0) << plain.err;
  EXPECT_EQ(nlohmann::json::parse(test::read_file(dir / "plain/instanced.summary.json")).at("scene").at("instanced_copies"), 1);
  for (const char* scene : {"instanced", "written", "alone"}) {
    std::vector<std::string> extra = optics;
    if (std::string(scene) == "instanced") extra.insert(extra.end(), {"--instances", "0"});
    const test::CliResult r = test::run_cli(score(dir / (std::string(scene) + ".json"), dir / scene, extra));
    ASSERT_EQ(r.code, 0) << scene << ": " << r.err;
  }
  const nlohmann::json j = nlohmann::json::parse(test::read_file(dir / "instanced/instanced.summary.json"));
  EXPECT_EQ(j.at("scene").at("instanced_copies"), 0) << "--optics writes the copies out";
  for (const char* band : {"par", "nir"})
    EXPECT_LT(j.at("scattering").at("bands").at(band).at("energy").at("balance_error").get<double>(), 1e-12);
  const auto instanced = leaves(dir / "instanced/instanced.leaves.csv");
  const auto written = leaves(dir / "written/written.leaves.csv");
  const auto alone = leaves(dir / "alone/alone.leaves.csv");
  ASSERT_EQ(instanced.size(), 2u);
  ASSERT_EQ(written.size(), 2u);
  for (const char* leaf : {"top", "side"})
    for (const char* column : {"par_absorbed_w", "nir_absorbed_w", "nir_scattered_w", "nir_incident_w", "flux_w"})
      EXPECT_EQ(instanced.at(leaf).at(column), written.at(leaf).at(column)) << leaf << " " << column;
  // The copy sends the side leaf light it would not get alone.
  EXPECT_GT(std::stod(instanced.at("side").at("nir_scattered_w")), 1.05 * std::stod(alone.at("side").at("nir_scattered_w")));
}

}  // namespace skyleaf
