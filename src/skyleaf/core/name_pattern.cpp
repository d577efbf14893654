#include "skyleaf/core/name_pattern.h"

#include "skyleaf/core/error.h"

#include <algorithm>

namespace skyleaf {

std::regex compile_name_pattern(const std::string& pattern, const std::string& where, const std::string& what) {
  if (pattern.size() > kMaxNamePatternChars)
    throw InputError(where + ": the " + what + " has " + std::to_string(pattern.size()) + " characters; at most " +
                     std::to_string(kMaxNamePatternChars));
  double copies = 1.0;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] == '\\') {
      ++i;
      continue;
    }
    if (pattern[i] != '{') continue;
    double largest = 0.0, value = 0.0;
    for (std::size_t k = i + 1; k < pattern.size() && pattern[k] != '}'; ++k) {
      if (pattern[k] >= '0' && pattern[k] <= '9') {
        value = std::min(1e9, value * 10.0 + (pattern[k] - '0'));
        largest = std::max(largest, value);
      } else {
        value = 0.0;
      }
    }
    copies *= std::max(1.0, largest);
  }
  if (copies > kMaxNamePatternCopies)
    throw InputError(where + ": " + what + " '" + pattern + "': its repetition counts multiply to more than " +
                     std::to_string(static_cast<int>(kMaxNamePatternCopies)));
  try {
    return std::regex(pattern, std::regex::ECMAScript);
  } catch (const std::regex_error& e) {
    throw InputError(where + ": " + what + " '" + pattern + "' is not a valid regular expression: " + e.what());
  }
}

}  // namespace skyleaf
