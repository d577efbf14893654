#pragma once
// Runs the skyleaf command line in-process, as the CLI tests need it.
#include "cli.h"

#include <sstream>
#include <string>
#include <vector>

namespace skyleaf::test {

struct CliResult {
  int code;
  std::string out, err;
};

inline CliResult run_cli(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  const int code = cli::run(args, out, err);
  return {code, out.str(), err.str()};
}

}  // namespace skyleaf::test
