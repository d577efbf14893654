#pragma once
/// The value → colour-bar position mapping that every false-colour picture shares
/// (sky maps, plant renders): linear or log, from given limits or the data's.
#include <string>

namespace skyleaf {

struct ColourScale {
  bool log = false;
  double lo = 0.0;  ///< in value units, lo < hi (both > 0 on a log scale)
  double hi = 1.0;

  /// Position in [0, 1] along the bar; zero and negatives on a log scale give 0.
  double fraction(double v) const;
};

/// The given limits (NaN = from the data), else the data's [data_lo, data_hi]; an
/// empty or inverted range is widened keeping a given limit exactly, so the scale
/// never divides by zero (an all-zero linear field gets [0, 1]). `what` names the
/// picture in errors. Throws InputError for infinite limits, limits ≤ 0 on a log
/// scale, or a min not clearly below the max.
ColourScale choose_colour_scale(const std::string& what, bool log, double min_value, double max_value,
                                double data_lo, double data_hi, bool have_data);

}  // namespace skyleaf
