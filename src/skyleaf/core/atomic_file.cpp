#include "skyleaf/core/atomic_file.h"

#include "skyleaf/core/error.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace skyleaf {
namespace {

std::string temporary_name(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  return path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
}

// Flushes the file to the disk: a full disk may only say so here (delayed allocation).
void sync_file(const std::string& path, const std::string& final_path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw IoError("cannot write '" + final_path + "': " + std::strerror(errno));
  const int synced = ::fsync(fd);
  const int error = errno;
  ::close(fd);
  if (synced != 0) throw IoError("cannot write '" + final_path + "': " + std::strerror(error));
}

}  // namespace

void write_file_atomically(const std::string& path,
                           const std::function<void(const std::string&)>& write) {
  const std::string tmp = temporary_name(path);
  try {
    write(tmp);
    sync_file(tmp, path);
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
      throw IoError("cannot write '" + path + "': " + std::strerror(errno));
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
}

void write_text_atomically(const std::string& path, const std::string& contents) {
  write_file_atomically(path, [&](const std::string& tmp) {
    // POSIX calls rather than a stream, so that the reason (ENOSPC, EFBIG, EIO) of a
    // short write or a failed close reaches the message.
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throw IoError("cannot write '" + path + "': cannot create '" + tmp + "': " + std::strerror(errno));
    const char* p = contents.data();
    std::size_t left = contents.size();
    while (left > 0) {
      const ssize_t n = ::write(fd, p, left);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        const int error = n < 0 ? errno : EIO;
        ::close(fd);
        throw IoError("cannot write '" + path + "': " + std::strerror(error) + " after " +
                      std::to_string(contents.size() - left) + " of " + std::to_string(contents.size()) + " bytes");
      }
      p += n;
      left -= static_cast<std::size_t>(n);
    }
    if (::close(fd) != 0) throw IoError("cannot write '" + path + "': " + std::strerror(errno));
  });
}

void make_directories(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw IoError("cannot create directory '" + dir + "': " + ec.message());
}

void check_output_directory(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path probe = fs::absolute(dir.empty() ? "." : dir, ec);
  if (ec) throw IoError("cannot use output directory '" + dir + "': " + ec.message());
  // exists() is false for "file/sub" (ENOTDIR) as for a missing path: climb until
  // something is there.
  while (!fs::exists(probe, ec) && probe.has_relative_path()) probe = probe.parent_path();
  if (!fs::is_directory(probe, ec))
    throw IoError("cannot use output directory '" + dir + "': '" + probe.string() + "' is not a directory");
  if (::access(probe.c_str(), W_OK | X_OK) != 0)
    throw IoError("cannot use output directory '" + dir + "': '" + probe.string() + "' is not writable: " +
                  std::strerror(errno));
}

}  // namespace skyleaf
