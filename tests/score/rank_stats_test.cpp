// Rank statistics on cases small enough to work out by hand (the working is in the
// comments), ties included.
#include "skyleaf/score/rank_stats.h"

#include <gtest/gtest.h>

#include <cmath>

namespace skyleaf {
namespace {

TEST(RankStats, AverageRanksAreDescendingAndShareTies) {
  EXPECT_EQ(average_ranks({5, 7, 7, 1}), (std::vector<double>{3, 1.5, 1.5, 4}));
  EXPECT_EQ(average_ranks({2, 2, 2}), (std::vector<double>{2, 2, 2}));
  // Three-way tie for ranks 2, 3, 4 → 3 each.
  EXPECT_EQ(average_ranks({9, 4, 4, 4, 0}), (std::vector<double>{1, 3, 3, 3, 5}));
  EXPECT_TRUE(average_ranks({}).empty());
}

TEST(RankStats, SpearmanWithTiesIsPearsonOfAverageRanks) {
  // a = 1…5 → ranks 5 4 3 2 1; b = {1, 2, 2, 4, 5} → ranks 5 3.5 3.5 2 1.
  // Deviations from the mean rank 3: (2 1 0 −1 −2) and (2 .5 .5 −1 −2):
  // Σab = 9.5, Σa² = 10, Σb² = 9.5, so ρ = 9.5/√95 = √0.95 = 0.97468.
  // (The no-ties shortcut 1 − 6Σd²/(n(n²−1)) would give 1 − 6·0.5/120 = 0.975.)
  const double rho = spearman({1, 2, 3, 4, 5}, {1, 2, 2, 4, 5});
  EXPECT_NEAR(rho, std::sqrt(0.95), 1e-15);
  EXPECT_GT(std::abs(rho - 0.975), 1e-4);
  EXPECT_NEAR(spearman({1, 2, 3}, {30, 20, 10}), -1.0, 1e-15);
  EXPECT_NEAR(spearman({1, 2, 3, 4}, {1, 4, 9, 16}), 1.0, 1e-15) << "monotone, not linear: still 1";
  // Undefined: a constant side or fewer than two values.
  EXPECT_TRUE(std::isnan(spearman({1, 2, 3}, {5, 5, 5})));
  EXPECT_TRUE(std::isnan(spearman({1}, {2})));
  EXPECT_TRUE(std::isnan(spearman({}, {})));
}

TEST(RankStats, PercentilesInterpolateBetweenOrderStatistics) {
  // Sorted {1 2 3 4}: p = 0.5 → h = 1.5 → 2.5; p = 0.95 → h = 2.85 → 3 + 0.85·1 = 3.85.
  EXPECT_DOUBLE_EQ(percentile({4, 1, 3, 2}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(percentile({4, 1, 3, 2}, 0.95), 3.85);
  EXPECT_DOUBLE_EQ(percentile({4, 1, 3, 2}, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(percentile({4, 1, 3, 2}, 1.0), 4.0);
  // Odd count: the median is the middle value; 10…110: p95 → h = 9.5 → 100 + 0.5·10 = 105.
  EXPECT_DOUBLE_EQ(percentile({3, 1, 2}, 0.5), 2.0);
  EXPECT_DOUBLE_EQ(percentile({10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110}, 0.95), 105.0);
  EXPECT_DOUBLE_EQ(percentile({7}, 0.95), 7.0);
  EXPECT_TRUE(std::isnan(percentile({}, 0.5)));
}

TEST(RankStats, TopCountIsTheCeilingOfTheShare) {
  EXPECT_EQ(top_count(25, 0.10), 3u);   // 2.5 → 3
  EXPECT_EQ(top_count(30, 0.10), 3u);   // 3.0000000000000004 is still 3
  EXPECT_EQ(top_count(31, 0.10), 4u);   // 3.1 → 4
  EXPECT_EQ(top_count(9, 0.10), 1u);    // 0.9 → 1
  EXPECT_EQ(top_count(1, 0.10), 1u);
  EXPECT_EQ(top_count(0, 0.10), 0u);
  EXPECT_EQ(top_count(5, 1.0), 5u);
}

TEST(RankStats, TopKBreaksTiesByIndexAndOverlapCountsCommonLeaves) {
  EXPECT_EQ(top_k({1, 5, 5, 3}, 2), (std::vector<std::size_t>{1, 2}));
  EXPECT_EQ(top_k({1, 5, 5, 3}, 1), (std::vector<std::size_t>{1}));
  EXPECT_EQ(top_k({1, 5}, 9), (std::vector<std::size_t>{1, 0}));
  // 20 leaves, top 10 % = 2. Reference 20, 19, …, 1: top {0, 1}. The baseline swaps
  // leaves 1 and 2: top {0, 2}; one in common of 2.
  std::vector<double> a, b;
  for (int i = 0; i < 20; ++i) a.push_back(20 - i);
  b = a;
  std::swap(b[1], b[2]);
  EXPECT_DOUBLE_EQ(top_k_overlap(a, b, top_count(20, 0.10)), 0.5);
  EXPECT_DOUBLE_EQ(top_k_overlap(a, a, 2), 1.0);
  // Reversed: the top two become the bottom two.
  std::vector<double> r(a.rbegin(), a.rend());
  EXPECT_DOUBLE_EQ(top_k_overlap(a, r, 2), 0.0);
  // Ties at the boundary: b = {5, 3, 3, 3}, k = 2 → {0, 1} by index; a's top two {0, 2}.
  EXPECT_DOUBLE_EQ(top_k_overlap({9, 1, 8, 0}, {5, 3, 3, 3}, 2), 0.5);
  EXPECT_TRUE(std::isnan(top_k_overlap({}, {}, 1)));
}

TEST(RankStats, ShareMovedCountsStrictlyLargerChanges) {
  const std::vector<double> a = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  // Swaps of neighbours move by exactly 1: not more than a threshold of 1.
  EXPECT_DOUBLE_EQ(share_moved(a, {2, 1, 3, 4, 5, 6, 7, 8, 10, 9}, 1.0), 0.0);
  // Leaves 0 and 2 swap ranks 1 and 3: two of ten move by 2.
  EXPECT_DOUBLE_EQ(share_moved(a, {3, 2, 1, 4, 5, 6, 7, 8, 9, 10}, 1.0), 0.2);
  EXPECT_DOUBLE_EQ(share_moved({}, {}, 1.0), 0.0);
}

}  // namespace
}  // namespace skyleaf
