#pragma once
/// How skyleaf's tables write their cells.
#include <cmath>
#include <cstdio>
#include <string>

namespace skyleaf {

/// A number with 9 significant digits (float precision and a little more), "-0" as
/// "0", and NaN as an empty cell: an undefined value, never a number.
inline std::string csv_number(double v) {
  if (std::isnan(v)) return "";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", v == 0.0 ? 0.0 : v);
  return buf;
}

/// A text cell, quoted (RFC 4180) when it holds a comma, a quote or a line break.
inline std::string csv_text(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace skyleaf
