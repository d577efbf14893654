#include "skyleaf/core/morton_order.h"

#include "skyleaf/core/error.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <cmath>
#include <limits>
#include <utility>

namespace skyleaf {
namespace {

constexpr int kBitsPerAxis = 21;
constexpr uint32_t kAxisMax = (1u << kBitsPerAxis) - 1u;

/// Spreads the low 21 bits of x so that bit i moves to bit 3i.
uint64_t spread_bits(uint64_t x) {
  x &= 0x1fffffull;
  x = (x | (x << 32)) & 0x1f00000000ffffull;
  x = (x | (x << 16)) & 0x1f0000ff0000ffull;
  x = (x | (x << 8)) & 0x100f00f00f00f00full;
  x = (x | (x << 4)) & 0x10c30c30c30c30c3ull;
  x = (x | (x << 2)) & 0x1249249249249249ull;
  return x;
}

uint32_t quantise(double value, double lo, double hi) {
  if (!std::isfinite(value)) return kAxisMax;
  const double extent = hi - lo;
  if (!(extent > 0.0)) return 0;
  const double scaled = (value - lo) / extent * static_cast<double>(kAxisMax);
  if (!(scaled > 0.0)) return 0;
  if (scaled >= static_cast<double>(kAxisMax)) return kAxisMax;
  return static_cast<uint32_t>(scaled);
}

}  // namespace

uint64_t morton_code(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  return spread_bits(quantise(p.x, lo.x, hi.x)) | (spread_bits(quantise(p.y, lo.y, hi.y)) << 1) |
         (spread_bits(quantise(p.z, lo.z, hi.z)) << 2);
}

std::vector<uint32_t> morton_order(const std::vector<Vec3>& points) {
  SKYLEAF_CHECK_MSG(points.size() < std::numeric_limits<uint32_t>::max(),
                    points.size() << " points do not fit 32-bit indices");
  const std::size_t n = points.size();
  // Bounds over the finite points only, so one stray NaN does not flatten the curve.
  Vec3 lo{std::numeric_limits<double>::infinity()};
  Vec3 hi{-std::numeric_limits<double>::infinity()};
  for (const Vec3& p : points) {
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  }

  // (code, index) pairs: sorting them orders by code and breaks ties by input index.
  std::vector<std::pair<uint64_t, uint32_t>> keyed(n);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      keyed[i] = {morton_code(points[i], lo, hi), static_cast<uint32_t>(i)};
    }
  });
  tbb::parallel_sort(keyed.begin(), keyed.end());

  std::vector<uint32_t> order(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = keyed[k].second;
  return order;
}

}  // namespace skyleaf
