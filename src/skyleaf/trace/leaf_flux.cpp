#include "skyleaf/trace/leaf_flux.h"

#include "skyleaf/core/error.h"
#include "skyleaf/trace/flux_accumulate.h"
#include "skyleaf/trace/flux_receivers.h"
#include "skyleaf/trace/penumbra_flux.h"
#include "skyleaf/trace/triangle_samples.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <string>

namespace skyleaf {

FluxResult compute_flux(const Mesh& mesh, const std::vector<uint8_t>& receiver, const std::vector<Light>& lights,
                        const VisibilityQuery& visibility, const FluxOptions& options, const FluxProgress& progress) {
  if (!is_valid_sample_count(options.samples))
    throw InputError("--samples " + std::to_string(options.samples) +
                     " is not a square number in [1, 1024] (1, 4, 9, 16, 25, …): samples stratify the triangle in k² parts");
  SKYLEAF_CHECK(receiver.empty() || receiver.size() == mesh.triangle_count());
  if (options.penumbra_max > 0) return compute_penumbra_flux(mesh, receiver, lights, visibility, options, progress);
  const int m = options.samples;
  const FluxReceivers r = gather_flux_receivers(mesh, receiver, m);
  const ShadowRayGeometry geometry = shadow_ray_geometry(mesh, options.ray_offset_m, visibility);
  const double offset = geometry.offset_m;
  const double t_far = geometry.t_far_m;

  FluxResult result = empty_flux_result(mesh.triangle_count(), lights, offset);

  const std::size_t n = r.triangle.size();
  const std::size_t tile = flux_tile_size(n, options.chunk_triangles);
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
  FluxTileProgress reporter(progress, lights.size(), tiles);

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
          add_light_flux(s.sums[i - first], light, visible, s.cosine[w], r.area_m2[i], s.back[w]);
        }
      }
      // Sums from zero in light order, moved out whole: the same bits as adding in place.
      for (std::size_t i = first; i < last; ++i) result.triangles[r.triangle[i]] = s.sums[i - first];  // one tile owns i
      rays += local_rays;
      skipped += local_skipped;
      reporter.tile_done();
    }
  });
  reporter.finish();
  result.rays = rays;
  result.pairs_skipped = skipped;
  return result;
}

}  // namespace skyleaf
