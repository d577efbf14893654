#include "skyleaf/report/colour_scale.h"

#include "skyleaf/core/error.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace skyleaf {
namespace {

std::string describe(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

void check_limit(const std::string& what, const char* name, double v, bool log) {
  if (std::isnan(v)) return;  // from the data
  // Beyond ±1e300 the span of the scale could overflow.
  if (!(std::fabs(v) <= 1e300)) throw InputError(what + " " + name + " is " + describe(v));
  if (log && v <= 0.0) throw InputError("log-scale " + what + " needs " + name + " > 0, got " + describe(v));
}

}  // namespace

double ColourScale::fraction(double v) const {
  double f;
  if (log) {
    if (!(v > 0.0)) return 0.0;
    f = (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo));
  } else {
    f = (v - lo) / (hi - lo);
  }
  return std::clamp(f, 0.0, 1.0);
}

ColourScale choose_colour_scale(const std::string& what, bool log, double min_value, double max_value,
                                double data_lo, double data_hi, bool have_data) {
  check_limit(what, "min_value", min_value, log);
  check_limit(what, "max_value", max_value, log);
  const bool fixed_lo = !std::isnan(min_value);
  const bool fixed_hi = !std::isnan(max_value);
  // Limits closer than a billionth apart would give ticks that cannot be labelled.
  if (fixed_lo && fixed_hi && !(max_value - min_value > 1e-9 * std::max(std::fabs(min_value), std::fabs(max_value))))
    throw InputError(what + " min_value " + describe(min_value) + " is not clearly below max_value " +
                     describe(max_value));
  ColourScale s;
  s.log = log;
  if (s.log) {
    s.lo = 1.0;
    s.hi = 10.0;
  }
  if (have_data) {
    s.lo = data_lo;
    s.hi = data_hi;
  } else if (fixed_lo != fixed_hi) {
    s.lo = s.hi = fixed_lo ? min_value : max_value;
  }
  if (fixed_lo) s.lo = min_value;
  if (fixed_hi) s.hi = max_value;
  if (s.lo < s.hi) return s;

  // Empty or inverted: keep a given limit exactly and move the other.
  const double v = fixed_lo ? s.lo : s.hi;
  if (s.log) {
    if (fixed_lo) s.hi = s.lo * 10.0;
    else if (fixed_hi) s.lo = s.hi / 10.0;
    else { s.lo = v / std::sqrt(10.0); s.hi = v * std::sqrt(10.0); }
  } else {
    const double d = v == 0.0 ? 1.0 : std::fabs(v) * 0.1;
    if (fixed_lo) s.hi = s.lo + d;
    else if (fixed_hi) s.lo = s.hi - d;
    else if (v == 0.0) { s.lo = 0.0; s.hi = 1.0; }
    else { s.lo = v - d; s.hi = v + d; }
  }
  return s;
}

}  // namespace skyleaf
