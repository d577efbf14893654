// Adaptive penumbra sampling against the Monte Carlo reference (model.md §9) on a scene
// of single-triangle leaves, where the sampling of shadow edges is the whole error.
#include "skyleaf/study/accuracy_study.h"
#include "skyleaf/study/reference_flux.h"
#include "skyleaf/score/leaf_table.h"
#include "skyleaf/trace/penumbra_flux.h"
#include "skyleaf/trace/visibility.h"

#include <gtest/gtest.h>

#include <random>

namespace skyleaf {
namespace {

Mesh single_triangle_leaves(uint64_t seed, int count) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Mesh mesh;
  for (int i = 0; i < count; ++i) {
    const Vec3 c{1.5 * u(rng), 1.5 * u(rng), 0.5 * u(rng) + 0.5};
    const Vec3 a = 0.2 * glm::normalize(Vec3{u(rng), u(rng), 0.3 * u(rng)});
    const Vec3 b = 0.2 * glm::normalize(Vec3{u(rng), u(rng), 0.3 * u(rng)});
    const uint32_t base = static_cast<uint32_t>(mesh.positions.size());
    mesh.positions.insert(mesh.positions.end(), {c - a - b, c + a - b, c + b});
    mesh.leaves.push_back({"leaf_" + std::to_string(i), -1, true});
    mesh.triangles.push_back({base, base + 1, base + 2});
    mesh.triangle_leaf.push_back(static_cast<uint32_t>(i));
    mesh.triangle_source_face.push_back(static_cast<uint32_t>(i));
  }
  return mesh;
}

TEST(PenumbraReference, AdaptiveSamplingReachesTheFixedMAccuracyWithFewerRays) {
  const Mesh mesh = single_triangle_leaves(21, 60);
  const EmbreeScene scene(mesh);
  SkyConditions c;
  c.model = parse_sky_model("cie:12");
  c.timing = SunTiming::kFixed;
  c.sun_zenith_rad = 0.5;
  c.sun_azimuth_rad = 2.0;
  c.dhi_w_m2 = 100.0;
  c.dni_w_m2 = 800.0;
  DiscretizeOptions d;
  d.lights = 256;
  d.ground = GroundRule::kNone;
  const Sky sky = make_sky(c, d);
  ReferenceOptions ro;
  ro.samples_per_side = 4096;
  ro.ground = ReferenceGround::kNone;
  const ReferenceResult ref = compute_reference_flux(mesh, {}, sky, scene, ro);
  auto errors = [&](const FluxOptions& o, uint64_t& rays) {
    const FluxResult r = compute_flux(mesh, {}, sky.lights, scene, o);
    rays = r.rays;
    return leaf_error_stats(leaf_fluxes(mesh, r, {}), ref.leaves, 0.05);
  };
  FluxOptions centroid, fixed, adaptive;
  fixed.samples = 64;
  adaptive.penumbra_max = 64;
  uint64_t rays_centroid = 0, rays_fixed = 0, rays_adaptive = 0;
  const LeafErrorStats e1 = errors(centroid, rays_centroid);
  const LeafErrorStats e64 = errors(fixed, rays_fixed);
  const LeafErrorStats ea = errors(adaptive, rays_adaptive);
  std::printf("p95 per leaf: m=1 %.4f (%llu rays), m=64 %.4f (%llu), penumbra 64 %.4f (%llu); reference se %.4f\n",
              e1.p95, static_cast<unsigned long long>(rays_centroid), e64.p95,
              static_cast<unsigned long long>(rays_fixed), ea.p95, static_cast<unsigned long long>(rays_adaptive),
              ref.max_relative_se);
  ASSERT_GT(e1.p95, 0.05) << "the centroid alone misses the shadow edges of big leaves";
  EXPECT_LT(ea.p95, 0.4 * e1.p95);
  EXPECT_LT(ea.p95, 1.5 * e64.p95 + 3.0 * ref.max_relative_se);
  EXPECT_LT(ea.median, 1.5 * e64.median + 3.0 * ref.max_relative_se);
  EXPECT_LT(2 * rays_adaptive, rays_fixed) << "most pairs are wholly lit or shadowed";
}

}  // namespace
}  // namespace skyleaf
