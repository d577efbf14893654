#pragma once
/// False-colour previews of a scalar field (an irradiance map, a sky-view
/// factor, an error map): the field in viridis beside a labelled colour bar,
/// ready for write_png.
#include "skyleaf/report/float_image.h"
#include "skyleaf/report/rgb_image.h"

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace skyleaf {

/// How to colour and label a scalar map.
struct ScalarMapStyle {
  std::string title;       ///< drawn centred on top; empty = none
  std::string units;       ///< beside the colour bar (below it if too long), e.g. "W/m²"
  bool log_scale = false;  ///< colour by log10 of the value; values ≤ 0 get the lowest colour
  /// Value of the lowest colour, in the field's units; NaN = the smallest value
  /// present (the smallest positive one on a log scale). Must be > 0 on a log scale.
  double min_value = std::numeric_limits<double>::quiet_NaN();
  /// Value of the highest colour; NaN = the largest value present.
  double max_value = std::numeric_limits<double>::quiet_NaN();
};

/// Renders channel 0 of `values` in viridis, magnified by a whole factor (up to
/// 16) until its longer side reaches about 512 pixels, with a vertical colour bar
/// on the right carrying about 5 ticks at round values (decades or 1-2-5 × 10^k
/// on a log scale) and the units, and the title on top.
/// `mask` has one entry per pixel, row-major, 1 = the pixel has a value; empty =
/// every pixel has one. Pixels without a value, and non-finite values, are drawn
/// dark grey. A field with no usable value (all masked, or nothing > 0 on a log
/// scale) still renders, over a default range and with a note saying so.
/// A mask of the wrong size is a bug; a non-finite, non-NaN limit, a limit ≤ 0 on
/// a log scale, or min_value ≥ max_value throws InputError.
RgbImage render_scalar_map(const FloatImage& values, const std::vector<std::uint8_t>& mask,
                           const ScalarMapStyle& style);

}  // namespace skyleaf
