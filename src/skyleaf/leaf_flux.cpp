#include "skyleaf/leaf_flux.h"

#include "skyleaf/error.h"
#include "skyleaf/flux_receivers.h"
#include "skyleaf/triangle_samples.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <atomic>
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
  const ShadowRayGeometry geometry = shadow_ray_geometry(mesh, options.ray_offset_m);
  const double offset = geometry.offset_m;
  const double t_far = geometry.t_far_m;

  FluxResult result;
  result.triangles.assign(mesh.triangle_count(), TriangleFlux{});
  result.ray_offset_m = offset;
  for (const Light& l : lights)
    if (l.kind == LightKind::kSun) result.sun_excitance_w_m2 += l.excitance;

  const std::size_t n = r.triangle.size();
  const std::size_t chunk = static_cast<std::size_t>(std::max(1, options.chunk_triangles));
  std::atomic<uint64_t> rays{0}, skipped{0};
  struct Scratch {
    std::vector<Vec3> origins;
    std::vector<uint8_t> occluded;
    std::vector<uint32_t> who;
    std::vector<double> cosine;
    std::vector<uint8_t> back;
  };
  tbb::enumerable_thread_specific<Scratch> scratch;

  for (std::size_t li = 0; li < lights.size(); ++li) {
    const Light& light = lights[li];
    if (!(light.excitance > 0.0)) continue;
    const Vec3 d = light.direction;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, chunk), [&](const tbb::blocked_range<std::size_t>& range) {
      Scratch& s = scratch.local();
      s.origins.clear();
      s.who.clear();
      s.cosine.clear();
      s.back.clear();
      uint64_t local_skipped = 0;
      for (std::size_t i = range.begin(); i < range.end(); ++i) {
        const double c = glm::dot(r.normal[i], d);
        const bool back = c < 0.0;
        if (c == 0.0 || (back && options.sides == Sides::kFront)) {
          ++local_skipped;
          continue;
        }
        const Vec3 lift = (back ? -offset : offset) * r.normal[i];
        for (int k = 0; k < m; ++k) s.origins.push_back(r.samples[i * static_cast<std::size_t>(m) + static_cast<std::size_t>(k)] + lift);
        s.who.push_back(static_cast<uint32_t>(i));
        s.cosine.push_back(std::abs(c));
        s.back.push_back(back);
      }
      skipped += local_skipped;
      if (s.origins.empty()) return;
      s.occluded.resize(s.origins.size());
      visibility.occluded(s.origins.data(), s.origins.size(), d, t_far, s.occluded.data());
      rays += s.origins.size();
      for (std::size_t w = 0; w < s.who.size(); ++w) {
        int escaped = 0;
        for (int k = 0; k < m; ++k) escaped += !s.occluded[w * static_cast<std::size_t>(m) + static_cast<std::size_t>(k)];
        if (escaped == 0) continue;
        const std::size_t i = s.who[w];
        const double visible = static_cast<double>(escaped) / m;
        const double irradiance = light.excitance * visible * s.cosine[w];
        TriangleFlux& f = result.triangles[r.triangle[i]];  // one task owns triangle i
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
    });
    if (progress) progress(li + 1, lights.size());
  }
  result.rays = rays;
  result.pairs_skipped = skipped;
  return result;
}

}  // namespace skyleaf
