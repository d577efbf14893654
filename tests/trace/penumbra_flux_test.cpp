#include "skyleaf/trace/penumbra_flux.h"

#include "skyleaf/core/error.h"
#include "skyleaf/sky/sky.h"
#include "skyleaf/trace/brute_force_occluder.h"
#include "skyleaf/trace/visibility.h"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <array>
#include <cmath>
#include <random>

namespace skyleaf {
namespace {

struct Scene {
  Mesh mesh;
  void add_triangle(const Vec3& a, const Vec3& b, const Vec3& c, bool receiver) {
    const uint32_t base = static_cast<uint32_t>(mesh.positions.size());
    mesh.positions.insert(mesh.positions.end(), {a, b, c});
    mesh.leaves.push_back({"leaf_" + std::to_string(mesh.leaves.size()), -1, receiver});
    mesh.triangles.push_back({base, base + 1, base + 2});
    mesh.triangle_leaf.push_back(static_cast<uint32_t>(mesh.leaves.size() - 1));
    mesh.triangle_source_face.push_back(static_cast<uint32_t>(mesh.triangle_source_face.size()));
  }
  void add_quad(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
    add_triangle(a, b, c, false);
    add_triangle(a, c, d, false);
  }
  std::vector<uint8_t> receivers() const {
    std::vector<uint8_t> r;
    for (uint32_t l : mesh.triangle_leaf) r.push_back(mesh.leaves[l].receiver);
    return r;
  }
};

const Light kZenithSun{0, LightKind::kSun, {0, 0, 1}, 1000.0, kSunDiskSolidAngleSr};

// The right triangle (0,0) (1,0) (0,1) at z = 0, under a roof at z = 0.5 that covers
// x < edge: under a zenith sun the lit share is (1 − edge)².
Scene half_shadowed(double edge) {
  Scene s;
  s.add_triangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, true);
  s.add_quad({-2, -2, 0.5}, {edge, -2, 0.5}, {edge, 3, 0.5}, {-2, 3, 0.5});
  return s;
}

double sun_share(const FluxResult& r) { return r.triangles[0].sun_seen_w_m2 / 1000.0; }

TEST(PenumbraFlux, HalfShadowedTriangleConvergesToTheLitAreaShare) {
  const double edge = 0.3, exact = (1.0 - edge) * (1.0 - edge);
  Scene s = half_shadowed(edge);
  const BruteForceOccluder occ(s.mesh);
  double last_error = 1.0;
  for (int max : {16, 64, 256, 1024}) {
    FluxOptions o;
    o.penumbra_max = max;
    const FluxResult r = compute_flux(s.mesh, s.receivers(), {kZenithSun}, occ, o);
    EXPECT_EQ(r.pairs_refined, 1u) << "the 4 start points straddle the edge";
    EXPECT_EQ(r.rays, 4u + static_cast<uint64_t>(max));
    const double error = std::abs(sun_share(r) - exact);
    // Stratified points on a straight edge: the error falls about as 1/k.
    EXPECT_LT(error, 1.0 / std::sqrt(static_cast<double>(max))) << "M = " << max;
    EXPECT_LE(error, last_error + 1e-12) << "M = " << max;
    last_error = error;
    // The refined pair is what the fixed pass gives at m = M.
    FluxOptions fixed;
    fixed.samples = max;
    EXPECT_EQ(sun_share(r), sun_share(compute_flux(s.mesh, s.receivers(), {kZenithSun}, occ, fixed)));
  }
  EXPECT_LT(last_error, 0.01);
}

TEST(PenumbraFlux, WhollyLitOrShadowedTrianglesCostOnlyTheStartRays) {
  for (double edge : {-0.5, 1.5}) {  // the roof misses the triangle, or covers it
    Scene s = half_shadowed(edge);
    FluxOptions o;
    o.penumbra_max = 256;
    const FluxResult r = compute_flux(s.mesh, s.receivers(), {kZenithSun}, BruteForceOccluder(s.mesh), o);
    EXPECT_EQ(r.rays, 4u) << "edge " << edge;
    EXPECT_EQ(r.pairs_refined, 0u);
    EXPECT_EQ(sun_share(r), edge < 0.0 ? 1.0 : 0.0);
  }
}

TEST(PenumbraFlux, CentroidFlaggedTrianglesTraceOneRayAsMEquals1) {
  Scene s = half_shadowed(0.3);
  FluxOptions o;
  o.penumbra_max = 64;
  o.penumbra_centroid.assign(s.mesh.triangle_count(), 1);
  const FluxResult r = compute_flux(s.mesh, s.receivers(), {kZenithSun}, BruteForceOccluder(s.mesh), o);
  EXPECT_EQ(r.rays, 1u);
  EXPECT_EQ(r.pairs_refined, 0u);
  EXPECT_EQ(sun_share(r), sun_share(compute_flux(s.mesh, s.receivers(), {kZenithSun}, BruteForceOccluder(s.mesh), {})));
}

Scene random_scene(uint64_t seed, int count) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Scene s;
  for (int i = 0; i < count; ++i) {
    const Vec3 c{u(rng), u(rng), 0.5 * u(rng) + 0.5};
    const Vec3 a = 0.15 * glm::normalize(Vec3{u(rng), u(rng), u(rng)}), b = 0.15 * glm::normalize(Vec3{u(rng), u(rng), u(rng)});
    s.add_triangle(c - a - b, c + a - b, c + b, true);
  }
  return s;
}

std::vector<Light> sunny_sky(int p) {
  SkyConditions c;
  c.model = parse_sky_model("cie:12");
  c.timing = SunTiming::kFixed;
  c.sun_zenith_rad = 0.6;
  c.sun_azimuth_rad = 1.0;
  c.dhi_w_m2 = 120.0;
  c.dni_w_m2 = 700.0;
  DiscretizeOptions o;
  o.lights = p;
  return make_sky(c, o).lights;
}

// Each pair is either final after its 4 start rays (they agree: V of m = 4, 0 or 1) or
// refined to exactly V of m = M; with one light that is checked triangle by triangle.
TEST(PenumbraFlux, EachPairIsTheFourPointAnswerOrTheMPointAnswer) {
  const Scene s = random_scene(3, 300);
  const EmbreeScene occ(s.mesh);
  const Light sun{0, LightKind::kSun, glm::normalize(Vec3{0.3, -0.2, 1.0}), 800.0, kSunDiskSolidAngleSr};
  FluxOptions adaptive, four, sixteen;
  adaptive.penumbra_max = 16;
  four.samples = 4;
  sixteen.samples = 16;
  const FluxResult a = compute_flux(s.mesh, {}, {sun}, occ, adaptive);
  const FluxResult f4 = compute_flux(s.mesh, {}, {sun}, occ, four);
  const FluxResult f16 = compute_flux(s.mesh, {}, {sun}, occ, sixteen);
  std::size_t refined = 0, partial = 0;
  for (std::size_t t = 0; t < s.mesh.triangle_count(); ++t) {
    const double v4 = f4.triangles[t].sun_seen_w_m2 / 800.0;
    const double v = a.triangles[t].sun_seen_w_m2;
    if (v4 == 0.0 || v4 == 1.0) {
      EXPECT_EQ(v, f4.triangles[t].sun_seen_w_m2) << t;
    } else {
      EXPECT_EQ(v, f16.triangles[t].sun_seen_w_m2) << t;
      ++refined;
    }
    const double v16 = f16.triangles[t].sun_seen_w_m2 / 800.0;
    partial += v16 > 0.0 && v16 < 1.0;
  }
  EXPECT_EQ(a.pairs_refined, refined);
  EXPECT_GT(refined, 10u) << "the scene has shadow edges";
  EXPECT_LT(refined, partial + 1) << "a refined pair is a penumbra at m = 16 too";
  EXPECT_EQ(a.rays, 4u * s.mesh.triangle_count() + 16u * refined);
}

TEST(PenumbraFlux, SameBitsForAnyThreadCountAndTileSize) {
  const Scene s = random_scene(7, 400);
  const EmbreeScene occ(s.mesh);
  const std::vector<Light> lights = sunny_sky(64);
  FluxOptions o;
  o.penumbra_max = 36;
  o.penumbra_centroid.assign(s.mesh.triangle_count(), 0);
  for (std::size_t t = 0; t < o.penumbra_centroid.size(); t += 3) o.penumbra_centroid[t] = 1;
  o.sky_thinning_log4.assign(s.mesh.triangle_count(), 0);
  for (std::size_t t = 1; t < o.sky_thinning_log4.size(); t += 2) o.sky_thinning_log4[t] = static_cast<uint8_t>(1 + t % 3);
  FluxResult one;
  tbb::task_arena(1).execute([&] { one = compute_flux(s.mesh, {}, lights, occ, o); });
  for (int chunk : {64, 256, 1000}) {
    FluxOptions oc = o;
    oc.chunk_triangles = chunk;
    FluxResult two;
    tbb::task_arena(2).execute([&] { two = compute_flux(s.mesh, {}, lights, occ, oc); });
    EXPECT_EQ(one.rays, two.rays);
    EXPECT_EQ(one.pairs_refined, two.pairs_refined);
    for (std::size_t t = 0; t < s.mesh.triangle_count(); ++t) {
      EXPECT_EQ(one.triangles[t].front_w, two.triangles[t].front_w) << t;
      EXPECT_EQ(one.triangles[t].back_w, two.triangles[t].back_w) << t;
      EXPECT_EQ(one.triangles[t].sun_seen_w_m2, two.triangles[t].sun_seen_w_m2) << t;
    }
  }
}

// One leaf of n×n×2 equal, coplanar triangles (a square of side 1 at height z).
void add_grid_leaf(Scene& s, int n, double z, bool receiver) {
  const uint32_t leaf = static_cast<uint32_t>(s.mesh.leaves.size());
  s.mesh.leaves.push_back({"grid_" + std::to_string(leaf), -1, receiver});
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double x = static_cast<double>(i) / n, y = static_cast<double>(j) / n, h = 1.0 / n;
      for (const std::array<Vec3, 3>& t : {std::array<Vec3, 3>{Vec3{x, y, z}, Vec3{x + h, y, z}, Vec3{x + h, y + h, z}},
                                           std::array<Vec3, 3>{Vec3{x, y, z}, Vec3{x + h, y + h, z}, Vec3{x, y + h, z}}}) {
        const uint32_t base = static_cast<uint32_t>(s.mesh.positions.size());
        s.mesh.positions.insert(s.mesh.positions.end(), {t[0], t[1], t[2]});
        s.mesh.triangles.push_back({base, base + 1, base + 2});
        s.mesh.triangle_leaf.push_back(leaf);
        s.mesh.triangle_source_face.push_back(static_cast<uint32_t>(s.mesh.triangle_source_face.size()));
      }
    }
}

double leaf_sum(const Mesh& mesh, const FluxResult& r, uint32_t leaf, double TriangleFlux::*part) {
  double sum = 0.0;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    if (mesh.triangle_leaf[t] == leaf) sum += r.triangles[t].*part;
  return sum;
}

TEST(SkyThinning, AnUnshadedFlatLeafKeepsItsExactSkyFluxWithFewerRays) {
  Scene s;
  add_grid_leaf(s, 16, 0.0, true);  // 512 triangles
  const std::vector<Light> lights = sunny_sky(256);
  const BruteForceOccluder occ(s.mesh);
  FluxOptions full, thin;
  full.penumbra_max = 16;
  thin.penumbra_max = 16;
  thin.sky_thinning_log4.assign(s.mesh.triangle_count(), 2);  // s = 16: 512 / 16 triangles per face
  const FluxResult a = compute_flux(s.mesh, {}, lights, occ, full);
  const FluxResult b = compute_flux(s.mesh, {}, lights, occ, thin);
  // Every triangle has the same area and normal: each face is traced by 32 of them, ×16.
  EXPECT_NEAR(leaf_sum(s.mesh, b, 0, &TriangleFlux::sky_w), leaf_sum(s.mesh, a, 0, &TriangleFlux::sky_w),
              1e-12 * leaf_sum(s.mesh, a, 0, &TriangleFlux::sky_w));
  EXPECT_EQ(leaf_sum(s.mesh, b, 0, &TriangleFlux::sun_w), leaf_sum(s.mesh, a, 0, &TriangleFlux::sun_w));
  EXPECT_LT(4 * b.rays, a.rays);
  // A single triangle sees one face in 16: its sky flux differs from the full pass.
  EXPECT_NE(b.triangles[0].sky_w, a.triangles[0].sky_w);
}

TEST(SkyThinning, AShadedLeafStaysCloseToTheFullPass) {
  Scene s;
  add_grid_leaf(s, 24, 0.0, true);  // 1152 triangles
  // Random occluders above it.
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 40; ++i) {
    const Vec3 c{1.4 * u(rng) - 0.2, 1.4 * u(rng) - 0.2, 0.2 + 0.5 * u(rng)};
    s.add_triangle(c, c + Vec3{0.15, 0.02, 0.01}, c + Vec3{0.03, 0.12, -0.02}, false);
  }
  const std::vector<Light> lights = sunny_sky(1024);
  const EmbreeScene occ(s.mesh);
  FluxOptions full, thin;
  full.penumbra_max = 16;
  full.penumbra_centroid.assign(s.mesh.triangle_count(), 1);
  thin = full;
  thin.sky_thinning_log4.assign(s.mesh.triangle_count(), 2);
  const FluxResult a = compute_flux(s.mesh, s.receivers(), lights, occ, full);
  const FluxResult b = compute_flux(s.mesh, s.receivers(), lights, occ, thin);
  const double sa = leaf_sum(s.mesh, a, 0, &TriangleFlux::sky_w), sb = leaf_sum(s.mesh, b, 0, &TriangleFlux::sky_w);
  EXPECT_NEAR(sb, sa, 0.01 * sa);
  EXPECT_GT(sa, 0.0);
  EXPECT_LT(8 * b.rays, a.rays + 8 * 2 * 1152) << "sky rays fall 16-fold, the sun's stay";
}

TEST(PenumbraFlux, RejectsBadMaximaAndFlagVectors) {
  Scene s = half_shadowed(0.3);
  const BruteForceOccluder occ(s.mesh);
  for (int max : {1, 2, 8, 2048}) {
    FluxOptions o;
    o.penumbra_max = max;
    EXPECT_THROW(compute_flux(s.mesh, {}, {kZenithSun}, occ, o), InputError) << max;
  }
  FluxOptions o;
  o.penumbra_max = 16;
  o.penumbra_centroid = {1};
  EXPECT_THROW(compute_flux(s.mesh, {}, {kZenithSun}, occ, o), InputError);
  o.penumbra_centroid.clear();
  o.sky_thinning_log4 = {1};
  EXPECT_THROW(compute_flux(s.mesh, {}, {kZenithSun}, occ, o), InputError);
  o.sky_thinning_log4.assign(s.mesh.triangle_count(), 9);
  EXPECT_THROW(compute_flux(s.mesh, {}, {kZenithSun}, occ, o), InputError);
  EXPECT_TRUE(is_valid_penumbra_max(4));
  EXPECT_FALSE(is_valid_penumbra_max(1));
}

}  // namespace
}  // namespace skyleaf
