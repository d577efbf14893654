#pragma once
/// An 8-bit RGB raster: the pixels of a false-colour field before they go on a
/// Canvas (canvas.h), and a saved picture read back. It draws nothing itself.
#include "skyleaf/core/error.h"

#include <cstddef>
#include <cstdint>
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

  /// Sets pixel (x, y); a pixel off the image is ignored.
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
inline RgbImage make_rgb_image(int width, int height, Rgb background = Rgb{255, 255, 255}) {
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

}  // namespace skyleaf
