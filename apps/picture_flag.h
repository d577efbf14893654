#pragma once
// --format png|svg|pdf, the one flag every picture-writing command shares.
#include <skyleaf/report/picture_format.h>

#include <CLI/CLI.hpp>

#include <string>

namespace skyleaf::cli {

/// Registers --format into `format` ("" when not given) in the group `group`; the
/// command resolves it with choose_picture_format (picture_format.h) before any work.
void add_picture_format_flag(CLI::App& app, std::string& format, const std::string& group = "Picture");

}  // namespace skyleaf::cli
