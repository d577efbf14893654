#pragma once
/// A small 2-D chart renderer for reports: scatter and line series on linear or
/// logarithmic axes, drawn on a Canvas (saved as PNG, SVG or PDF). Also the tick
/// choosers it uses, which the colour bars share.
#include "skyleaf/report/canvas.h"

#include <cstddef>
#include <string>
#include <vector>

namespace skyleaf {

/// One data series. `x` and `y` must have the same length (a mismatch is a bug).
/// Points that are not finite, or not > 0 on a logarithmic axis, are skipped; so
/// are the absurd magnitudes beyond 1e300 (below 1e-300 on a log axis), whose
/// ranges would overflow.
struct PlotSeries {
  std::string label;      ///< legend text; empty = not in the legend
  std::vector<double> x;  ///< abscissae, in the units of PlotStyle::x_label
  std::vector<double> y;  ///< ordinates, in the units of PlotStyle::y_label
  Rgb color;              ///< marker and line colour (see palette_color)
  bool points = true;     ///< draw a filled circle at each point
  bool lines = false;     ///< join consecutive drawable points (a skipped point breaks the line)
};

/// Layout and axes of a chart.
struct PlotStyle {
  std::string title;    ///< drawn centred on top; empty = none
  std::string x_label;  ///< under the x axis, e.g. "reference irradiance (W/m²)"
  std::string y_label;  ///< left of the y axis, reading upwards
  bool log_x = false;   ///< logarithmic x axis (base 10)
  bool log_y = false;   ///< logarithmic y axis (base 10)
  int width = 900;      ///< page width in pixels, 200–16384
  int height = 650;     ///< page height in pixels, 150–16384
  /// Dashed y = x reference line, for reference-vs-baseline scatter. Both axes
  /// then share one range so that the line is the diagonal. Ignored when exactly
  /// one axis is logarithmic (y = x would not be straight).
  bool one_to_one_line = false;
};

/// Renders the chart: frame, grid, nice ticks and labels (decades or 1-2-5 on log
/// axes), the series, a legend of the labelled series and the title. Axis ranges
/// cover the drawable points with a small margin; no series or no drawable point
/// gives an empty frame over [0, 1] (or [1, 10] on a log axis). Skipped points are
/// counted, noted on the chart and, when `skipped_points` is given, stored there.
Canvas render_plot(const std::vector<PlotSeries>& series, const PlotStyle& style,
                   std::size_t* skipped_points = nullptr);

/// One axis tick: its value in data units and the label to print.
struct AxisTick {
  double value = 0.0;
  std::string label;
};

/// About `target_count` (≥ 2) ticks at round values (1, 2, 2.5 or 5 × 10^k apart)
/// within [lo, hi], with labels that all show the same number of decimals.
/// Requires finite lo < hi.
std::vector<AxisTick> linear_ticks(double lo, double hi, int target_count);

/// Ticks within [lo, hi] for a logarithmic axis: powers of ten when the range
/// holds at least three (thinned to about `target_count`), else 1-2-5 × 10^k,
/// else 1…9 × 10^k, else linear ticks. Requires 0 < lo < hi, both finite.
std::vector<AxisTick> log_ticks(double lo, double hi, int target_count);

}  // namespace skyleaf
