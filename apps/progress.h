#pragma once
// Progress of a long run on stderr, shared by the commands that trace rays.
#include <chrono>
#include <ostream>
#include <string>

namespace skyleaf::cli {

// Progress on stderr at most every two seconds, for runs long enough to need it.
class Progress {
 public:
  Progress(std::ostream& err, bool quiet, std::string what) : err_(err), quiet_(quiet), what_(std::move(what)) {}
  void operator()(std::size_t done, std::size_t total) {
    if (quiet_) return;
    const auto now = std::chrono::steady_clock::now();
    if (done < total && now - last_ < std::chrono::seconds(2)) return;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    if (elapsed < 2.0 && done < total) return;
    last_ = now;
    err_ << "  " << what_ << ": lights " << done << "/" << total << ", " << static_cast<int>(elapsed) << " s";
    if (done < total && done > 0) err_ << ", about " << static_cast<int>(elapsed * static_cast<double>(total - done) / static_cast<double>(done)) << " s left";
    err_ << "\n";
  }

 private:
  std::ostream& err_;
  bool quiet_;
  std::string what_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_ = start_;
};

}  // namespace skyleaf::cli
