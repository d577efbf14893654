#pragma once
/// The suns of a weather run, merged into cells of a fixed sky grid and traced once per
/// cell (docs/weather.md): a year's hourly suns lie on about fifteen analemmas, dense
/// along declination, so many steps share a cell. The grid is the hemisphere's own
/// subdivision (sky/hemisphere.h) at the coarsest level whose cells all lie within the
/// merge angle of their centre direction, which is what a cell's suns are traced along.
/// A step's cell depends on its sun alone, not on the steps before it: a run cut into
/// parts (months over array tasks) traces the same directions as the whole run, and
/// chunking or the thread count cannot change anything. Below the finest level's radius
/// (0.5°) every sun is traced along itself.
#include "skyleaf/core/math.h"

#include <cstddef>
#include <unordered_map>
#include <vector>

namespace skyleaf {

class SunClusters {
 public:
  /// `merge_deg` in [0, 10]; 0 (or any angle below the finest cell's radius) gives
  /// every sun a cluster of its own.
  explicit SunClusters(double merge_deg);

  /// The cluster of a sun (a unit vector above the horizon); a new cluster's index is
  /// the count before it.
  std::size_t assign(const Vec3& sun);

  std::size_t size() const { return representative_.size(); }
  const Vec3& representative(std::size_t cluster) const { return representative_[cluster]; }
  double merge_deg() const { return merge_deg_; }
  /// The grid's face count (0: no grid, every sun its own) and its cells' largest
  /// angle from their centre direction.
  int grid_faces() const { return grid_faces_; }
  double cell_radius_deg() const { return cell_radius_deg_; }

 private:
  double merge_deg_;
  int grid_faces_ = 0;
  double cell_radius_deg_ = 0.0;
  std::vector<Vec3> centre_;  // of each grid face
  std::vector<Vec3> representative_;
  std::unordered_map<int, std::size_t> cluster_of_face_;
};

}  // namespace skyleaf
