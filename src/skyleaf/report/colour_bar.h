#pragma once
/// The vertical viridis colour bar beside every false-colour picture (sky maps,
/// plant renders): highest value on top, round ticks with labels, and the units
/// upright beside them when they fit the bar's height.
#include "skyleaf/report/canvas.h"
#include "skyleaf/report/colour_scale.h"
#include "skyleaf/report/plot.h"

#include <string>
#include <vector>

namespace skyleaf {

struct ColourBar {
  ColourScale scale;
  std::vector<AxisTick> ticks;  ///< at round values of the scale (linear_ticks or log_ticks)
  std::string units;            ///< empty = none
  int height_px = 200;          ///< of the coloured strip, ≥ 2

  /// The ticks for `scale` (about `target_count`), and the rest as given.
  static ColourBar make(const ColourScale& scale, int target_count, const std::string& units, int height_px);

  /// True when the units fit upright beside the labels (else draw them elsewhere).
  bool units_fit() const;
  /// From the strip's left edge to the right end of the labels (and the units when
  /// they fit), pixels.
  double width_px() const;
};

constexpr double kColourBarLabelPx = 14.0;  ///< font size of its labels
constexpr int kColourBarStripPx = 24;       ///< width of the coloured strip

/// Draws `bar` with the strip's top-left corner at (x, y): the strip is a raster,
/// one row of pixels per colour, so every row has exactly its colour-map colour.
void draw_colour_bar(Canvas& canvas, double x, double y, const ColourBar& bar);

}  // namespace skyleaf
