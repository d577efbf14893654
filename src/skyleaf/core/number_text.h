#pragma once
/// Numbers spelled by untrusted text (mesh and weather files): the whole token must be
/// the number, in the C locale, so "1.5x", "" and "1,5" are refused, not half-read.
#include <cstdint>
#include <string_view>

namespace skyleaf {

/// Parses a decimal number the whole of `token` spells (leading '+' allowed). An
/// out-of-range magnitude (1e999) gives ±infinity and true: callers that need finite
/// values check and name the element. False if `token` is not a number.
bool parse_double(std::string_view token, double& value);

/// Parses a decimal integer the whole of `token` spells (leading '+' allowed).
bool parse_int(std::string_view token, int64_t& value);

}  // namespace skyleaf
