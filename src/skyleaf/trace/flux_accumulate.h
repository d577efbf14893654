#pragma once
/// What the fixed pass (leaf_flux.cpp) and the adaptive penumbra pass (penumbra_flux.cpp)
/// share: the empty result, the tile size, and how one (triangle side, light) pair adds
/// to a triangle's flux, so both sum the same terms in the same order.
#include "skyleaf/sky/light.h"
#include "skyleaf/trace/leaf_flux.h"

#include <tbb/task_arena.h>

#include <algorithm>
#include <mutex>

namespace skyleaf {

/// Zero flux for every triangle, with the sun's excitance and the ray offset filled in.
inline FluxResult empty_flux_result(std::size_t triangles, const std::vector<Light>& lights, double offset_m) {
  FluxResult result;
  result.triangles.assign(triangles, TriangleFlux{});
  result.ray_offset_m = offset_m;
  for (const Light& l : lights)
    if (l.kind == LightKind::kSun) result.sun_excitance_w_m2 += l.excitance;
  return result;
}

/// Receivers per tile: at most chunk_triangles, fewer when that leaves a thread under
/// 8 tiles (never fewer than 64).
inline std::size_t flux_tile_size(std::size_t receivers, int chunk_triangles) {
  const std::size_t threads = static_cast<std::size_t>(std::max(1, tbb::this_task_arena::max_concurrency()));
  return std::min(std::max<std::size_t>((receivers + 8 * threads - 1) / (8 * threads), 64),
                  static_cast<std::size_t>(std::max(1, chunk_triangles)));
}

/// Reports progress in light units (the share of the tiles done × lights), as
/// FluxProgress's contract says; tile_done() is called from worker threads.
class FluxTileProgress {
 public:
  FluxTileProgress(const FluxProgress& progress, std::size_t lights, std::size_t tiles)
      : progress_(progress), lights_(lights), tiles_(tiles) {}
  void tile_done() {
    if (!progress_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    const std::size_t done = lights_ * ++tiles_done_ / tiles_;
    if (done > reported_ && done < lights_) progress_(reported_ = done, lights_);
  }
  void finish() {
    if (progress_ && lights_ > 0) progress_(lights_, lights_);
  }

 private:
  const FluxProgress& progress_;
  std::size_t lights_, tiles_, tiles_done_ = 0, reported_ = 0;
  std::mutex mutex_;
};

/// Adds E·V·|cos|·A to the side's and the light kind's sums; `visible` is V in [0, 1].
inline void add_light_flux(TriangleFlux& f, const Light& light, double visible, double cosine, double area_m2,
                           bool back) {
  const double irradiance = light.excitance * visible * cosine;
  const double flux = irradiance * area_m2;
  (back ? f.back_w : f.front_w) += flux;
  switch (light.kind) {
    case LightKind::kSun:
      f.sun_w += flux;
      f.sun_seen_w_m2 += light.excitance * visible;
      break;
    case LightKind::kSky: f.sky_w += flux; break;
    case LightKind::kGround: f.ground_w += flux; break;
  }
}

}  // namespace skyleaf
