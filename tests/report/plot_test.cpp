#include "skyleaf/report/plot.h"

#include "skyleaf/core/atomic_file.h"
#include "skyleaf/report/colormap.h"
#include "skyleaf/report/canvas.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>

namespace skyleaf {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

int count_color(const RgbImage& image, Rgb c) {
  int n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) n += image.get(x, y) == c ? 1 : 0;
  return n;
}

std::vector<std::string> labels(const std::vector<AxisTick>& ticks) {
  std::vector<std::string> out;
  for (const AxisTick& t : ticks) out.push_back(t.label);
  return out;
}

std::string output_dir() {
  const std::string dir = testing::TempDir() + "skyleaf_plot_test";
  make_directories(dir);
  return dir;
}

TEST(Plot, LinearTicksAreRound) {
  using V = std::vector<std::string>;
  EXPECT_EQ(labels(linear_ticks(0.0, 1.0, 5)), (V{"0.00", "0.25", "0.50", "0.75", "1.00"}));
  EXPECT_EQ(labels(linear_ticks(0.0, 100.0, 5)), (V{"0", "25", "50", "75", "100"}));
  EXPECT_EQ(labels(linear_ticks(-0.04, 1.04, 5)), (V{"0.00", "0.25", "0.50", "0.75", "1.00"}));
  EXPECT_EQ(labels(linear_ticks(-3.0, 3.0, 6)), (V{"-3", "-2", "-1", "0", "1", "2", "3"}));
  EXPECT_EQ(labels(linear_ticks(0.37, 0.83, 5)), (V{"0.4", "0.5", "0.6", "0.7", "0.8"}));
  EXPECT_EQ(labels(linear_ticks(0.0, 3e7, 4)), (V{"0", "1e7", "2e7", "3e7"}));
  EXPECT_EQ(labels(linear_ticks(1e-5, 5e-5, 5)), (V{"1e-5", "2e-5", "3e-5", "4e-5", "5e-5"}));
  const auto ticks = linear_ticks(0.1, 0.7, 6);
  for (const AxisTick& t : ticks) EXPECT_NEAR(t.value, std::round(t.value * 10) / 10, 1e-12);
}

TEST(Plot, LogTicksAreDecadesOrOneTwoFive) {
  using V = std::vector<std::string>;
  EXPECT_EQ(labels(log_ticks(1.0, 1e5, 6)), (V{"1", "10", "100", "1000", "10000", "1e5"}));
  EXPECT_EQ(labels(log_ticks(0.9, 1.1e12, 5)), (V{"1", "1000", "1e6", "1e9", "1e12"}));
  EXPECT_EQ(labels(log_ticks(0.001, 0.1, 5)), (V{"0.001", "0.01", "0.1"}));
  EXPECT_EQ(labels(log_ticks(1.0, 30.0, 5)), (V{"1", "2", "5", "10", "20"}));
  EXPECT_EQ(labels(log_ticks(3.0, 6.0, 5)), (V{"3", "4", "5", "6"}));
  EXPECT_GE(log_ticks(3.0, 3.5, 5).size(), 2u);  // narrower than one mantissa step: linear
}

TEST(Plot, RenderHasRequestedSize) {
  PlotStyle style;
  style.width = 640;
  style.height = 480;
  style.title = "Reference vs baseline";
  PlotSeries s{"baseline", {1, 2, 3}, {1.1, 1.9, 3.2}, palette_color(0)};
  const RgbImage image = render_plot({s}, style).to_image();
  EXPECT_EQ(image.width, 640);
  EXPECT_EQ(image.height, 480);
  EXPECT_GT(count_color(image, palette_color(0)), 3 * 20);  // three markers plus the legend's
}

TEST(Plot, EmptyInputRendersEmptyFrame) {
  std::size_t skipped = 99;
  const RgbImage none = render_plot({}, PlotStyle{}, &skipped).to_image();
  EXPECT_EQ(none.width, 900);
  EXPECT_EQ(none.height, 650);
  EXPECT_EQ(skipped, 0u);
  PlotStyle log;
  log.log_x = log.log_y = true;
  PlotSeries empty{"nothing", {}, {}, palette_color(1)};
  EXPECT_NO_THROW(render_plot({empty}, log));
}

TEST(Plot, NonFiniteValuesAreSkippedAndCounted) {
  PlotSeries s{"with gaps", {0, 1, kNaN, 3, 4, kInf}, {0, 1, 2, kNaN, 4, 5}, palette_color(2)};
  s.lines = true;
  std::size_t skipped = 0;
  PlotStyle style;
  const RgbImage image = render_plot({s}, style, &skipped).to_image();
  EXPECT_EQ(skipped, 3u);
  EXPECT_GT(count_color(image, palette_color(2)), 0);
  PlotSeries all_nan{"all NaN", {kNaN, kNaN}, {kNaN, 1.0}, palette_color(3)};
  EXPECT_NO_THROW(render_plot({all_nan}, style, &skipped));
  EXPECT_EQ(skipped, 2u);
}

TEST(Plot, LogAxesSkipNonPositiveValues) {
  PlotStyle style;
  style.log_x = style.log_y = true;
  style.one_to_one_line = true;
  PlotSeries s{"flux", {0, 1, 10, 100, -5}, {1, 2, 0, 150, 3}, palette_color(0)};
  std::size_t skipped = 0;
  EXPECT_NO_THROW(render_plot({s}, style, &skipped));
  EXPECT_EQ(skipped, 3u);
}

TEST(Plot, ExtremeMagnitudesDoNotOverflow) {
  std::size_t skipped = 0;
  PlotSeries s{"extreme", {-1e300, 1e300, 1e308, 5e-324}, {1e300, -1e300, 1.0, 1.0},
               palette_color(6)};
  EXPECT_NO_THROW(render_plot({s}, PlotStyle{}, &skipped));
  EXPECT_EQ(skipped, 1u);  // 1e308
  PlotStyle log;
  log.log_x = log.log_y = true;
  PlotSeries t{"tiny", {1e-300, 1e300, 5e-324}, {1e-300, 1e300, 1.0}, palette_color(6)};
  EXPECT_NO_THROW(render_plot({t}, log, &skipped));
  EXPECT_EQ(skipped, 1u);  // the denormal
}

TEST(Plot, ConstantDataRenders) {
  PlotSeries s{"constant", {2, 2, 2}, {5, 5, 5}, palette_color(4)};
  s.lines = true;
  EXPECT_NO_THROW(render_plot({s}, PlotStyle{}));
  PlotSeries zero{"zero", {0}, {0}, palette_color(4)};
  EXPECT_NO_THROW(render_plot({zero}, PlotStyle{}));
}

TEST(Plot, LegendAvoidsThePoints) {
  // Points crowd the top-left corner, where the legend would go by default.
  PlotSeries s{"", {10.0}, {0.0}, palette_color(5)};
  for (int i = 0; i < 5; ++i) {
    s.x.push_back(0.2 * i);
    s.y.push_back(10.0 - 0.2 * i);
  }
  const int unlabelled = count_color(render_plot({s}, PlotStyle{}).to_image(), palette_color(5));
  s.label = "crowded";
  const int labelled = count_color(render_plot({s}, PlotStyle{}).to_image(), palette_color(5));
  // Every marker stays visible; the legend adds just its own sample marker (the
  // fully covered pixels of a disc of radius 3.5: about 25-35).
  EXPECT_GT(labelled, unlabelled + 15);
  EXPECT_LT(labelled, unlabelled + 45);
}

TEST(Plot, MismatchedSeriesIsABug) {
  PlotSeries s{"bad", {1, 2}, {1}, palette_color(0)};
  EXPECT_THROW(render_plot({s}, PlotStyle{}), std::logic_error);
}

TEST(Plot, OneToOneScatterWritesPng) {
  PlotStyle style;
  style.title = "Irradiance: reference vs baseline";
  style.x_label = "reference (W/m\xC2\xB2)";
  style.y_label = "baseline (W/m\xC2\xB2)";
  style.one_to_one_line = true;
  PlotSeries a{"clear sky", {}, {}, palette_color(0)};
  PlotSeries b{"overcast", {}, {}, palette_color(1)};
  for (int i = 0; i < 60; ++i) {
    const double x = 20.0 * i;
    a.x.push_back(x);
    a.y.push_back(x * 0.97 + 15.0 * std::sin(i));
    b.x.push_back(x * 0.4);
    b.y.push_back(x * 0.43 + 9.0 * std::cos(i));
  }
  a.x.push_back(kNaN);
  a.y.push_back(1.0);
  std::size_t skipped = 0;
  const Canvas chart = render_plot({a, b}, style, &skipped);
  const RgbImage image = chart.to_image();
  EXPECT_EQ(skipped, 1u);
  EXPECT_GT(count_color(image, Rgb{110, 110, 110}), 100);  // the dashed 1:1 line and the note
  chart.save(output_dir() + "/scatter.png", PictureFormat::kPng);
  EXPECT_EQ(read_png(output_dir() + "/scatter.png").rgb, image.rgb);

  PlotStyle log;
  log.title = "Convergence, log-log";
  log.x_label = "samples per pixel";
  log.y_label = "RMS error (%)";
  log.log_x = log.log_y = true;
  PlotSeries c{"baseline", {}, {}, palette_color(2)};
  c.lines = true;
  for (int k = 0; k <= 12; ++k) {
    c.x.push_back(std::pow(2.0, k));
    c.y.push_back(50.0 / std::sqrt(std::pow(2.0, k)));
  }
  render_plot({c}, log).save(output_dir() + "/loglog.svg", PictureFormat::kSvg);
  const std::string svg = read_text(output_dir() + "/loglog.svg");
  // Real axis labels, and decade tick labels, as text of the SVG.
  for (const char* label : {"samples per pixel", "RMS error (%)", "Convergence, log-log", ">1000<", ">10<"})
    EXPECT_NE(svg.find(label), std::string::npos) << label;
}

}  // namespace
}  // namespace skyleaf
