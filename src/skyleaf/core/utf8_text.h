#pragma once
/// Names read from input files (leaf groups, CSV cells, a weather station) end up in
/// the JSON summaries, and JSON holds UTF-8 only: a name that is not UTF-8 is refused
/// where it is read, with the file and line, rather than failing when the summary is
/// written after the whole run.
#include <string>
#include <string_view>

namespace skyleaf {

/// Throws InputError "<where>: <what> is not UTF-8 text (byte 0xFF at byte 5); save
/// the file as UTF-8" if `text` holds an invalid or truncated UTF-8 sequence.
void check_utf8(std::string_view text, const std::string& where, const std::string& what);

}  // namespace skyleaf
