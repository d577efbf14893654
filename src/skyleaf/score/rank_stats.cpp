#include "skyleaf/score/rank_stats.h"

#include "skyleaf/core/error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace skyleaf {

std::vector<double> average_ranks(const std::vector<double>& values) {
  const std::size_t n = values.size();
  for (double v : values) SKYLEAF_CHECK_MSG(std::isfinite(v), "a rank of a non-finite value " << v);
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return values[i] > values[j]; });
  std::vector<double> ranks(n);
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i + 1;
    while (j < n && values[order[j]] == values[order[i]]) ++j;
    // Positions i … j−1 (0-based) are the 1-based ranks i+1 … j; they share the mean.
    const double mean = 0.5 * (static_cast<double>(i + 1) + static_cast<double>(j));
    for (std::size_t k = i; k < j; ++k) ranks[order[k]] = mean;
    i = j;
  }
  return ranks;
}

double pearson(const std::vector<double>& a, const std::vector<double>& b) {
  SKYLEAF_CHECK(a.size() == b.size());
  const std::size_t n = a.size();
  if (n < 2) return std::numeric_limits<double>::quiet_NaN();
  double ma = 0.0, mb = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    ma += a[i];
    mb += b[i];
  }
  ma /= static_cast<double>(n);
  mb /= static_cast<double>(n);
  // Centred sums (two passes) rather than Σab − n·ma·mb, which cancels badly for ranks
  // of thousands of leaves.
  double sab = 0.0, saa = 0.0, sbb = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  if (!(saa > 0.0) || !(sbb > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  return std::clamp(sab / std::sqrt(saa * sbb), -1.0, 1.0);
}

double spearman(const std::vector<double>& a, const std::vector<double>& b) {
  SKYLEAF_CHECK(a.size() == b.size());
  return pearson(average_ranks(a), average_ranks(b));
}

double percentile(std::vector<double> values, double p) {
  SKYLEAF_CHECK_MSG(p >= 0.0 && p <= 1.0, "percentile p = " << p);
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const double h = static_cast<double>(values.size() - 1) * p;
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= values.size()) return values.back();
  return values[lo] + (h - static_cast<double>(lo)) * (values[lo + 1] - values[lo]);
}

std::size_t top_count(std::size_t n, double share) {
  if (n == 0) return 0;
  // The small allowance keeps 0.1·30 = 3.0000000000000004 from becoming 4.
  const double k = std::ceil(share * static_cast<double>(n) - 1e-9);
  return std::clamp<std::size_t>(static_cast<std::size_t>(std::max(k, 1.0)), 1, n);
}

std::vector<std::size_t> top_k(const std::vector<double>& values, std::size_t k) {
  k = std::min(k, values.size());
  std::vector<std::size_t> order(values.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return values[i] > values[j]; });
  order.resize(k);
  return order;
}

double top_k_overlap(const std::vector<double>& a, const std::vector<double>& b, std::size_t k) {
  SKYLEAF_CHECK(a.size() == b.size());
  k = std::min(k, a.size());
  if (k == 0) return std::numeric_limits<double>::quiet_NaN();
  std::vector<std::size_t> ta = top_k(a, k), tb = top_k(b, k);
  std::sort(ta.begin(), ta.end());
  std::sort(tb.begin(), tb.end());
  std::vector<std::size_t> common;
  std::set_intersection(ta.begin(), ta.end(), tb.begin(), tb.end(), std::back_inserter(common));
  return static_cast<double>(common.size()) / static_cast<double>(k);
}

double share_moved(const std::vector<double>& ranks_a, const std::vector<double>& ranks_b, double threshold) {
  SKYLEAF_CHECK(ranks_a.size() == ranks_b.size());
  if (ranks_a.empty()) return 0.0;
  std::size_t moved = 0;
  for (std::size_t i = 0; i < ranks_a.size(); ++i) moved += std::abs(ranks_a[i] - ranks_b[i]) > threshold;
  return static_cast<double>(moved) / static_cast<double>(ranks_a.size());
}

}  // namespace skyleaf
