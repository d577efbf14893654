#pragma once
/// The skyleaf command line: a table of git-style subcommands. run() parses, calls the
/// library, writes, and maps failures to exit codes: 0 ok, 2 bad input (arguments or
/// files), 1 any other failure (I/O, resources, a bug).
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace skyleaf::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;

/// Runs the command line `argv` (argv[0] is the program name).
int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err);
/// The same for a vector of arguments without the program name (for tests).
int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// What a subcommand's setup returns: the action to run after a successful parse.
struct Command {
  std::function<void(std::ostream& out, std::ostream& err)> action;
};

}  // namespace skyleaf::cli
