#pragma once
/// The regular expressions users give to pick leaves by name (`--receivers`, the optics
/// file's leaf patterns). std::regex compiles and matches recursively and copies a
/// repeated group once per count, so a short pattern can exhaust the stack or memory
/// ("((a{99}){99}){99}" is a million states); leaf names need none of that, so patterns
/// are bounded before they are compiled.
#include <cstddef>
#include <regex>
#include <string>

namespace skyleaf {

inline constexpr std::size_t kMaxNamePatternChars = 256;
/// Most copies of a repeated group a pattern may ask for: the product of its largest
/// repetition counts.
inline constexpr double kMaxNamePatternCopies = 1000.0;

/// The ECMAScript regex of `pattern`. Throws InputError "<where>: …" naming `what`
/// (e.g. "leaf pattern") if it is longer than kMaxNamePatternChars, its repetition
/// counts multiply past kMaxNamePatternCopies, or it does not compile.
std::regex compile_name_pattern(const std::string& pattern, const std::string& where, const std::string& what);

}  // namespace skyleaf
