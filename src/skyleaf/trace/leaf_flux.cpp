#include "skyleaf/trace/leaf_flux.h"

#include "skyleaf/core/error.h"
#include "skyleaf/trace/flux_receivers.h"
#include "skyleaf/trace/triangle_samples.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <string>

namespace skyleaf {

FluxResult compute_flux(const Mesh& mesh, const std::vector<uint8_t>& receiver, const std::vector<Light>& lights,
                        const VisibilityQuery& visibility, const FluxOptions& options, const FluxProgress& progress) {
  if (!is_valid_sample_count(options.samples))
    throw InputError("--samples " + std::to_string(options.samples) +
                     " is not a square number in [1, 1024] (1, 4, 9, 16, 25, …): samples stratify the triangle in k² parts");
  SKYLEAF_CHECK(receiver.empty() || receiver.size() == mesh.triangle_count());
  const int m = options.samples;
  const FluxReceivers r = gather_flux_receivers(mesh, receiver, m);
  const ShadowRayGeometry geometry = shadow_ray_geometry(mesh, options.ray_offset_m, visibility);
  const double offset = geometry.offset_m;
  const double t_far = geometry.t_far_m;

  FluxResult result;
  result.triangles.assign(mesh.triangle_count(), TriangleFlux{});
  result.ray_offset_m = offset;
  for (const Light& l : lights)
    if (l.kind == LightKind::kSun) result.sun_excitance_w_m2 += l.excitance;

  const std::size_t n = r.triangle.size();
  // At most chunk_triangles per tile, fewer when that leaves a thread under 8 tiles.
  const std::size_t threads = static_cast<std::size_t>(std::max(1, tbb::this_task_arena::max_concurrency()));
  const std::size_t tile = std::min(std::max<std::size_t>((n + 8 * threads - 1) / (8 * threads), 64),
                                    static_cast<std::size_t>(std::max(1, options.chunk_triangles)));
  const std::size_t tiles = (n + tile - 1) / tile;
  std::atomic<uint64_t> rays{0}, skipped{0};
  struct Scratch {
    std::vector<Vec3> origins;
    std::vector<uint8_t> occluded;
    std::vector<uint32_t> who;
    std::vector<double> cosine;
    std::vector<uint8_t> back;
    std::vector<TriangleFlux> sums;  // the tile's receivers, in tile order
  };
  tbb::enumerable_thread_specific<Scratch> scratch;
  std::mutex progress_mutex;
  std::size_t tiles_done = 0, lights_reported = 0;

  // Tile-major: each task takes a tile of Morton-adjacent receivers through every light,
  // so the BVH nodes around the tile stay in cache from one light to the next (light-
  // major order streams the whole BVH through the cache once per light). A triangle
  // belongs to one tile and sees the lights in their input order, so its sums are the
  // same, term by term, whatever the tile size or thread count.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, tiles, 1), [&](const tbb::blocked_range<std::size_t>& tr) {
    Scratch& s = scratch.local();
    for (std::size_t ti = tr.begin(); ti < tr.end(); ++ti) {
      const std::size_t first = ti * tile, last = std::min(n, first + tile);
      uint64_t local_rays = 0, local_skipped = 0;
      s.sums.assign(last - first, TriangleFlux{});
      for (const Light& light : lights) {
        if (!(light.excitance > 0.0)) continue;
        const Vec3 d = light.direction;
        s.origins.clear();
        s.who.clear();
        s.cosine.clear();
        s.back.clear();
        for (std::size_t i = first; i < last; ++i) {
          const double c = glm::dot(r.normal[i], d);
          const bool back = c < 0.0;
          if (c == 0.0 || (back && options.sides == Sides::kFront)) {
            ++local_skipped;
            continue;
          }
          const Vec3 lift = (back ? -offset : offset) * r.normal[i];
          const Vec3* sample = &r.samples[i * static_cast<std::size_t>(m)];
          for (int k = 0; k < m; ++k) s.origins.push_back(sample[k] + lift);
          s.who.push_back(static_cast<uint32_t>(i));
          s.cosine.push_back(std::abs(c));
          s.back.push_back(back);
        }
        if (s.origins.empty()) continue;
        s.occluded.resize(s.origins.size());
        visibility.occluded(s.origins.data(), s.origins.size(), d, t_far, s.occluded.data());
        local_rays += s.origins.size();
        for (std::size_t w = 0; w < s.who.size(); ++w) {
          int escaped = 0;
          for (int k = 0; k < m; ++k) escaped += !s.occluded[w * static_cast<std::size_t>(m) + static_cast<std::size_t>(k)];
          if (escaped == 0) continue;
          const std::size_t i = s.who[w];
          const double visible = static_cast<double>(escaped) / m;
          const double irradiance = light.excitance * visible * s.cosine[w];
          TriangleFlux& f = s.sums[i - first];
          const double flux = irradiance * r.area_m2[i];
          (s.back[w] ? f.back_w : f.front_w) += flux;
          switch (light.kind) {
            case LightKind::kSun:
              f.sun_w += flux;
              f.sun_seen_w_m2 += light.excitance * visible;
              break;
            case LightKind::kSky: f.sky_w += flux; break;
            case LightKind::kGround: f.ground_w += flux; break;
          }
        }
      }
      // Sums from zero in light order, moved out whole: the same bits as adding in place.
      for (std::size_t i = first; i < last; ++i) result.triangles[r.triangle[i]] = s.sums[i - first];  // one tile owns i
      rays += local_rays;
      skipped += local_skipped;
      if (progress) {
        // In light units, as the contract says: the share of the work done × lights.
        std::lock_guard<std::mutex> lock(progress_mutex);
        const std::size_t done = lights.size() * ++tiles_done / tiles;
        if (done > lights_reported && done < lights.size()) progress(lights_reported = done, lights.size());
      }
    }
  });
  if (progress && !lights.empty()) progress(lights.size(), lights.size());
  result.rays = rays;
  result.pairs_skipped = skipped;
  return result;
}

}  // namespace skyleaf
