#include "skyleaf/report/rgb_image.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <climits>
#include <cstdlib>
#include <set>
#include <stdexcept>

namespace skyleaf {
namespace {

constexpr Rgb kWhite{255, 255, 255};
constexpr Rgb kRed{200, 0, 0};

int count_color(const RgbImage& image, Rgb c) {
  int n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) n += image.get(x, y) == c ? 1 : 0;
  return n;
}

struct Box {
  int x0 = INT_MAX, y0 = INT_MAX, x1 = INT_MIN, y1 = INT_MIN;
  int width() const { return x1 - x0 + 1; }
  int height() const { return y1 - y0 + 1; }
};

Box ink_box(const RgbImage& image) {
  Box b;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (image.get(x, y) != kWhite) {
        b.x0 = std::min(b.x0, x);
        b.y0 = std::min(b.y0, y);
        b.x1 = std::max(b.x1, x);
        b.y1 = std::max(b.y1, y);
      }
  return b;
}

TEST(RgbImage, MakeFillsBackgroundAndSetGetRoundTrip) {
  RgbImage image = make_rgb_image(5, 3, Rgb{1, 2, 3});
  EXPECT_EQ(image.rgb.size(), 45u);
  EXPECT_EQ(count_color(image, Rgb{1, 2, 3}), 15);
  image.set(4, 2, kRed);
  EXPECT_EQ(image.get(4, 2), kRed);
  image.set(-1, 0, kRed);  // off-image writes are clipped away
  image.set(5, 0, kRed);
  EXPECT_EQ(count_color(image, kRed), 1);
  EXPECT_THROW(image.get(5, 0), std::logic_error);
}

TEST(RgbImage, LineSetsBothEndpointsAtAnySlope) {
  const int cases[][4] = {{2, 3, 40, 10}, {40, 10, 2, 3},  {5, 5, 6, 45},  {30, 2, 30, 40},
                          {1, 20, 48, 20}, {45, 45, 3, 4}, {10, 40, 40, 9}, {7, 7, 7, 7}};
  for (const auto& c : cases) {
    RgbImage image = make_rgb_image(50, 50);
    draw_line(image, c[0], c[1], c[2], c[3], kRed);
    EXPECT_EQ(image.get(c[0], c[1]), kRed) << c[0] << "," << c[1];
    EXPECT_EQ(image.get(c[2], c[3]), kRed) << c[2] << "," << c[3];
    // A 1-pixel line is 8-connected with one pixel per step of the major axis.
    EXPECT_EQ(count_color(image, kRed), std::max(std::abs(c[2] - c[0]), std::abs(c[3] - c[1])) + 1);
  }
}

TEST(RgbImage, ClippingOffImageDoesNotCrash) {
  RgbImage image = make_rgb_image(20, 10);
  draw_line(image, INT_MIN, INT_MIN, INT_MAX, INT_MAX, kRed);
  draw_line(image, -1000000000, 5, 1000000000, 5, kRed, 3);
  draw_line(image, -50, -50, -10, -3, kRed);  // wholly off-image
  draw_dashed_line(image, INT_MIN, 0, INT_MAX, 9, kRed);
  fill_rect(image, INT_MAX - 2, INT_MAX - 2, INT_MAX, INT_MAX, kRed);
  fill_rect(image, -5, -5, 3, 3, kRed);
  draw_circle_filled(image, INT_MAX, INT_MIN, 5.0, kRed);
  draw_text(image, INT_MAX - 3, INT_MAX - 3, "overflow?", kRed, 4);
  draw_text_vertical(image, INT_MIN, INT_MIN, "overflow?", kRed, 4);
  // The horizontal 3-pixel-thick line crosses the whole image on rows 4..6.
  for (int x = 0; x < 20; ++x)
    for (int y = 4; y <= 6; ++y) EXPECT_EQ(image.get(x, y), kRed) << x << "," << y;
}

TEST(RgbImage, DashedLineHasGaps) {
  RgbImage image = make_rgb_image(100, 3);
  draw_dashed_line(image, 0, 1, 99, 1, kRed, 8, 5);
  EXPECT_EQ(image.get(0, 1), kRed);
  EXPECT_EQ(image.get(7, 1), kRed);
  EXPECT_EQ(image.get(8, 1), kWhite);
  EXPECT_EQ(image.get(13, 1), kRed);
  EXPECT_GT(count_color(image, kRed), 50);
  EXPECT_LT(count_color(image, kRed), 70);
}

TEST(RgbImage, FillRectAndCircle) {
  RgbImage image = make_rgb_image(30, 30);
  fill_rect(image, 25, 25, 10, 10, kRed);
  EXPECT_EQ(count_color(image, kRed), 25);
  RgbImage disc = make_rgb_image(30, 30);
  draw_circle_filled(disc, 15, 15, 3.0, kRed);
  EXPECT_EQ(disc.get(15, 12), kRed);
  EXPECT_EQ(disc.get(18, 15), kRed);
  EXPECT_EQ(disc.get(18, 18), kWhite);
  EXPECT_EQ(count_color(disc, kRed), 29);  // the lattice points of a radius-3 disc
  RgbImage dot = make_rgb_image(3, 3);
  draw_circle_filled(dot, 1, 1, 0.0, kRed);
  EXPECT_EQ(count_color(dot, kRed), 1);
}

TEST(RgbImage, TextDrawsPixelsAndTextWidthMatches) {
  for (const int scale : {1, 2, 3}) {
    const std::string text = "Sky 25.5% -3\xC2\xB0 W/m\xC2\xB2 (ok)";
    RgbImage image = make_rgb_image(700, 60);
    draw_text(image, 4, 5, text, kRed, scale);
    EXPECT_GT(count_color(image, kRed), 0);
    const Box box = ink_box(image);
    EXPECT_EQ(box.x0, 4);
    EXPECT_EQ(box.width(), text_width(text, scale)) << "scale " << scale;
    EXPECT_LE(box.height(), text_height(scale));
    EXPECT_EQ(text_width(text, scale), scale * text_width(text, 1));
  }
  EXPECT_EQ(text_width("", 2), 0);
  EXPECT_EQ(text_width("ab\nabcd\nc"), text_width("abcd"));
  EXPECT_GT(text_width("WW"), text_width("ii"));  // proportional letters
  EXPECT_EQ(text_width("1111"), text_width("8888"));  // but tabular digits
}

TEST(RgbImage, EveryPrintableGlyphIsDistinctAndInked) {
  std::set<std::vector<std::uint8_t>> seen;
  for (char c = 33; c <= 126; ++c) {
    RgbImage image = make_rgb_image(8, 10);
    draw_text(image, 0, 0, std::string(1, c), kRed);
    EXPECT_GT(count_color(image, kRed), 0) << c;
    EXPECT_TRUE(seen.insert(image.rgb).second) << "glyph " << c << " duplicates another";
  }
  EXPECT_GT(text_width(" "), 0);
}

TEST(RgbImage, DegreeSignIsASmallCircleNotAQuestionMark) {
  RgbImage degree = make_rgb_image(8, 10);
  RgbImage question = make_rgb_image(8, 10);
  RgbImage unknown = make_rgb_image(8, 10);
  draw_text(degree, 0, 0, "\xC2\xB0", kRed);
  draw_text(question, 0, 0, "?", kRed);
  draw_text(unknown, 0, 0, "\xE2\x82\xAC", kRed);  // € has no glyph
  EXPECT_NE(degree.rgb, question.rgb);
  EXPECT_EQ(unknown.rgb, question.rgb);
  const Box box = ink_box(degree);
  EXPECT_EQ(box.y0, 0);  // raised, like a superscript
  EXPECT_LE(box.height(), 4);
  EXPECT_EQ(degree.get(box.x0 + 1, box.y0 + 1), kWhite);  // hollow
}

TEST(RgbImage, MalformedUtf8DrawsQuestionMarks) {
  for (const std::string bad : {"\xC2", "\xFF\xFE", "a\xE2\x82", "\x80\x80"}) {
    RgbImage image = make_rgb_image(40, 10);
    draw_text(image, 0, 0, bad, kRed);
    EXPECT_GT(text_width(bad), 0);
    EXPECT_GT(count_color(image, kRed), 0);
  }
}

TEST(RgbImage, VerticalTextIsRotated) {
  const std::string text = "irradiance";
  RgbImage image = make_rgb_image(40, 120);
  draw_text_vertical(image, 3, 4, text, kRed, 1);
  const Box box = ink_box(image);
  EXPECT_EQ(box.height(), text_width(text, 1));
  EXPECT_LE(box.width(), text_height(1));
  EXPECT_EQ(box.y0, 4);
  EXPECT_GE(box.x0, 3);
}

}  // namespace
}  // namespace skyleaf
