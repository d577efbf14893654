#include "skyleaf/report/rgb_image.h"

#include "skyleaf/report/bitmap_font.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace skyleaf {
namespace {

// Rectangles are clipped in 64-bit arithmetic so that x + w cannot overflow
// whatever int coordinates a caller passes.
void fill_clipped(RgbImage& image, std::int64_t x, std::int64_t y, std::int64_t w,
                  std::int64_t h, Rgb color) {
  const std::int64_t x0 = std::max<std::int64_t>(x, 0);
  const std::int64_t y0 = std::max<std::int64_t>(y, 0);
  const std::int64_t x1 = std::min<std::int64_t>(x + w, image.width);
  const std::int64_t y1 = std::min<std::int64_t>(y + h, image.height);
  for (std::int64_t py = y0; py < y1; ++py)
    for (std::int64_t px = x0; px < x1; ++px)
      image.set(static_cast<int>(px), static_cast<int>(py), color);
}

void stamp(RgbImage& image, int x, int y, int thickness, Rgb color) {
  if (thickness <= 1) {
    image.set(x, y, color);
    return;
  }
  const int lo = -(thickness - 1) / 2;
  fill_clipped(image, std::int64_t{x} + lo, std::int64_t{y} + lo, thickness, thickness, color);
}

// Liang–Barsky clipping of the segment to the box; false when nothing is left.
// `t_start` receives the parameter (0..1) of the clipped start on the original.
bool clip_segment(double& x0, double& y0, double& x1, double& y1, double xmin, double ymin,
                  double xmax, double ymax, double& t_start) {
  const double dx = x1 - x0;
  const double dy = y1 - y0;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {x0 - xmin, xmax - x0, y0 - ymin, ymax - y0};
  double t0 = 0.0;
  double t1 = 1.0;
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;  // parallel to this edge and outside it
      continue;
    }
    const double r = q[i] / p[i];
    if (p[i] < 0.0) {
      if (r > t1) return false;
      t0 = std::max(t0, r);
    } else {
      if (r < t0) return false;
      t1 = std::min(t1, r);
    }
  }
  const double sx = x0;
  const double sy = y0;
  // Endpoints inside the box are kept exactly; only cut ends are recomputed.
  if (t0 > 0.0) {
    x0 = sx + t0 * dx;
    y0 = sy + t0 * dy;
  }
  if (t1 < 1.0) {
    x1 = sx + t1 * dx;
    y1 = sy + t1 * dy;
  }
  t_start = t0;
  return true;
}

// Walks the clipped line pixel by pixel (Bresenham), calling plot(x, y, step)
// where step counts pixels from the unclipped start, for dash patterns.
template <class Plot>
void walk_line(const RgbImage& image, int ax, int ay, int bx, int by, int pad, Plot plot) {
  double x0 = ax, y0 = ay, x1 = bx, y1 = by;
  double t_start = 0.0;
  const double major = std::max(std::fabs(x1 - x0), std::fabs(y1 - y0));
  if (!clip_segment(x0, y0, x1, y1, -pad, -pad, image.width - 1 + pad, image.height - 1 + pad,
                    t_start))
    return;
  int cx = static_cast<int>(std::lround(x0));
  int cy = static_cast<int>(std::lround(y0));
  const int ex = static_cast<int>(std::lround(x1));
  const int ey = static_cast<int>(std::lround(y1));
  const int dx = std::abs(ex - cx);
  const int dy = -std::abs(ey - cy);
  const int sx = cx < ex ? 1 : -1;
  const int sy = cy < ey ? 1 : -1;
  long long step = std::llround(t_start * major);
  int err = dx + dy;
  for (;;) {
    plot(cx, cy, step++);
    if (cx == ex && cy == ey) break;
    const int e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      cx += sx;
    }
    if (e2 <= dx) {
      err += dx;
      cy += sy;
    }
  }
}

// Decodes one UTF-8 character at text[i], advancing i; malformed bytes decode to
// U+FFFD one byte at a time, so bad input still terminates and draws '?'.
std::uint32_t next_codepoint(const std::string& text, std::size_t& i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b0 = byte(i);
  int extra = 0;
  std::uint32_t cp = 0;
  if (b0 < 0x80) {
    ++i;
    return b0;
  } else if ((b0 & 0xE0) == 0xC0) {
    extra = 1;
    cp = b0 & 0x1Fu;
  } else if ((b0 & 0xF0) == 0xE0) {
    extra = 2;
    cp = b0 & 0x0Fu;
  } else if ((b0 & 0xF8) == 0xF0) {
    extra = 3;
    cp = b0 & 0x07u;
  } else {
    ++i;
    return 0xFFFD;
  }
  if (i + static_cast<std::size_t>(extra) >= text.size()) {  // truncated sequence
    ++i;
    return 0xFFFD;
  }
  for (int k = 1; k <= extra; ++k) {
    const unsigned char b = byte(i + static_cast<std::size_t>(k));
    if ((b & 0xC0) != 0x80) {
      ++i;
      return 0xFFFD;
    }
    cp = (cp << 6) | (b & 0x3Fu);
  }
  i += static_cast<std::size_t>(extra) + 1;
  return cp;
}

int glyph_advance(const bitmap_font::Glyph& g) { return g.right - g.left + 2; }

// Lays out text and calls ink(u, v) for each lit font pixel, in font pixels from
// the top-left of the text box (u along the line, v down).
template <class Ink>
void layout_text(const std::string& text, Ink ink) {
  int u = 0;
  int v = 0;
  for (std::size_t i = 0; i < text.size();) {
    const std::uint32_t cp = next_codepoint(text, i);
    if (cp == '\n') {
      u = 0;
      v += text_line_height(1);
      continue;
    }
    const bitmap_font::Glyph& g = bitmap_font::glyph(cp == '\t' ? ' ' : cp);
    for (int r = 0; r < bitmap_font::kRows; ++r) {
      const unsigned bits = g.rows[static_cast<std::size_t>(r)];
      for (int c = g.left; c <= g.right; ++c)
        if (bits & (1u << (bitmap_font::kColumns - 1 - c))) ink(u + c - g.left, v + r);
    }
    u += glyph_advance(g);
  }
}

}  // namespace

RgbImage make_rgb_image(int width, int height, Rgb background) {
  SKYLEAF_CHECK_MSG(width >= 0 && height >= 0, "bad image size " << width << "x" << height);
  RgbImage image;
  image.width = width;
  image.height = height;
  image.rgb.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3);
  for (std::size_t i = 0; i < image.rgb.size(); i += 3) {
    image.rgb[i] = background.r;
    image.rgb[i + 1] = background.g;
    image.rgb[i + 2] = background.b;
  }
  return image;
}

void fill_rect(RgbImage& image, int x, int y, int w, int h, Rgb color) {
  if (w <= 0 || h <= 0) return;
  fill_clipped(image, x, y, w, h, color);
}

void draw_rect(RgbImage& image, int x, int y, int w, int h, Rgb color) {
  if (w <= 0 || h <= 0) return;
  fill_clipped(image, x, y, w, 1, color);
  fill_clipped(image, x, std::int64_t{y} + h - 1, w, 1, color);
  fill_clipped(image, x, y, 1, h, color);
  fill_clipped(image, std::int64_t{x} + w - 1, y, 1, h, color);
}

void draw_line(RgbImage& image, int x0, int y0, int x1, int y1, Rgb color, int thickness) {
  SKYLEAF_CHECK(thickness >= 1);
  walk_line(image, x0, y0, x1, y1, thickness,
            [&](int x, int y, long long) { stamp(image, x, y, thickness, color); });
}

void draw_dashed_line(RgbImage& image, int x0, int y0, int x1, int y1, Rgb color, int dash,
                      int gap, int thickness) {
  SKYLEAF_CHECK(thickness >= 1 && dash >= 1 && gap >= 1);
  const long long period = dash + gap;
  walk_line(image, x0, y0, x1, y1, thickness, [&](int x, int y, long long step) {
    if (step % period < dash) stamp(image, x, y, thickness, color);
  });
}

void draw_circle_filled(RgbImage& image, int cx, int cy, double radius, Rgb color) {
  SKYLEAF_CHECK_MSG(radius >= 0.0 && radius < 1e6, "bad radius " << radius);
  const auto r = static_cast<std::int64_t>(std::floor(radius));
  const double r2 = radius * radius + 1e-9;  // so that integer radii keep their axis pixels
  const std::int64_t y_lo = std::max<std::int64_t>(std::int64_t{cy} - r, 0);
  const std::int64_t y_hi = std::min<std::int64_t>(std::int64_t{cy} + r, image.height - 1);
  const std::int64_t x_lo = std::max<std::int64_t>(std::int64_t{cx} - r, 0);
  const std::int64_t x_hi = std::min<std::int64_t>(std::int64_t{cx} + r, image.width - 1);
  for (std::int64_t y = y_lo; y <= y_hi; ++y)
    for (std::int64_t x = x_lo; x <= x_hi; ++x) {
      const auto dx = static_cast<double>(x - cx);
      const auto dy = static_cast<double>(y - cy);
      if (dx * dx + dy * dy <= r2) image.set(static_cast<int>(x), static_cast<int>(y), color);
    }
}

void draw_text(RgbImage& image, int x, int y, const std::string& text, Rgb color, int scale) {
  SKYLEAF_CHECK(scale >= 1);
  layout_text(text, [&](int u, int v) {
    fill_clipped(image, std::int64_t{x} + std::int64_t{u} * scale,
                 std::int64_t{y} + std::int64_t{v} * scale, scale, scale, color);
  });
}

void draw_text_vertical(RgbImage& image, int x, int y, const std::string& text, Rgb color,
                        int scale) {
  SKYLEAF_CHECK(scale >= 1);
  const std::int64_t length = text_width(text, scale);
  // A quarter turn counter-clockwise: along-the-line u runs up, down-the-line v right.
  layout_text(text, [&](int u, int v) {
    fill_clipped(image, std::int64_t{x} + std::int64_t{v} * scale,
                 std::int64_t{y} + length - std::int64_t{u + 1} * scale, scale, scale, color);
  });
}

int text_width(const std::string& text, int scale) {
  SKYLEAF_CHECK(scale >= 1);
  int widest = 0;
  int line = 0;
  for (std::size_t i = 0; i < text.size();) {
    const std::uint32_t cp = next_codepoint(text, i);
    if (cp == '\n') {
      line = 0;
      continue;
    }
    line += glyph_advance(bitmap_font::glyph(cp == '\t' ? ' ' : cp));
    // The last glyph's trailing one-column gap is not part of the text.
    widest = std::max(widest, line - 1);
  }
  return widest * scale;
}

int text_height(int scale) { return bitmap_font::kRows * scale; }

int text_line_height(int scale) { return (bitmap_font::kRows + 2) * scale; }

RgbImage join_horizontally(const std::vector<RgbImage>& images) {
  int width = 0, height = 0;
  for (const RgbImage& im : images) {
    width += im.width;
    height = std::max(height, im.height);
  }
  RgbImage out = make_rgb_image(width, height);
  int x0 = 0;
  for (const RgbImage& im : images) {
    for (int y = 0; y < im.height; ++y)
      for (int x = 0; x < im.width; ++x) out.set(x0 + x, y, im.get(x, y));
    x0 += im.width;
  }
  return out;
}

}  // namespace skyleaf
