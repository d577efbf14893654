#pragma once
/// Number formats of the Markdown tables the studies write (accuracy_study.h,
/// adaptive_study.h), so that their tables read alike.
#include <cstdint>
#include <cstdio>
#include <string>

namespace skyleaf {

/// 1234567 → "1,234,567".
inline std::string with_commas(uint64_t n) {
  std::string s = std::to_string(n);
  for (int i = static_cast<int>(s.size()) - 3; i > 0; i -= 3) s.insert(static_cast<std::size_t>(i), ",");
  return s;
}

/// x with `digits` decimals.
inline std::string fixed(double x, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

}  // namespace skyleaf
