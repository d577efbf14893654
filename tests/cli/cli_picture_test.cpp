// --format png|svg|pdf of the commands that draw pictures (sky, score, compare), and
// what the pictures hold: the fisheye's compass, the charts' axis labels.
#include "cli_run.h"

#include "skyleaf/report/canvas.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace skyleaf {
namespace {

namespace fs = std::filesystem;
using Result = test::CliResult;
Result run(const std::vector<std::string>& args) { return test::run_cli(args); }

const char* kSquare = "v -0.5 -0.5 0\nv 0.5 -0.5 0\nv 0.5 0.5 0\nv -0.5 0.5 0\ng leaf\nf 1 2 3 4\n";

std::string plant(const test::TempDir& dir) {
  const std::string path = dir / "plant.obj";
  std::ofstream(path, std::ios::binary) << kSquare;
  return path;
}

const std::vector<std::string> kSky = {"--sun-zenith", "30", "--dhi", "100", "--dni", "800", "-p", "16", "--ground", "none"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

void expect_text(const std::string& text, const std::vector<std::string>& needles, const std::string& what) {
  for (const std::string& n : needles) EXPECT_NE(text.find(n), std::string::npos) << what << " lacks " << n;
}

TEST(CliPicture, SkyPreviewsInEachFormat) {
  test::TempDir dir;
  const std::vector<std::string> sky = {"sky", "--sun-zenith", "30", "--lights", "16", "--map-size", "64", "-q"};
  ASSERT_EQ(run(with(sky, {"-o", dir / "png"})).code, 0);
  const RgbImage png = read_png(dir / "png/sky_radiance.png");
  EXPECT_GT(png.width, 64 + 2 * 24);
  ASSERT_EQ(run(with(sky, {"--format", "svg", "-o", dir / "svg"})).code, 0);
  EXPECT_FALSE(fs::exists(dir / "svg/sky_radiance.png"));
  for (const char* f : {"sky_radiance.svg", "sky_lights.svg"}) {
    const std::string svg = test::read_file(dir / ("svg/" + std::string(f)));
    EXPECT_NE(svg.find("<svg"), std::string::npos);
    expect_text(svg, {">N</text>", ">E</text>", ">S</text>", ">W</text>", ">30\xC2\xB0</text>", ">90\xC2\xB0</text>"}, f);
  }
  ASSERT_EQ(run(with(sky, {"--format", "PDF", "-o", dir / "pdf"})).code, 0);
  const std::string pdf = test::read_file(dir / "pdf/sky_lights.pdf");
  EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
  EXPECT_NE(pdf.find("%%EOF", pdf.size() - 8), std::string::npos);
}

TEST(CliPicture, ScoreRenderTakesTheFormatFromTheName) {
  test::TempDir dir;
  const std::string p = plant(dir);
  ASSERT_EQ(run(with({"score", p, "--render", dir / "pic.pdf", "-o", dir / "out", "-q"}, kSky)).code, 0);
  const std::string pdf = test::read_file(dir / "pic.pdf");
  EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
  ASSERT_EQ(run(with({"score", p, "--render", "--format", "svg", "-o", dir / "out", "-q"}, kSky)).code, 0);
  const std::string svg = test::read_file(dir / "out/plant.svg");
  expect_text(svg, {"<svg", "irradiance per triangle", "W/m\xC2\xB2", ">N</text>"}, "plant.svg");
  EXPECT_FALSE(fs::exists(dir / "out/plant.png"));
  ASSERT_EQ(run(with({"score", p, "--render", dir / "pic", "-o", dir / "out", "-q"}, kSky)).code, 0);
  EXPECT_EQ(read_png(dir / "pic").width, 900);  // no extension: PNG
}

TEST(CliPicture, CompareChartHasAxisLabels) {
  test::TempDir dir;
  const std::string p = plant(dir);
  ASSERT_EQ(run(with({"compare", p, "--format", "svg", "-o", dir / "out", "-q"}, kSky)).code, 0);
  const std::string svg = test::read_file(dir / "out/plant.compare.svg");
  expect_text(svg, {"<svg", "reference sky (W/m\xC2\xB2)", "baseline sky (W/m\xC2\xB2)", "leaf irradiance", "1:1"},
              "compare.svg");
  EXPECT_FALSE(fs::exists(dir / "out/plant.compare.png"));
}

TEST(CliPicture, BadFormatIsAnInputErrorBeforeAnyWork) {
  test::TempDir dir;
  const std::string p = plant(dir);
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"sky", "--sun-zenith", "30", "--format", "gif", "-o", dir / "sky"},
        with({"score", p, "--render", "--format", "jpeg", "-o", dir / "score"}, kSky),
        with({"score", p, "--render", dir / "pic.jpg", "-o", dir / "score"}, kSky),
        with({"score", p, "--render", dir / "pic.pdf", "--format", "svg", "-o", dir / "score"}, kSky),
        with({"compare", p, "--format", "tiff", "-o", dir / "compare"}, kSky)}) {
    const Result r = run(args);
    EXPECT_EQ(r.code, 2) << args[0] << ": " << r.err;
    EXPECT_TRUE(r.err.find("png") != std::string::npos || r.err.find("disagrees") != std::string::npos) << r.err;
  }
  for (const char* d : {"sky", "score", "compare"}) EXPECT_FALSE(fs::exists(dir / d)) << d;
}

}  // namespace
}  // namespace skyleaf
