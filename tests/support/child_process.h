#pragma once
// Runs code or the skyleaf binary in a forked child under a file-size limit
// (RLIMIT_FSIZE, with SIGXFSZ ignored so a write past it fails with EFBIG as on a full
// disk instead of killing the process). Root ignores permissions, so this is how the
// tests make writes fail.
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace skyleaf::test {

inline void limit_file_size(rlim_t bytes) {
  ::signal(SIGXFSZ, SIG_IGN);
  const rlimit rl{bytes, bytes};
  if (::setrlimit(RLIMIT_FSIZE, &rl) != 0) ::_exit(120);
}

/// Exit status of `body` run in a child with files limited to `bytes` (-1: it died of a
/// signal). `body` returns the child's exit code.
inline int run_in_child_with_file_limit(rlim_t bytes, const std::function<int()>& body) {
  const pid_t child = ::fork();
  if (child < 0) return -2;
  if (child == 0) {
    limit_file_size(bytes);
    ::_exit(body());
  }
  int status = 0;
  if (::waitpid(child, &status, 0) != child) return -2;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

struct BinaryResult {
  int code;         ///< exit code; -1 when killed by a signal
  std::string err;  ///< what it wrote to stderr
};

/// Runs the skyleaf binary (SKYLEAF_BINARY) with `args`, files limited to `bytes`;
/// stderr goes to `err_path` (small, so it fits the limit) and is returned.
inline BinaryResult run_binary_with_file_limit(const std::vector<std::string>& args, rlim_t bytes,
                                               const std::string& err_path) {
  const pid_t child = ::fork();
  if (child < 0) return {-2, "fork failed"};
  if (child == 0) {
    const int err = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int null = ::open("/dev/null", O_WRONLY);
    if (err < 0 || null < 0) ::_exit(121);
    ::dup2(null, 1);
    ::dup2(err, 2);
    limit_file_size(bytes);
    std::vector<char*> argv;
    std::string binary = SKYLEAF_BINARY;
    argv.push_back(binary.data());
    std::vector<std::string> copy = args;
    for (std::string& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(binary.c_str(), argv.data());
    ::_exit(122);
  }
  int status = 0;
  if (::waitpid(child, &status, 0) != child) return {-2, "waitpid failed"};
  BinaryResult r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, ""};
  if (FILE* f = std::fopen(err_path.c_str(), "rb")) {
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) r.err.append(buf, n);
    std::fclose(f);
  }
  return r;
}

}  // namespace skyleaf::test
