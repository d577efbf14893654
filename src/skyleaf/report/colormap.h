#pragma once
/// Colour maps for false-colour previews and charts: the perceptually uniform
/// sequential maps viridis and magma, and a categorical palette for series.
#include "skyleaf/report/rgb_image.h"

namespace skyleaf {

/// Viridis (dark blue-purple (68, 1, 84) at 0 → yellow (253, 231, 37) at 1).
/// `t` is clamped to [0, 1]; NaN maps like 0. Lightness rises monotonically, so
/// the map reads correctly in grey scale and for colour-blind viewers.
Rgb colormap_viridis(double t);

/// Magma (near-black (0, 0, 4) at 0 → pale yellow (252, 253, 191) at 1).
/// `t` is clamped to [0, 1]; NaN maps like 0.
Rgb colormap_magma(double t);

/// The i-th colour of the categorical Tableau 10 palette, for telling chart
/// series apart; i wraps around modulo 10 (negative i too).
Rgb palette_color(int i);

}  // namespace skyleaf
