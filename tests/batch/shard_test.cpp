// --shard K/N: the spec is checked, and the N shards partition the rows.
#include "skyleaf/batch/shard.h"

#include "skyleaf/core/error.h"

#include <gtest/gtest.h>

#include <vector>

namespace skyleaf {
namespace {

TEST(Shard, ParsesKOfN) {
  const Shard s = parse_shard("3/8");
  EXPECT_EQ(s.index, 3u);
  EXPECT_EQ(s.count, 8u);
  EXPECT_EQ(shard_name(s), "3/8");
  EXPECT_EQ(parse_shard("1/1").count, 1u);
}

TEST(Shard, RejectsBadSpecs) {
  for (const char* bad : {"", "3", "0/3", "4/3", "1/0", "-1/3", "1/-3", "a/b", "1/3/4", " 1/3", "1/3 ", "+1/3",
                          "1.5/3", "1/2000000"})
    EXPECT_THROW(parse_shard(bad), InputError) << "'" << bad << "'";
}

TEST(Shard, TheShardsPartitionTheRows) {
  for (std::size_t n : {1u, 2u, 3u, 7u}) {
    std::vector<int> owners(50, 0);
    for (std::size_t k = 1; k <= n; ++k)
      for (std::size_t i = 0; i < owners.size(); ++i) owners[i] += in_shard({k, n}, i) ? 1 : 0;
    for (std::size_t i = 0; i < owners.size(); ++i) EXPECT_EQ(owners[i], 1) << "row " << i << " of " << n << " shards";
    // Shard K takes rows K-1, K-1+N, … (0-based).
    EXPECT_TRUE(in_shard({n, n}, n - 1));
    EXPECT_TRUE(in_shard({1, n}, n));
  }
}

}  // namespace
}  // namespace skyleaf
