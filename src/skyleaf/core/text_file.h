#pragma once
/// Reading a whole input file as bytes, with the one message every reader gives when
/// it cannot: "<path>: cannot open <what>".
#include <string>

namespace skyleaf {

/// The file's bytes. InputError naming `path` and `what` (e.g. "the weather file") if
/// it cannot be opened or read.
std::string read_text_file(const std::string& path, const std::string& what);

}  // namespace skyleaf
