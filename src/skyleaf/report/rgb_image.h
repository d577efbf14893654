#pragma once
/// An 8-bit RGB raster and the few drawing primitives the preview and chart
/// renderers need: rectangles, lines, filled circles and bitmap text. Every
/// primitive clips to the image, so callers may draw partly or wholly off-image.
/// Coordinates are pixels, x to the right, y down, (0, 0) the top-left pixel.
#include "skyleaf/core/error.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace skyleaf {

/// An sRGB-encoded colour, 0–255 per channel.
struct Rgb {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;

  friend bool operator==(const Rgb& a, const Rgb& b) {
    return a.r == b.r && a.g == b.g && a.b == b.b;
  }
  friend bool operator!=(const Rgb& a, const Rgb& b) { return !(a == b); }
};

/// A width × height 8-bit RGB image, row-major, 3 bytes per pixel (r, g, b),
/// row 0 at the top.
struct RgbImage {
  int width = 0;   ///< pixels per row, ≥ 0
  int height = 0;  ///< rows, ≥ 0
  std::vector<std::uint8_t> rgb;  ///< width·height·3 bytes

  /// True when (x, y) is a pixel of the image.
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }

  /// Sets pixel (x, y); a pixel off the image is ignored (that is the clipping
  /// every primitive relies on).
  void set(int x, int y, Rgb c) {
    if (!contains(x, y)) return;
    const std::size_t i = offset(x, y);
    rgb[i] = c.r;
    rgb[i + 1] = c.g;
    rgb[i + 2] = c.b;
  }

  /// Colour of pixel (x, y). Checked: reading off the image is a bug.
  Rgb get(int x, int y) const {
    SKYLEAF_CHECK_MSG(contains(x, y),
                      "pixel (" << x << ", " << y << ") outside " << width << "x" << height);
    const std::size_t i = offset(x, y);
    return Rgb{rgb[i], rgb[i + 1], rgb[i + 2]};
  }

 private:
  std::size_t offset(int x, int y) const {
    return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
            static_cast<std::size_t>(x)) * 3;
  }
};

/// A width × height image filled with `background` (width, height ≥ 0).
RgbImage make_rgb_image(int width, int height, Rgb background = Rgb{255, 255, 255});

/// Fills the w × h rectangle whose top-left pixel is (x, y); w or h ≤ 0 draws nothing.
void fill_rect(RgbImage& image, int x, int y, int w, int h, Rgb color);

/// Draws the 1-pixel outline of the w × h rectangle whose top-left pixel is (x, y).
void draw_rect(RgbImage& image, int x, int y, int w, int h, Rgb color);

/// Draws a straight line from (x0, y0) to (x1, y1), both endpoints included, at
/// any slope. `thickness` ≥ 1 pixels, centred on the ideal line. Endpoints may be
/// far off the image: the segment is clipped first, so the cost is bounded by the
/// image size, not by the coordinates.
void draw_line(RgbImage& image, int x0, int y0, int x1, int y1, Rgb color, int thickness = 1);

/// Like draw_line, but dashed: `dash` pixels on, `gap` pixels off (both ≥ 1),
/// the pattern starting at (x0, y0).
void draw_dashed_line(RgbImage& image, int x0, int y0, int x1, int y1, Rgb color,
                      int dash = 8, int gap = 5, int thickness = 1);

/// Fills the disc of `radius` pixels (≥ 0) around pixel (cx, cy): every pixel
/// whose centre lies within radius of the centre pixel's. Radius 0 sets one pixel.
void draw_circle_filled(RgbImage& image, int cx, int cy, double radius, Rgb color);

/// Draws UTF-8 `text` with the embedded 5×7 font magnified `scale` ≥ 1 times.
/// (x, y) is the top-left of the first glyph's cell; capitals are 7·scale pixels
/// tall and descenders reach 2·scale below them. '\n' starts a new line
/// text_line_height(scale) lower. Printable ASCII and ° ² ³ µ have glyphs; other
/// characters draw as '?'.
void draw_text(RgbImage& image, int x, int y, const std::string& text, Rgb color, int scale = 1);

/// Draws `text` rotated a quarter turn counter-clockwise (reading bottom to top),
/// as for a y-axis label. (x, y) is the top-left of the rotated box, which is
/// text_height(scale) wide and text_width(text, scale) tall.
void draw_text_vertical(RgbImage& image, int x, int y, const std::string& text, Rgb color,
                        int scale = 1);

/// Width in pixels of `text` as draw_text draws it (the widest line); 0 for "".
int text_width(const std::string& text, int scale = 1);

/// Height in pixels of one line of text including descenders: 9·scale.
int text_height(int scale = 1);

/// Distance in pixels between the tops of consecutive lines: 11·scale.
int text_line_height(int scale = 1);

/// The images side by side, left to right, tops aligned, on a white background as
/// tall as the tallest: several charts in one picture.
RgbImage join_horizontally(const std::vector<RgbImage>& images);

}  // namespace skyleaf
