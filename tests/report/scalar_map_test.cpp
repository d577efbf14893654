#include "skyleaf/report/scalar_map.h"

#include "skyleaf/core/atomic_file.h"
#include "skyleaf/report/colormap.h"
#include "skyleaf/core/error.h"
#include "skyleaf/report/canvas.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

namespace skyleaf {
namespace {

constexpr Rgb kNoValue{64, 64, 64};

// The renderer puts the map's top-left pixel here (padding 16, title line 18 + 12).
constexpr int kMapX = 16;
constexpr int kMapYWithTitle = 16 + 18 + 12;
constexpr int kMapYWithoutTitle = 16;

FloatImage gradient(int width, int height) {
  FloatImage image = make_float_image(width, height, 1);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) image.at(x, y) = static_cast<float>(x + y * width);
  return image;
}

bool has_color(const RgbImage& image, Rgb c) {
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (image.get(x, y) == c) return true;
  return false;
}

std::string output_dir() {
  const std::string dir = testing::TempDir() + "skyleaf_scalar_map_test";
  make_directories(dir);
  return dir;
}

TEST(ScalarMap, MagnifiesSmallFieldsAndAddsBar) {
  ScalarMapStyle style;
  style.title = "Irradiance, 21 June 12:00";
  style.units = "W/m\xC2\xB2";
  const Canvas map = render_scalar_map(gradient(64, 32), {}, style);
  const RgbImage image = map.to_image();
  // 64 × 32 is magnified 8 times to 512 × 256; the bar and labels sit to the right.
  EXPECT_GT(image.width, 16 + 512 + 24 + 24);
  EXPECT_GE(image.height, kMapYWithTitle + 256);
  // Smallest value top-left, largest bottom-right, each covering an 8 × 8 block.
  EXPECT_EQ(image.get(kMapX, kMapYWithTitle), colormap_viridis(0.0));
  EXPECT_EQ(image.get(kMapX + 7, kMapYWithTitle + 7), colormap_viridis(0.0));
  EXPECT_EQ(image.get(kMapX + 511, kMapYWithTitle + 255), colormap_viridis(1.0));
  map.save(output_dir() + "/gradient.png", PictureFormat::kPng);
  EXPECT_EQ(read_png(output_dir() + "/gradient.png").rgb, image.rgb);
}

TEST(ScalarMap, LargeFieldsAreNotMagnified) {
  const RgbImage image = render_scalar_map(gradient(600, 300), {}, ScalarMapStyle{}).to_image();
  EXPECT_GT(image.width, 600);
  EXPECT_LT(image.width, 800);
  EXPECT_EQ(image.get(kMapX + 599, kMapYWithoutTitle + 299), colormap_viridis(1.0));
}

TEST(ScalarMap, MaskedPixelsAreDarkGrey) {
  FloatImage values = gradient(4, 4);
  std::vector<std::uint8_t> mask(16, 1);
  mask[0] = 0;
  values.at(1, 0) = std::numeric_limits<float>::quiet_NaN();  // not a value: never drawn
  const RgbImage image = render_scalar_map(values, mask, ScalarMapStyle{}).to_image();
  const int zoom = 16;  // magnification is capped at 16
  EXPECT_EQ(image.get(kMapX, kMapYWithoutTitle), kNoValue);
  EXPECT_EQ(image.get(kMapX + zoom, kMapYWithoutTitle), kNoValue);
  // The range comes from the valued pixels only: 2 is now the lowest.
  EXPECT_EQ(image.get(kMapX + 2 * zoom, kMapYWithoutTitle), colormap_viridis(0.0));
  EXPECT_THROW(render_scalar_map(values, std::vector<std::uint8_t>(3, 1), ScalarMapStyle{}),
               std::logic_error);
}

TEST(ScalarMap, AllZeroFieldRenders) {
  const FloatImage zeros = make_float_image(10, 10, 1);
  const RgbImage linear = render_scalar_map(zeros, {}, ScalarMapStyle{}).to_image();
  EXPECT_EQ(linear.get(kMapX, kMapYWithoutTitle), colormap_viridis(0.0));
  ScalarMapStyle log;
  log.log_scale = true;
  log.title = "all zero, log scale";
  const RgbImage logged = render_scalar_map(zeros, {}, log).to_image();
  EXPECT_EQ(logged.get(kMapX, kMapYWithTitle), colormap_viridis(0.0));
}

TEST(ScalarMap, LogScaleGivesZerosTheLowestColour) {
  FloatImage values = make_float_image(3, 1, 1);
  values.at(0, 0) = 0.0f;
  values.at(1, 0) = 1.0f;
  values.at(2, 0) = 1000.0f;
  ScalarMapStyle style;
  style.log_scale = true;
  style.units = "W/m\xC2\xB2";
  const RgbImage image = render_scalar_map(values, {}, style).to_image();
  const int zoom = 16;
  EXPECT_EQ(image.get(kMapX, kMapYWithoutTitle), colormap_viridis(0.0));
  EXPECT_EQ(image.get(kMapX + zoom, kMapYWithoutTitle), colormap_viridis(0.0));
  EXPECT_EQ(image.get(kMapX + 2 * zoom, kMapYWithoutTitle), colormap_viridis(1.0));
}

TEST(ScalarMap, ConstantAndEmptyFieldsRender) {
  EXPECT_NO_THROW(render_scalar_map(make_float_image(5, 5, 1, 42.0f), {}, ScalarMapStyle{}));
  EXPECT_NO_THROW(render_scalar_map(make_float_image(5, 5, 1, -3.0f), {}, ScalarMapStyle{}));
  const RgbImage empty = render_scalar_map(FloatImage{}, {}, ScalarMapStyle{}).to_image();
  EXPECT_GT(empty.width, 0);
  EXPECT_GT(empty.height, 0);
  const RgbImage masked = render_scalar_map(gradient(2, 2), std::vector<std::uint8_t>(4, 0),
                                            ScalarMapStyle{}).to_image();
  EXPECT_EQ(masked.get(kMapX, kMapYWithoutTitle), kNoValue);
}

TEST(ScalarMap, ExplicitLimitsAreUsed) {
  ScalarMapStyle style;
  style.min_value = 10.0;
  style.max_value = 20.0;
  FloatImage values = make_float_image(2, 1, 1);
  values.at(0, 0) = 5.0f;   // below: lowest colour
  values.at(1, 0) = 15.0f;  // middle
  const RgbImage image = render_scalar_map(values, {}, style).to_image();
  EXPECT_EQ(image.get(kMapX, kMapYWithoutTitle), colormap_viridis(0.0));
  EXPECT_EQ(image.get(kMapX + 16, kMapYWithoutTitle), colormap_viridis(0.5));
  // Only one limit, on the wrong side of the data: still a valid range.
  ScalarMapStyle one;
  one.min_value = 100.0;
  EXPECT_NO_THROW(render_scalar_map(values, {}, one));
  one.log_scale = true;
  EXPECT_NO_THROW(render_scalar_map(values, {}, one));
}

TEST(ScalarMap, BadLimitsThrowInputError) {
  const FloatImage values = gradient(3, 3);
  ScalarMapStyle inverted;
  inverted.min_value = 5.0;
  inverted.max_value = 5.0;
  EXPECT_THROW(render_scalar_map(values, {}, inverted), InputError);
  ScalarMapStyle log_zero;
  log_zero.log_scale = true;
  log_zero.min_value = 0.0;
  EXPECT_THROW(render_scalar_map(values, {}, log_zero), InputError);
  ScalarMapStyle infinite;
  infinite.max_value = std::numeric_limits<double>::infinity();
  EXPECT_THROW(render_scalar_map(values, {}, infinite), InputError);
  ScalarMapStyle huge;
  huge.min_value = -1e308;
  huge.max_value = 1e308;
  EXPECT_THROW(render_scalar_map(values, {}, huge), InputError);
  ScalarMapStyle too_close;
  too_close.min_value = 1.0;
  too_close.max_value = 1.0 + 1e-12;
  EXPECT_THROW(render_scalar_map(values, {}, too_close), InputError);
}

TEST(ScalarMap, LongTitleAndUnitsStayInside) {
  ScalarMapStyle style;
  style.title = "radiance-equivalent E_k / Omega_k of each sky light, Perez, p = 145";
  style.units = "Lz (relative to the zenith radiance)";
  const RgbImage image = render_scalar_map(gradient(10, 10), {}, style).to_image();
  EXPECT_GE(image.width, text_width_px(style.title, 16.0, true) + 32);
  // The units do not fit upright beside a 200-pixel bar, so they go below it:
  // the bottom rows hold ink.
  bool ink_low = false;
  for (int y = image.height - 40; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) ink_low |= image.get(x, y) == Rgb{20, 20, 20};
  EXPECT_TRUE(ink_low);
}

TEST(ScalarMap, WideLogRangeWritesPng) {
  FloatImage values = make_float_image(90, 60, 1);
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < 90; ++x)
      values.at(x, y) = static_cast<float>(std::pow(10.0, -1.0 + 5.0 * x / 89.0) * (1 + y % 3));
  std::vector<std::uint8_t> mask(90 * 60, 1);
  for (int y = 20; y < 40; ++y)
    for (int x = 30; x < 50; ++x) mask[static_cast<std::size_t>(y * 90 + x)] = 0;
  ScalarMapStyle style;
  style.title = "Sky view factor test, log scale";
  style.units = "kWh/m\xC2\xB2";
  style.log_scale = true;
  const Canvas map = render_scalar_map(values, mask, style);
  const RgbImage image = map.to_image();
  EXPECT_TRUE(has_color(image, kNoValue));
  const std::string path = output_dir() + "/log_map.png";
  map.save(path, PictureFormat::kPng);
  EXPECT_EQ(read_png(path).width, image.width);
}

}  // namespace
}  // namespace skyleaf
