#pragma once
/// Peak resident memory of this process, for run summaries and benchmarks.
#include <cstddef>

namespace skyleaf {

/// The most physical memory this process has held at once so far, in bytes (getrusage
/// ru_maxrss, which Linux counts in KiB; 0 where it is unavailable). It never decreases.
std::size_t peak_rss_bytes();

}  // namespace skyleaf
