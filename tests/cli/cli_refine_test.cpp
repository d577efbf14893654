// `skyleaf score --refine TOL`: the adaptive sky from the command line.
#include "cli_run.h"
#include "test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

namespace skyleaf {
namespace {

// Two leaves, the upper one shading part of the lower.
const char* kTwoLeaves =
    "v -0.5 -0.5 0\nv 0.5 -0.5 0\nv 0.5 0.5 0\nv -0.5 0.5 0\n"
    "v -0.2 -0.3 0.3\nv 0.4 -0.3 0.3\nv 0.4 0.3 0.3\nv -0.2 0.3 0.3\n"
    "g lower\nf 1 2 3 4\ng upper\nf 5 6 7 8\n";

nlohmann::json summary(const test::TempDir& dir, const std::string& out) {
  return nlohmann::json::parse(test::read_file(dir / (out + "/plant.summary.json")));
}

TEST(CliRefine, RecordsTheToleranceAndCastsFewerRays) {
  const test::TempDir dir;
  {
    std::ofstream f(dir / "plant.obj");
    f << kTwoLeaves;
  }
  const std::vector<std::string> sky = {"--at", "2026-06-21T10:00Z", "-p", "1024", "-m", "16", "-q"};
  std::vector<std::string> fixed = {"score", dir / "plant.obj", "-o", dir / "fixed"};
  fixed.insert(fixed.end(), sky.begin(), sky.end());
  std::vector<std::string> refined = {"score", dir / "plant.obj", "-o", dir / "refined", "--refine", "0.01"};
  refined.insert(refined.end(), sky.begin(), sky.end());
  const test::CliResult a = test::run_cli(fixed);
  const test::CliResult b = test::run_cli(refined);
  ASSERT_EQ(a.code, 0) << a.err;
  ASSERT_EQ(b.code, 0) << b.err;
  const nlohmann::json fa = summary(dir, "fixed"), fb = summary(dir, "refined");
  EXPECT_FALSE(fa["inputs"].contains("refine_tolerance"));
  EXPECT_EQ(fb["inputs"]["refine_tolerance"].get<double>(), 0.01);
  const uint64_t rays_fixed = fa["counts"]["rays"].get<uint64_t>(), rays_refined = fb["counts"]["rays"].get<uint64_t>();
  EXPECT_LT(rays_refined * 5, rays_fixed);
  const double flux_fixed = fa["total"]["flux_w"].get<double>(), flux_refined = fb["total"]["flux_w"].get<double>();
  EXPECT_NEAR(flux_refined, flux_fixed, 0.01 * flux_fixed);
}

TEST(CliRefine, BadToleranceOrCoarseSkyIsBadInput) {
  const test::TempDir dir;
  {
    std::ofstream f(dir / "plant.obj");
    f << kTwoLeaves;
  }
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{"--refine", "-0.1", "-p", "256"}, std::vector<std::string>{"--refine", "2", "-p", "256"},
        std::vector<std::string>{"--refine", "0.01", "-p", "16"}}) {
    std::vector<std::string> args = {"score", dir / "plant.obj", "--at", "2026-06-21T10:00Z", "-o", dir / "out"};
    args.insert(args.end(), extra.begin(), extra.end());
    const test::CliResult r = test::run_cli(args);
    EXPECT_EQ(r.code, 2) << extra[1] << " " << extra[3] << ": " << r.err;
    EXPECT_NE(r.err.find("--refine"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  }
}

}  // namespace
}  // namespace skyleaf
