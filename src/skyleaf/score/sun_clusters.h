#pragma once
/// The suns of a weather run, merged into clusters traced once each (docs/weather.md):
/// a year's hourly suns lie on about fifteen analemmas, dense along declination, so many
/// steps see the sun within a fraction of a degree of an earlier step's. Clusters are
/// formed greedily in step order: a sun joins the nearest cluster whose representative
/// (the first sun that made it) lies within the merge angle, or starts a new one. The
/// assignment of a step depends only on the suns before it, so chunking the run or
/// the thread count cannot change it, and every sun lies within the merge angle of the
/// direction its shadows are traced along.
#include "skyleaf/core/math.h"

#include <cstddef>
#include <unordered_map>
#include <vector>

namespace skyleaf {

class SunClusters {
 public:
  /// `merge_deg` in [0, 10]; 0 gives every sun a cluster of its own.
  explicit SunClusters(double merge_deg);

  /// The cluster of the next sun in step order (a unit vector above the horizon);
  /// a new cluster's index is the count before it.
  std::size_t assign(const Vec3& sun);

  std::size_t size() const { return representative_.size(); }
  const Vec3& representative(std::size_t cluster) const { return representative_[cluster]; }
  double merge_deg() const { return merge_deg_; }

 private:
  double merge_deg_, cos_merge_, band_rad_;
  std::vector<Vec3> representative_;
  // Clusters by band of zenith angle, each band as wide as the merge angle: a sun's
  // candidates lie in its own band and the two beside it.
  std::unordered_map<long, std::vector<std::size_t>> band_;
};

}  // namespace skyleaf
