#pragma once
/// A page to draw a chart or a false-colour picture on, saved as PNG, SVG or PDF.
/// This is the only file of skyleaf that sees Cairo. Drawing calls are recorded as
/// vectors and replayed when the page is saved, so one drawing saves in any format:
/// lines, shapes and text stay vectors in SVG and PDF, and only an embedded raster
/// (a sky map's pixels) is a raster there. Text is DejaVu Sans.
/// Coordinates are PNG pixels (SVG px, PDF points), x right, y down, (0, 0) the
/// top-left corner of the page; pixel (i, j) covers [i, i+1] × [j, j+1].
#include "skyleaf/report/picture_format.h"
#include "skyleaf/report/rgb_image.h"

#include <memory>
#include <string>
#include <vector>

namespace skyleaf {

struct Point {
  double x = 0.0;  ///< pixels from the left
  double y = 0.0;  ///< pixels from the top
};

/// Where a text's anchor point sits on it.
enum class HAlign { kLeft, kCentre, kRight };
enum class VAlign {
  kTop,       ///< the top of the capitals
  kMiddle,    ///< half-way up the capitals, for labels beside a tick
  kBaseline,  ///< the baseline
};

struct TextStyle {
  double size_px = 13.0;  ///< font size (em), pixels
  Rgb colour{20, 20, 20};
  HAlign halign = HAlign::kLeft;
  VAlign valign = VAlign::kTop;
  bool bold = false;
  /// Counter-clockwise turn about the anchor, degrees: 90 reads bottom to top,
  /// as a y-axis label. Alignment is along the turned text.
  double angle_deg = 0.0;
};

/// Width in pixels of `text` (UTF-8, one line) at `size_px` in the canvas's font,
/// the same on every canvas: layouts measure before they draw.
double text_width_px(const std::string& text, double size_px, bool bold = false);

/// Height of the capitals at `size_px` (DejaVu Sans's cap height, 0.73 em).
double cap_height_px(double size_px);

/// The size, at most `size_px` and at least 8, at which a bold `title` fits in
/// `available_px`.
double fitting_title_px(const std::string& title, double size_px, double available_px);

class Canvas {
 public:
  /// A width × height page (each 1–16384 pixels) filled with `background`.
  Canvas(int width_px, int height_px, Rgb background = Rgb{255, 255, 255});
  ~Canvas();
  Canvas(Canvas&&) noexcept;
  Canvas& operator=(Canvas&&) noexcept;
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  int width() const;
  int height() const;

  void fill_rect(double x, double y, double w, double h, Rgb colour);
  /// The outline of a rectangle, the line centred on its edges.
  void stroke_rect(double x, double y, double w, double h, Rgb colour, double line_px = 1.0);
  /// A straight line; `dash_px` > 0 makes it dashed (dash_px on, 0.6·dash_px off).
  void line(Point a, Point b, Rgb colour, double line_px = 1.0, double dash_px = 0.0);
  /// Consecutive points joined (round joins); fewer than two points draw nothing.
  void polyline(const std::vector<Point>& points, Rgb colour, double line_px = 1.0, double dash_px = 0.0);
  /// A closed polygon filled (non-zero rule), with antialiased edges.
  void fill_polygon(const std::vector<Point>& points, Rgb colour);
  /// A filled triangle with crisp (not antialiased) edges: in a PNG, triangles that
  /// share an edge then tile it exactly, with no seam of blended pixels.
  void fill_triangle(Point a, Point b, Point c, Rgb colour);
  void fill_circle(Point centre, double radius_px, Rgb colour);
  void stroke_circle(Point centre, double radius_px, Rgb colour, double line_px = 1.0, double dash_px = 0.0);
  /// One line of UTF-8 text anchored at `anchor` as `style` says.
  void text(Point anchor, const std::string& text, const TextStyle& style);
  /// A page title: bold, centred across the page, the capitals' top at `top_px`.
  void title(const std::string& title, double size_px, double top_px);
  /// The pixels of `image` with its top-left corner at (x, y), one image pixel per
  /// page pixel (magnify the raster first if it should be bigger).
  void image(const RgbImage& image, double x, double y);
  /// Draws `other` (a whole page, as vectors) with its top-left corner at (x, y):
  /// several charts side by side on one page.
  void paste(const Canvas& other, double x, double y);

  /// The page as PNG would store it: sRGB pixels, for tests and previews.
  RgbImage to_image() const;
  /// Saves the page to `path` atomically (complete or not at all, an older file
  /// untouched). In SVG, whose text Cairo draws as glyph outlines, every label is
  /// also kept as invisible <text>, so the picture can be searched and its text
  /// copied. Throws IoError naming `path`.
  void save(const std::string& path, PictureFormat format) const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

/// Reads an 8-bit PNG (as Cairo decodes it; alpha dropped) for tests and tools.
/// Throws InputError naming the file when it is missing, not a PNG or corrupt.
RgbImage read_png(const std::string& path);

}  // namespace skyleaf
