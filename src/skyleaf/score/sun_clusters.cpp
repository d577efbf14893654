#include "skyleaf/score/sun_clusters.h"

#include "skyleaf/core/error.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace skyleaf {

SunClusters::SunClusters(double merge_deg)
    : merge_deg_(merge_deg),
      cos_merge_(std::cos(deg_to_rad(merge_deg))),
      // At least as wide as the merge angle; wider only keeps the band index in range.
      band_rad_(std::max(deg_to_rad(merge_deg), 1e-6)) {
  if (!(merge_deg >= 0.0 && merge_deg <= 10.0)) {
    std::ostringstream os;
    os << "--sun-merge " << merge_deg << " degrees is outside [0, 10]";
    throw InputError(os.str());
  }
}

std::size_t SunClusters::assign(const Vec3& sun) {
  const std::size_t fresh = representative_.size();
  if (merge_deg_ == 0.0) {
    representative_.push_back(sun);
    return fresh;
  }
  const long band = static_cast<long>(std::floor(safe_acos(sun.z) / band_rad_));
  std::size_t best = fresh;
  double best_cos = cos_merge_;
  for (long b = band - 1; b <= band + 1; ++b) {
    const auto it = band_.find(b);
    if (it == band_.end()) continue;
    for (std::size_t c : it->second) {
      const double cosine = glm::dot(representative_[c], sun);
      // The nearest; ties go to the older cluster, whatever order the bands are seen in.
      if (cosine < best_cos) continue;
      if (best == fresh || cosine > best_cos || c < best) {
        best_cos = cosine;
        best = c;
      }
    }
  }
  if (best != fresh) return best;
  representative_.push_back(sun);
  band_[band].push_back(fresh);
  return fresh;
}

}  // namespace skyleaf
