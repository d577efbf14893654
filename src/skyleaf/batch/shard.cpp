#include "skyleaf/batch/shard.h"

#include "skyleaf/core/error.h"

namespace skyleaf {
namespace {

// A positive decimal integer with no sign, blanks or other characters; 0 if it is not.
std::size_t parse_count(const std::string& s) {
  if (s.empty() || s.size() > 7) return 0;
  std::size_t v = 0;
  for (char c : s) {
    if (c < '0' || c > '9') return 0;
    v = v * 10 + static_cast<std::size_t>(c - '0');
  }
  return v;
}

}  // namespace

Shard parse_shard(const std::string& text) {
  const std::size_t slash = text.find('/');
  const std::string expected = "expected K/N with whole numbers 1 <= K <= N <= 1000000, e.g. 3/8";
  if (slash == std::string::npos) throw InputError("--shard '" + text + "': " + expected);
  Shard s;
  s.index = parse_count(text.substr(0, slash));
  s.count = parse_count(text.substr(slash + 1));
  if (s.index == 0 || s.count == 0 || s.count > 1000000 || s.index > s.count)
    throw InputError("--shard '" + text + "': " + expected);
  return s;
}

std::string shard_name(const Shard& s) { return std::to_string(s.index) + "/" + std::to_string(s.count); }

}  // namespace skyleaf
