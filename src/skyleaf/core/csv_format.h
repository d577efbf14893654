#pragma once
/// How skyleaf's tables write their cells.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>

namespace skyleaf {

/// A number with 9 significant digits (float precision and a little more), "-0" as
/// "0", and NaN as an empty cell: an undefined value, never a number.
/// std::to_chars with a precision is printf's %.9g in the C locale, character for
/// character, without the locale and the allocation: a large table's cells cost a tenth.
inline void append_csv_number(std::string& out, double v) {
  if (std::isnan(v)) return;
  char buf[40];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v == 0.0 ? 0.0 : v, std::chars_format::general, 9);
  out.append(buf, r.ptr);
}
inline std::string csv_number(double v) {
  std::string s;
  append_csv_number(s, v);
  return s;
}

/// A text cell, quoted (RFC 4180) when it holds a comma, a quote or a line break.
inline std::string csv_text(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace skyleaf
