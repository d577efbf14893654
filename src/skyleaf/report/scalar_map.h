#pragma once
/// False-colour previews of a scalar field (an irradiance map, a sky-view
/// factor, an error map): the field in viridis beside a labelled colour bar, on a
/// Canvas (the field's pixels a raster, everything else vectors).
#include "skyleaf/report/canvas.h"
#include "skyleaf/report/float_image.h"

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
  /// The field is a square angular fisheye of the sky looking up (sky_map.h: zenith
  /// at the centre, north up, east left, horizon at the disc's edge): add rings of
  /// zenith angle 30°, 60° and 90° with labels, and N, E, S, W around the horizon.
  /// Masked pixels (outside the disc) are then left white.
  bool sky_fisheye = false;
};

/// Renders channel 0 of `values` in viridis, magnified by a whole factor (up to
/// 16) until its longer side reaches about 512 pixels, with a vertical colour bar
/// on the right carrying about 5 ticks at round values (decades or 1-2-5 × 10^k
/// on a log scale) and the units, and the title on top.
/// The map's top-left pixel is at (16, 16), or (16, 46) under a title; a sky
/// fisheye's is 24 pixels further right and down, room for the compass letters.
/// `mask` has one entry per pixel, row-major, 1 = the pixel has a value; empty =
/// every pixel has one. Pixels without a value, and non-finite values, are drawn
/// dark grey. A field with no usable value (all masked, or nothing > 0 on a log
/// scale) still renders, over a default range and with a note saying so.
/// A mask of the wrong size is a bug; a non-finite, non-NaN limit, a limit ≤ 0 on
/// a log scale, or min_value ≥ max_value throws InputError.
Canvas render_scalar_map(const FloatImage& values, const std::vector<std::uint8_t>& mask,
                           const ScalarMapStyle& style);

}  // namespace skyleaf
