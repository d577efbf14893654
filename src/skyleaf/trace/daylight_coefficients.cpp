#include "skyleaf/trace/daylight_coefficients.h"

#include "skyleaf/core/error.h"
#include "skyleaf/trace/flux_receivers.h"
#include "skyleaf/trace/triangle_samples.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <string>

namespace skyleaf {

DaylightCoefficients daylight_coefficients(const Mesh& mesh, const std::vector<uint8_t>& receiver,
                                           const std::vector<Vec3>& directions, const VisibilityQuery& visibility,
                                           const FluxOptions& options) {
  if (!is_valid_sample_count(options.samples))
    throw InputError("--samples " + std::to_string(options.samples) + " is not a square number in [1, 1024]");
  SKYLEAF_CHECK(receiver.empty() || receiver.size() == mesh.triangle_count());
  const int m = options.samples;
  const FluxReceivers r = gather_flux_receivers(mesh, receiver, m);
  const ShadowRayGeometry geometry = shadow_ray_geometry(mesh, options.ray_offset_m, visibility);
  DaylightCoefficients c;
  c.leaves = mesh.leaves.size();
  c.directions = directions.size();
  c.front.assign(c.leaves * c.directions, Vec3{0.0});
  c.back.assign(c.leaves * c.directions, Vec3{0.0});
  std::atomic<uint64_t> rays{0};
  struct Scratch {
    std::vector<Vec3> origins;
    std::vector<uint32_t> who;
    std::vector<uint8_t> back, occluded;
  };
  tbb::enumerable_thread_specific<Scratch> scratch;
  // One task per direction: it alone writes column k, so no two tasks share a sum.
  tbb::parallel_for(std::size_t{0}, directions.size(), [&](std::size_t k) {
    Scratch& s = scratch.local();
    const Vec3 d = directions[k];
    s.origins.clear();
    s.who.clear();
    s.back.clear();
    for (std::size_t i = 0; i < r.triangle.size(); ++i) {
      const double cosine = glm::dot(r.normal[i], d);
      const bool back = cosine < 0.0;
      if (cosine == 0.0 || (back && options.sides == Sides::kFront)) continue;
      const Vec3 lift = (back ? -geometry.offset_m : geometry.offset_m) * r.normal[i];
      const Vec3* sample = &r.samples[i * static_cast<std::size_t>(m)];
      for (int j = 0; j < m; ++j) s.origins.push_back(sample[j] + lift);
      s.who.push_back(static_cast<uint32_t>(i));
      s.back.push_back(back);
    }
    if (s.origins.empty()) return;
    s.occluded.resize(s.origins.size());
    visibility.occluded(s.origins.data(), s.origins.size(), d, geometry.t_far_m, s.occluded.data());
    rays += s.origins.size();
    for (std::size_t w = 0; w < s.who.size(); ++w) {
      int escaped = 0;
      for (int j = 0; j < m; ++j) escaped += !s.occluded[w * static_cast<std::size_t>(m) + static_cast<std::size_t>(j)];
      if (escaped == 0) continue;
      const std::size_t i = s.who[w];
      const std::size_t leaf = mesh.triangle_leaf[r.triangle[i]];
      const double weight = r.area_m2[i] * static_cast<double>(escaped) / m;
      if (s.back[w]) {
        c.back[leaf * c.directions + k] -= weight * r.normal[i];
      } else {
        c.front[leaf * c.directions + k] += weight * r.normal[i];
      }
    }
  });
  c.rays = rays;
  return c;
}

}  // namespace skyleaf
