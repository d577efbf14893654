#include "skyleaf/trace/daylight_coefficients.h"

#include "skyleaf/core/error.h"
#include "skyleaf/trace/flux_receivers.h"
#include "skyleaf/trace/triangle_samples.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <string>

namespace skyleaf {

namespace {

/// Traces every receiver's sample points toward each direction and hands each receiver
/// side that sees it to `visit(k, receiver_index, back, A · escaped share)`, then calls
/// `done(k)`, one task per direction (all on one thread), receivers in order: a visitor
/// that writes only column k sums the same way for any thread count. Returns the rays cast.
template <class Visit, class Done>
uint64_t trace_directions(const Mesh& mesh, const FluxReceivers& r, const std::vector<Vec3>& directions,
                          const VisibilityQuery& visibility, const FluxOptions& options, const Visit& visit,
                          const Done& done) {
  const int m = options.samples;
  const ShadowRayGeometry geometry = shadow_ray_geometry(mesh, options.ray_offset_m, visibility);
  std::atomic<uint64_t> rays{0};
  struct Scratch {
    std::vector<Vec3> origins;
    std::vector<uint32_t> who;
    std::vector<uint8_t> back, occluded;
  };
  tbb::enumerable_thread_specific<Scratch> scratch;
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
      visit(k, i, s.back[w] != 0, r.area_m2[i] * static_cast<double>(escaped) / m);
    }
    done(k);
  });
  return rays;
}

void check_samples(const FluxOptions& options) {
  if (!is_valid_sample_count(options.samples))
    throw InputError("--samples " + std::to_string(options.samples) + " is not a square number in [1, 1024]");
}

}  // namespace

DaylightCoefficients daylight_coefficients(const Mesh& mesh, const std::vector<uint8_t>& receiver,
                                           const std::vector<Vec3>& directions, const VisibilityQuery& visibility,
                                           const FluxOptions& options) {
  check_samples(options);
  SKYLEAF_CHECK(receiver.empty() || receiver.size() == mesh.triangle_count());
  const FluxReceivers r = gather_flux_receivers(mesh, receiver, options.samples);
  DaylightCoefficients c;
  c.leaves = mesh.leaves.size();
  c.directions = directions.size();
  c.front.assign(c.leaves * c.directions, Vec3{0.0});
  c.back.assign(c.leaves * c.directions, Vec3{0.0});
  // One task per direction: it alone writes column k, so no two tasks share a sum.
  c.rays = trace_directions(mesh, r, directions, visibility, options, [&](std::size_t k, std::size_t i, bool back, double weight) {
    const std::size_t leaf = mesh.triangle_leaf[r.triangle[i]];
    if (back) {
      c.back[leaf * c.directions + k] -= weight * r.normal[i];
    } else {
      c.front[leaf * c.directions + k] += weight * r.normal[i];
    }
  }, [](std::size_t) {});
  return c;
}

WeightedCoefficients weighted_daylight_coefficients(const Mesh& mesh, const std::vector<double>& node_weights,
                                                    std::size_t functionals, const std::vector<Vec3>& directions,
                                                    const VisibilityQuery& visibility, const FluxOptions& options) {
  check_samples(options);
  SKYLEAF_CHECK(node_weights.size() == 2 * mesh.triangle_count() * functionals);
  const FluxReceivers r = gather_flux_receivers(mesh, {}, options.samples);
  WeightedCoefficients c;
  c.functionals = functionals;
  c.directions = directions.size();
  c.values.assign(c.functionals * c.directions, Vec3{0.0});
  // Per thread, the direction's sums by component (x of every functional, then y, then
  // z): contiguous loops the compiler vectorises, copied into column k once it is done.
  tbb::enumerable_thread_specific<std::vector<double>> sums(3 * functionals, 0.0);
  const std::size_t F = functionals;
  const auto visit = [&](std::size_t, std::size_t i, bool back, double weight) {
    const std::size_t node = 2 * static_cast<std::size_t>(r.triangle[i]) + (back ? 1 : 0);
    const Vec3 n = (back ? -weight : weight) * r.normal[i];
    const double* w = &node_weights[node * F];
    double* sx = sums.local().data();
    double* sy = sx + F;
    double* sz = sy + F;
    for (std::size_t f = 0; f < F; ++f) sx[f] += w[f] * n.x;
    for (std::size_t f = 0; f < F; ++f) sy[f] += w[f] * n.y;
    for (std::size_t f = 0; f < F; ++f) sz[f] += w[f] * n.z;
  };
  const auto done = [&](std::size_t k) {
    std::vector<double>& s = sums.local();
    for (std::size_t f = 0; f < F; ++f) c.values[k * F + f] = Vec3{s[f], s[F + f], s[2 * F + f]};
    std::fill(s.begin(), s.end(), 0.0);
  };
  c.rays = trace_directions(mesh, r, directions, visibility, options, visit, done);
  return c;
}

}  // namespace skyleaf
