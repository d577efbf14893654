#include "skyleaf/trace/penumbra_flux.h"

#include "skyleaf/core/error.h"
#include "skyleaf/trace/flux_accumulate.h"
#include "skyleaf/trace/flux_receivers.h"
#include "skyleaf/trace/triangle_samples.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <string>

namespace skyleaf {

namespace {

constexpr int kStart = 4;  // the 2×2 stratification

struct Pair {
  uint32_t receiver;  // index into FluxReceivers
  uint32_t first_ray, rays;
  double cosine;
  bool back;
};

}  // namespace

bool is_valid_penumbra_max(int max_samples) { return max_samples >= kStart && is_valid_sample_count(max_samples); }

FluxResult compute_penumbra_flux(const Mesh& mesh, const std::vector<uint8_t>& receiver, const std::vector<Light>& lights,
                                 const VisibilityQuery& visibility, const FluxOptions& options,
                                 const FluxProgress& progress) {
  const int max_samples = options.penumbra_max;
  if (!is_valid_penumbra_max(max_samples))
    throw InputError("--penumbra " + std::to_string(max_samples) +
                     " is not a square number in [4, 1024] (4, 9, 16, 25, …): the most points a shadow edge gets");
  const std::vector<uint8_t>& centroid_only = options.penumbra_centroid;
  const std::vector<uint8_t>& thinning = options.sky_thinning_log4;
  for (const auto* flags : {&centroid_only, &thinning})
    if (!flags->empty() && flags->size() != mesh.triangle_count())
      throw InputError(std::string(flags == &thinning ? "sky_thinning_log4" : "penumbra_centroid") + " has " +
                       std::to_string(flags->size()) + " flags for " + std::to_string(mesh.triangle_count()) +
                       " triangles");
  for (uint8_t v : thinning)
    if (v > 8) throw InputError("sky thinning 4^" + std::to_string(v) + " is above 4^8 = 65536 faces");
  SKYLEAF_CHECK(receiver.empty() || receiver.size() == mesh.triangle_count());
  const FluxReceivers r = gather_flux_receivers(mesh, receiver, kStart);
  const ShadowRayGeometry geometry = shadow_ray_geometry(mesh, options.ray_offset_m, visibility);
  const double offset = geometry.offset_m;
  const double t_far = geometry.t_far_m;

  FluxResult result = empty_flux_result(mesh.triangle_count(), lights, offset);

  const std::size_t n = r.triangle.size();
  std::vector<Vec3> centroid(n);
  std::vector<uint8_t> single(n, 0);
  // Sky thinning: the stride s and the triangle's rank among its leaf's receivers, in
  // the global Morton order (so independent of tiles and threads).
  std::vector<uint32_t> stride(n, 1), rank(n, 0);
  if (!thinning.empty()) {
    std::vector<uint32_t> seen(mesh.leaves.size(), 0);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t t = r.triangle[i];
      stride[i] = 1u << (2 * thinning[t]);
      rank[i] = seen[mesh.triangle_leaf[t]]++;
    }
  }
  std::vector<Vec3> c;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t t = r.triangle[i];
    c.clear();
    append_triangle_samples(mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2), 1, c);  // as m = 1
    centroid[i] = c[0];
    single[i] = !centroid_only.empty() && centroid_only[t];
  }
  const std::size_t tile = flux_tile_size(n, options.chunk_triangles);
  const std::size_t tiles = (n + tile - 1) / tile;
  std::atomic<uint64_t> rays{0}, skipped{0}, refined{0};
  struct Scratch {
    std::vector<Vec3> origins;
    std::vector<uint8_t> occluded;
    std::vector<Pair> pairs;
    std::vector<uint32_t> again;  // indices into pairs
    std::vector<double> visible;  // V per pair
    std::vector<Vec3> points;
    std::vector<TriangleFlux> sums;
  };
  tbb::enumerable_thread_specific<Scratch> scratch;
  FluxTileProgress reporter(progress, lights.size(), tiles);

  auto trace = [&](Scratch& s, const Vec3& d) {
    s.occluded.resize(s.origins.size());
    if (!s.origins.empty()) visibility.occluded(s.origins.data(), s.origins.size(), d, t_far, s.occluded.data());
    return static_cast<uint64_t>(s.origins.size());
  };
  auto escaped = [](const Scratch& s, const Pair& p) {
    int e = 0;
    for (uint32_t k = 0; k < p.rays; ++k) e += !s.occluded[p.first_ray + k];
    return e;
  };

  // Tile-major as compute_flux (leaf_flux.cpp): a tile of Morton-adjacent receivers
  // through every light; per light one batch of start rays, then one of the refined pairs.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, tiles, 1), [&](const tbb::blocked_range<std::size_t>& tr) {
    Scratch& s = scratch.local();
    for (std::size_t ti = tr.begin(); ti < tr.end(); ++ti) {
      const std::size_t first = ti * tile, last = std::min(n, first + tile);
      uint64_t local_rays = 0, local_skipped = 0, local_refined = 0;
      s.sums.assign(last - first, TriangleFlux{});
      for (const Light& light : lights) {
        if (!(light.excitance > 0.0)) continue;
        const Vec3 d = light.direction;
        s.origins.clear();
        s.pairs.clear();
        const bool sky_light = light.kind == LightKind::kSky;
        const uint32_t id = static_cast<uint32_t>(light.id);
        for (std::size_t i = first; i < last; ++i) {
          if (sky_light && stride[i] > 1 && (rank[i] + id) % stride[i] != 0) continue;  // another triangle's face
          const double c = glm::dot(r.normal[i], d);
          const bool back = c < 0.0;
          if (c == 0.0 || (back && options.sides == Sides::kFront)) {
            ++local_skipped;
            continue;
          }
          const Vec3 lift = (back ? -offset : offset) * r.normal[i];
          const uint32_t count = single[i] ? 1 : kStart;
          s.pairs.push_back({static_cast<uint32_t>(i), static_cast<uint32_t>(s.origins.size()), count, std::abs(c), back});
          if (single[i]) s.origins.push_back(centroid[i] + lift);
          else
            for (int k = 0; k < kStart; ++k) s.origins.push_back(r.samples[i * kStart + k] + lift);
        }
        if (s.pairs.empty()) continue;
        local_rays += trace(s, d);
        // Agreeing pairs are final; the others are traced again at M points.
        s.visible.resize(s.pairs.size());
        s.again.clear();
        for (std::size_t w = 0; w < s.pairs.size(); ++w) {
          const Pair& p = s.pairs[w];
          const int e = escaped(s, p);
          s.visible[w] = static_cast<double>(e) / p.rays;
          if (e > 0 && e < static_cast<int>(p.rays) && max_samples > kStart) s.again.push_back(static_cast<uint32_t>(w));
        }
        if (!s.again.empty()) {
          s.origins.clear();
          for (uint32_t w : s.again) {
            Pair& p = s.pairs[w];
            const std::size_t t = r.triangle[p.receiver];
            const Vec3 lift = (p.back ? -offset : offset) * r.normal[p.receiver];
            p.first_ray = static_cast<uint32_t>(s.origins.size());
            p.rays = static_cast<uint32_t>(max_samples);
            s.points.clear();
            append_triangle_samples(mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2), max_samples, s.points);
            for (const Vec3& x : s.points) s.origins.push_back(x + lift);
          }
          local_rays += trace(s, d);
          local_refined += s.again.size();
          for (uint32_t w : s.again) s.visible[w] = static_cast<double>(escaped(s, s.pairs[w])) / max_samples;
        }
        for (std::size_t w = 0; w < s.pairs.size(); ++w) {
          if (!(s.visible[w] > 0.0)) continue;
          const Pair& p = s.pairs[w];
          const double weight = sky_light ? static_cast<double>(stride[p.receiver]) : 1.0;  // stands for s faces
          add_light_flux(s.sums[p.receiver - first], light, weight * s.visible[w], p.cosine, r.area_m2[p.receiver], p.back);
        }
      }
      for (std::size_t i = first; i < last; ++i) result.triangles[r.triangle[i]] = s.sums[i - first];  // one tile owns i
      rays += local_rays;
      skipped += local_skipped;
      refined += local_refined;
      reporter.tile_done();
    }
  });
  reporter.finish();
  result.rays = rays;
  result.pairs_skipped = skipped;
  result.pairs_refined = refined;
  return result;
}

}  // namespace skyleaf
