#pragma once
/// A plain in-memory float raster: the one image type the renderers produce and
/// the EXR writer consumes. Row 0 is the top of the picture, x grows to the right.
#include "skyleaf/core/error.h"

#include <cstddef>
#include <vector>

namespace skyleaf {

/// A width × height raster of `channels` floats per pixel, row-major and
/// channel-interleaved: pixel (x, y) channel c sits at (y·width + x)·channels + c.
/// Row 0 is the top row. Units are whatever the producer says (e.g. W m⁻²); the
/// type itself attaches none.
struct FloatImage {
  int width = 0;     ///< pixels per row, ≥ 0
  int height = 0;    ///< rows, ≥ 0
  int channels = 1;  ///< floats per pixel, ≥ 1
  std::vector<float> pixels;  ///< width·height·channels values, row-major, interleaved

  /// True when (x, y) is a pixel of the image.
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }

  /// Index of (x, y, c) in `pixels`. Checked: an out-of-range pixel or channel is
  /// a bug (throws std::logic_error), never silent memory corruption.
  std::size_t index(int x, int y, int c = 0) const {
    SKYLEAF_CHECK_MSG(contains(x, y) && c >= 0 && c < channels,
                      "pixel (" << x << ", " << y << ", " << c << ") outside " << width
                                << "x" << height << "x" << channels);
    return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
            static_cast<std::size_t>(x)) * static_cast<std::size_t>(channels) +
           static_cast<std::size_t>(c);
  }

  /// Channel c of pixel (x, y), writable. Checked like index().
  float& at(int x, int y, int c = 0) { return pixels[index(x, y, c)]; }
  /// Channel c of pixel (x, y). Checked like index().
  float at(int x, int y, int c = 0) const { return pixels[index(x, y, c)]; }
};

/// A width × height image of `channels` channels, every value `fill`.
/// Requires width, height ≥ 0 and channels ≥ 1 (a violation is a bug).
inline FloatImage make_float_image(int width, int height, int channels, float fill = 0.0f) {
  SKYLEAF_CHECK_MSG(width >= 0 && height >= 0 && channels >= 1,
                    "bad image shape " << width << "x" << height << "x" << channels);
  FloatImage image;
  image.width = width;
  image.height = height;
  image.channels = channels;
  image.pixels.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) *
                          static_cast<std::size_t>(channels),
                      fill);
  return image;
}

}  // namespace skyleaf
