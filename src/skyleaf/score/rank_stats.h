#pragma once
/// Rank and order statistics for comparing two scorings of the same leaves: average
/// ranks, Spearman's rank correlation with ties, percentiles, top-k overlap.
/// Plain functions on vectors, with every convention stated, so that a table made
/// elsewhere (numpy, R) can be checked against them.
#include <cstddef>
#include <vector>

namespace skyleaf {

/// 1-based ranks, rank 1 for the largest value (descending: "the best-lit leaf is
/// rank 1"). Tied values share the average of the ranks they span (the "fractional"
/// ranking, R's rank(ties = "average") of −x), e.g. {5, 7, 7, 1} → {3, 1.5, 1.5, 4}.
/// Values must be finite (a bug otherwise).
std::vector<double> average_ranks(const std::vector<double>& values);

/// Pearson's correlation of a and b (equal lengths, a bug otherwise). NaN when fewer
/// than two values or when either has zero variance: undefined, not 0 or 1.
double pearson(const std::vector<double>& a, const std::vector<double>& b);

/// Spearman's ρ: the Pearson correlation of the average ranks (which, with ties, is
/// not the 1 − 6Σd²/(n(n²−1)) shortcut). NaN as for pearson.
double spearman(const std::vector<double>& a, const std::vector<double>& b);

/// The p-quantile, p in [0, 1], by linear interpolation between order statistics
/// (Hyndman & Fan type 7, numpy's and R's default): with x sorted ascending,
/// h = (n − 1)p, Q = x[⌊h⌋] + (h − ⌊h⌋)(x[⌊h⌋ + 1] − x[⌊h⌋]). p = 0.5 is the median
/// (the mean of the middle two for even n). NaN for an empty vector.
double percentile(std::vector<double> values, double p);

/// How many leaves make "the top share": ⌈share·n⌉, at least 1 when n > 0, at most n.
/// (0.10 of 25 leaves is 3, of 9 leaves 1.)
std::size_t top_count(std::size_t n, double share);

/// Indices of the k largest values, largest first; equal values in index order (the
/// tie rule that makes the set well defined). k is clamped to the size.
std::vector<std::size_t> top_k(const std::vector<double>& values, std::size_t k);

/// |top_k(a) ∩ top_k(b)| / k, in [0, 1]; NaN for k = 0. a and b have equal lengths.
double top_k_overlap(const std::vector<double>& a, const std::vector<double>& b, std::size_t k);

/// Share of positions whose ranks differ by strictly more than `threshold`
/// (|ra_i − rb_i| > threshold), in [0, 1]; 0 for empty input.
double share_moved(const std::vector<double>& ranks_a, const std::vector<double>& ranks_b, double threshold);

}  // namespace skyleaf
