#pragma once
/// Errors of the skyleaf library. The library never prints or exits; the CLI maps
/// InputError to exit code 2 and every other exception to exit code 1.
#include <sstream>
#include <stdexcept>
#include <string>

namespace skyleaf {

/// Bad input: an argument or a file that does not say what it should. The message
/// names what failed, the value and, where there is one, the file and line.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A failure that is not the user's input: I/O, resources.
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace detail {
[[noreturn]] void check_failed(const char* file, int line, const char* condition,
                               const std::string& message);
}  // namespace detail

}  // namespace skyleaf

/// Always-on invariant check (a bug if it fires): throws std::logic_error with file:line.
#define SKYLEAF_CHECK(cond)                                                     \
  do {                                                                          \
    if (!(cond)) ::skyleaf::detail::check_failed(__FILE__, __LINE__, #cond, ""); \
  } while (0)

#define SKYLEAF_CHECK_MSG(cond, msg)                                      \
  do {                                                                    \
    if (!(cond)) {                                                        \
      std::ostringstream skyleaf_check_os_;                               \
      skyleaf_check_os_ << msg;                                           \
      ::skyleaf::detail::check_failed(__FILE__, __LINE__, #cond,          \
                                      skyleaf_check_os_.str());           \
    }                                                                     \
  } while (0)
