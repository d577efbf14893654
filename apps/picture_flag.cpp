#include "picture_flag.h"

namespace skyleaf::cli {

void add_picture_format_flag(CLI::App& app, std::string& format, const std::string& group) {
  app.add_option("--format", format,
                 "picture format: png, svg or pdf (default: the picture's file name extension, else png)")
      ->group(group);
}
}  // namespace skyleaf::cli
