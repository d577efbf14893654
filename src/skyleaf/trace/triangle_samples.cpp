#include "skyleaf/trace/triangle_samples.h"

#include "skyleaf/core/error.h"

#include <cmath>

namespace skyleaf {

bool is_valid_sample_count(int m) {
  if (m < 1 || m > 1024) return false;
  const int k = static_cast<int>(std::lround(std::sqrt(static_cast<double>(m))));
  return k * k == m;
}

void append_triangle_samples(const Vec3& a, const Vec3& b, const Vec3& c, int m, std::vector<Vec3>& out) {
  SKYLEAF_CHECK_MSG(is_valid_sample_count(m), "m = " << m);
  const int k = static_cast<int>(std::lround(std::sqrt(static_cast<double>(m))));
  const Vec3 e1 = b - a, e2 = c - a;
  const double inv = 1.0 / k;
  for (int i = 0; i < k; ++i) {
    for (int j = 0; i + j < k; ++j) {
      // The upward sub-triangle with corner (i, j), then the downward one beside it.
      out.push_back(a + ((i + 1.0 / 3.0) * inv) * e1 + ((j + 1.0 / 3.0) * inv) * e2);
      if (i + j <= k - 2) out.push_back(a + ((i + 2.0 / 3.0) * inv) * e1 + ((j + 2.0 / 3.0) * inv) * e2);
    }
  }
}

}  // namespace skyleaf
