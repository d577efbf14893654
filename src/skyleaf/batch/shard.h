#pragma once
/// `--shard K/N`: a deterministic share of a job's rows, so that N processes (Slurm
/// array tasks, machines) split one job with no coordination.
#include <cstddef>
#include <string>

namespace skyleaf {

struct Shard {
  std::size_t index = 1;  ///< K, 1-based
  std::size_t count = 1;  ///< N ≥ 1
};

/// Parses "K/N" with integers 1 ≤ K ≤ N (N at most 1e6). Throws InputError naming the
/// text and what was expected.
Shard parse_shard(const std::string& text);

/// Whether the row with 0-based index `row_index` belongs to `shard`:
/// row_index mod N == K − 1.
inline bool in_shard(const Shard& shard, std::size_t row_index) { return row_index % shard.count == shard.index - 1; }

/// "K/N".
std::string shard_name(const Shard& shard);

}  // namespace skyleaf
