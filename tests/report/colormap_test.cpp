#include "skyleaf/report/colormap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <set>
#include <tuple>

namespace skyleaf {
namespace {

void expect_near(Rgb got, Rgb want, int tolerance) {
  EXPECT_LE(std::abs(got.r - want.r), tolerance) << int(got.r) << " vs " << int(want.r);
  EXPECT_LE(std::abs(got.g - want.g), tolerance) << int(got.g) << " vs " << int(want.g);
  EXPECT_LE(std::abs(got.b - want.b), tolerance) << int(got.b) << " vs " << int(want.b);
}

// Relative luminance (Rec. 709 weights on linearised sRGB).
double luminance(Rgb c) {
  const auto linear = [](std::uint8_t v) {
    const double s = v / 255.0;
    return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
  };
  return 0.2126 * linear(c.r) + 0.7152 * linear(c.g) + 0.0722 * linear(c.b);
}

TEST(Colormap, ViridisEndpoints) {
  expect_near(colormap_viridis(0.0), Rgb{68, 1, 84}, 3);
  expect_near(colormap_viridis(1.0), Rgb{253, 231, 37}, 3);
  expect_near(colormap_viridis(0.5), Rgb{33, 145, 140}, 3);  // the teal middle
}

TEST(Colormap, MagmaEndpoints) {
  expect_near(colormap_magma(0.0), Rgb{0, 0, 4}, 3);
  expect_near(colormap_magma(1.0), Rgb{252, 253, 191}, 3);
}

TEST(Colormap, ClampsAndMapsNaNToLowest) {
  for (auto map : {colormap_viridis, colormap_magma}) {
    EXPECT_EQ(map(-3.0), map(0.0));
    EXPECT_EQ(map(7.0), map(1.0));
    EXPECT_EQ(map(std::numeric_limits<double>::quiet_NaN()), map(0.0));
    EXPECT_EQ(map(-std::numeric_limits<double>::infinity()), map(0.0));
    EXPECT_EQ(map(std::numeric_limits<double>::infinity()), map(1.0));
  }
}

TEST(Colormap, LuminanceIsMonotone) {
  for (auto map : {colormap_viridis, colormap_magma}) {
    double previous = -1.0;
    for (int k = 0; k <= 32; ++k) {
      const double l = luminance(map(k / 32.0));
      EXPECT_GT(l, previous) << "t = " << k / 32.0;
      previous = l;
    }
  }
}

TEST(Colormap, PaletteIsDistinctAndWraps) {
  std::set<std::tuple<int, int, int>> seen;
  for (int i = 0; i < 10; ++i) {
    const Rgb c = palette_color(i);
    seen.insert({c.r, c.g, c.b});
  }
  EXPECT_EQ(seen.size(), 10u);
  EXPECT_EQ(palette_color(0), (Rgb{78, 121, 167}));  // Tableau blue
  EXPECT_EQ(palette_color(10), palette_color(0));
  EXPECT_EQ(palette_color(-1), palette_color(9));
}

}  // namespace
}  // namespace skyleaf
