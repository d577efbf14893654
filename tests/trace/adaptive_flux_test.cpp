#include "skyleaf/trace/adaptive_flux.h"

#include "skyleaf/trace/brute_force_occluder.h"
#include "skyleaf/study/adaptive_study.h"
#include "skyleaf/core/error.h"
#include "skyleaf/score/leaf_table.h"
#include "skyleaf/mesh/plant_generator.h"
#include "skyleaf/sky/sky.h"
#include "skyleaf/trace/visibility.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>

namespace skyleaf {
namespace {

// A square leaf of side `side_m` centred at c with unit normal n (two triangles).
void add_square_leaf(Mesh& mesh, const Vec3& c, const Vec3& n, double side_m, const std::string& name) {
  const Vec3 helper = std::abs(n.z) < 0.9 ? Vec3{0, 0, 1} : Vec3{1, 0, 0};
  const Vec3 e1 = 0.5 * side_m * glm::normalize(glm::cross(helper, n));
  const Vec3 e2 = glm::cross(n, e1);
  const uint32_t base = static_cast<uint32_t>(mesh.positions.size());
  mesh.positions.insert(mesh.positions.end(), {c - e1 - e2, c + e1 - e2, c + e1 + e2, c - e1 + e2});
  const uint32_t leaf = static_cast<uint32_t>(mesh.leaves.size());
  mesh.leaves.push_back({name, -1, true});
  for (const std::array<uint32_t, 3>& t : {std::array<uint32_t, 3>{base, base + 1, base + 2},
                                           std::array<uint32_t, 3>{base, base + 2, base + 3}}) {
    mesh.triangles.push_back(t);
    mesh.triangle_leaf.push_back(leaf);
    mesh.triangle_source_face.push_back(static_cast<uint32_t>(mesh.triangle_source_face.size()));
  }
}

// The skies of the accuracy study (accuracy_study.h): a clear summer morning with
// the sun, and an overcast sky without one.
Sky clear_sky(int p) { return make_accuracy_sky(default_accuracy_skies().at(0), p); }
Sky overcast_sky(int p) { return make_accuracy_sky(default_accuracy_skies().at(1), p); }

// About 600 triangles of small leaves in a 0.5 m box: every leaf shades others.
Mesh small_canopy(std::size_t triangles = 600) {
  CanopyParams c;
  c.kind = CanopyParams::Kind::kLeaves;
  c.target_triangles = triangles;
  c.plot_size_x = c.plot_size_y = 0.5;
  c.canopy_top = 0.5;
  c.leaf_length = 0.1;
  c.leaf_width = 0.05;
  c.seed = 7;
  return make_canopy(c);
}

RefineOptions with_tolerance(double tol) {
  RefineOptions r;
  r.tolerance = tol;
  return r;
}

double relative(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

TEST(AdaptiveFlux, UnshadedLeavesGetTheFinestSkyUpToTheClipping) {
  // Alone in the sky a leaf is unshadowed, and a face's contribution v·U·A uses the
  // exact clipped irradiance U of its fine lights (sky_hierarchy.h), so even the faces
  // cut by a tilted leaf's horizon add no error: the fine sky's flux to rounding.
  const Sky sky = clear_sky(4096);
  for (double tilt_deg : {0.0, 35.0, 80.0}) {
    Mesh mesh;
    add_square_leaf(mesh, {0, 0, 0}, direction_from_zenith_azimuth(deg_to_rad(tilt_deg), 2.5), 0.1, "leaf");
    const BruteForceOccluder occ(mesh);
    const FluxResult fixed = compute_flux(mesh, {}, sky.lights, occ, {});
    const FluxResult adaptive = compute_adaptive_flux(mesh, {}, sky.lights, 4096, occ, {}, with_tolerance(0.01));
    for (std::size_t t = 0; t < 2; ++t) {
      const TriangleFlux& a = adaptive.triangles[t];
      const TriangleFlux& f = fixed.triangles[t];
      EXPECT_NEAR(a.sun_w, f.sun_w, 1e-14 * f.sun_w);
      EXPECT_NEAR(a.ground_w, f.ground_w, 1e-14 * f.ground_w);
      const double sky_tolerance = 1e-12;
      EXPECT_NEAR(a.sky_w, f.sky_w, sky_tolerance * f.total_w()) << "tilt " << tilt_deg;
      EXPECT_NEAR(a.total_w(), f.total_w(), sky_tolerance * f.total_w()) << "tilt " << tilt_deg;
    }
    EXPECT_LT(adaptive.rays * 20, fixed.rays) << "tilt " << tilt_deg << ": an open leaf needs few rays";
  }
}

TEST(AdaptiveFlux, OpaqueRoofLeavesOnlyTheGround) {
  Mesh mesh;
  add_square_leaf(mesh, {0, 0, 0}, {0, 0, 1}, 0.1, "leaf");
  // A roof 1 cm above, 40 m across: every sky direction and the sun above 0.03° are blocked.
  add_square_leaf(mesh, {0, 0, 0.01}, {0, 0, 1}, 40.0, "roof");
  const std::vector<uint8_t> receiver{1, 1, 0, 0};
  const Sky sky = clear_sky(1024);
  const BruteForceOccluder occ(mesh);
  const FluxResult fixed = compute_flux(mesh, receiver, sky.lights, occ, {});
  for (double tol : {0.0, 0.01, 0.3}) {
    const FluxResult r = compute_adaptive_flux(mesh, receiver, sky.lights, 1024, occ, {}, with_tolerance(tol));
    for (std::size_t t = 0; t < 2; ++t) {
      EXPECT_EQ(r.triangles[t].sky_w, 0.0) << "tol " << tol;
      EXPECT_EQ(r.triangles[t].sun_w, 0.0);
      EXPECT_EQ(r.triangles[t].front_w, 0.0);
      EXPECT_GT(r.triangles[t].ground_w, 0.0);
      EXPECT_EQ(r.triangles[t].ground_w, fixed.triangles[t].ground_w);
      EXPECT_EQ(r.triangles[t].back_w, r.triangles[t].ground_w);
    }
    EXPECT_EQ(r.triangles[2].total_w(), 0.0);  // not a receiver
  }
  // A dark leaf still walks down to the coherence level (it cannot know it is dark
  // before looking), then stops: far fewer rays than the fixed sky.
  const FluxResult r = compute_adaptive_flux(mesh, receiver, sky.lights, 1024, occ, {}, with_tolerance(0.01));
  EXPECT_LT(r.rays * 3, fixed.rays);
}

TEST(AdaptiveFlux, ToleranceZeroIsTheFixedSky) {
  const Mesh mesh = small_canopy(200);
  const BruteForceOccluder occ(mesh);
  for (const Sky& sky : {clear_sky(256), overcast_sky(256)}) {
    FluxOptions o;
    o.samples = 4;
    const FluxResult fixed = compute_flux(mesh, {}, sky.lights, occ, o);
    AdaptiveStats stats;
    const FluxResult zero = compute_adaptive_flux(mesh, {}, sky.lights, 256, occ, o, with_tolerance(0.0), &stats);
    ASSERT_EQ(zero.triangles.size(), fixed.triangles.size());
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
      const TriangleFlux& a = zero.triangles[t];
      const TriangleFlux& f = fixed.triangles[t];
      const double scale = 1e-12 * std::max(f.total_w(), 1e-30);
      EXPECT_NEAR(a.front_w, f.front_w, scale) << "triangle " << t;
      EXPECT_NEAR(a.back_w, f.back_w, scale) << "triangle " << t;
      EXPECT_NEAR(a.sky_w, f.sky_w, scale) << "triangle " << t;
      EXPECT_EQ(a.sun_w, f.sun_w) << "triangle " << t;
      EXPECT_EQ(a.ground_w, f.ground_w) << "triangle " << t;
      EXPECT_EQ(a.sun_seen_w_m2, f.sun_seen_w_m2);
    }
    // Every fine ray of the fixed pass, plus the coarse levels on the way down.
    EXPECT_EQ(stats.sky_rays_per_level.back() + stats.sun_ground_rays, fixed.rays);
    EXPECT_EQ(zero.rays, stats.sky_rays + stats.sun_ground_rays);
  }
}

TEST(AdaptiveFlux, RaysFallAsTheToleranceGrowsAndTheErrorStaysNearIt) {
  const Mesh mesh = small_canopy();
  const EmbreeScene scene(mesh);
  for (const Sky& sky : {clear_sky(4096), overcast_sky(4096)}) {
    const FluxResult fixed = compute_flux(mesh, {}, sky.lights, scene, {});
    const std::vector<LeafFlux> truth = leaf_fluxes(mesh, fixed, {});
    uint64_t previous = ~uint64_t{0};
    for (double tol : {0.0, 0.001, 0.01, 0.05, 0.2}) {
      const FluxResult r = compute_adaptive_flux(mesh, {}, sky.lights, 4096, scene, {}, with_tolerance(tol));
      EXPECT_LT(r.rays, previous) << "tol " << tol;
      previous = r.rays;
      const std::vector<LeafFlux> leaves = leaf_fluxes(mesh, r, {});
      std::vector<double> errors;
      for (std::size_t l = 0; l < leaves.size(); ++l) errors.push_back(relative(leaves[l].flux_w, truth[l].flux_w));
      std::sort(errors.begin(), errors.end());
      const double median = errors[errors.size() / 2];
      if (tol == 0.0) {
        EXPECT_LT(errors.back(), 1e-12);
      }
      if (tol == 0.01) {
        EXPECT_LT(median, 0.01) << "per-leaf median error against p = 4096";
        EXPECT_LT(r.rays * 5, fixed.rays) << "the goal of issue 5: 5× fewer rays";
      }
    }
  }
}

TEST(AdaptiveFlux, EmbreeAgreesWithBruteForce) {
  const Mesh mesh = small_canopy();
  const Sky sky = clear_sky(1024);
  FluxOptions o;
  o.samples = 4;
  const RefineOptions refine = with_tolerance(0.01);
  const FluxResult brute = compute_adaptive_flux(mesh, {}, sky.lights, 1024, BruteForceOccluder(mesh), o, refine);
  const FluxResult embree = compute_adaptive_flux(mesh, {}, sky.lights, 1024, EmbreeScene(mesh), o, refine);
  double total = 0.0, diff = 0.0;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    total += brute.triangles[t].total_w();
    diff += std::abs(brute.triangles[t].total_w() - embree.triangles[t].total_w());
  }
  EXPECT_GT(total, 0.0);
  EXPECT_LT(diff, 1e-6 * total) << "Σ|Δ| " << diff << " of " << total;
  // Rays differ only where a float hit on an edge sends the walk another way.
  EXPECT_NEAR(static_cast<double>(embree.rays), static_cast<double>(brute.rays), 1e-3 * static_cast<double>(brute.rays));
}

TEST(AdaptiveFlux, SameBitsForAnyThreadCountAndChunkSize) {
  const Mesh mesh = small_canopy();
  const Sky sky = overcast_sky(1024);
  const EmbreeScene scene(mesh);
  FluxOptions o;
  o.samples = 4;
  RefineOptions refine = with_tolerance(0.01);
  const FluxResult two = compute_adaptive_flux(mesh, {}, sky.lights, 1024, scene, o, refine);
  FluxResult one;
  {
    const tbb::global_control single(tbb::global_control::max_allowed_parallelism, 1);
    refine.chunk_triangles = 17;
    one = compute_adaptive_flux(mesh, {}, sky.lights, 1024, scene, o, refine);
  }
  EXPECT_EQ(one.rays, two.rays);
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    EXPECT_EQ(one.triangles[t].front_w, two.triangles[t].front_w) << "triangle " << t;
    EXPECT_EQ(one.triangles[t].back_w, two.triangles[t].back_w) << "triangle " << t;
  }
}

TEST(AdaptiveFlux, OneSidedReceiversTraceOnlyTheirFront) {
  Mesh mesh;
  add_square_leaf(mesh, {0, 0, 0}, {0, 0, 1}, 0.1, "leaf");
  const Sky sky = clear_sky(256);
  const BruteForceOccluder occ(mesh);
  FluxOptions front;
  front.sides = Sides::kFront;
  const FluxResult r = compute_adaptive_flux(mesh, {}, sky.lights, 256, occ, front, with_tolerance(0.01));
  const FluxResult f = compute_flux(mesh, {}, sky.lights, occ, front);
  for (std::size_t t = 0; t < 2; ++t) {
    EXPECT_EQ(r.triangles[t].back_w, 0.0);
    EXPECT_NEAR(r.triangles[t].front_w, f.triangles[t].front_w, 1e-12 * f.triangles[t].front_w);
  }
}

TEST(AdaptiveFlux, RejectsBadOptions) {
  Mesh mesh;
  add_square_leaf(mesh, {0, 0, 0}, {0, 0, 1}, 0.1, "leaf");
  const Sky sky = clear_sky(64);
  const BruteForceOccluder occ(mesh);
  auto run = [&](const RefineOptions& r, int p = 64) { compute_adaptive_flux(mesh, {}, sky.lights, p, occ, {}, r); };
  RefineOptions r;
  r.tolerance = -0.1;
  EXPECT_THROW(run(r), InputError);
  r = {};
  r.tolerance = std::nan("");
  EXPECT_THROW(run(r), InputError);
  r = {};
  r.top_faces = 256;  // above p = 64
  EXPECT_THROW(run(r), InputError);
  r = {};
  r.coherent_weight = 0.0;
  EXPECT_THROW(run(r), InputError);
  EXPECT_THROW(run({}, 16), InputError);  // sky ids reach 63: not a sky of 16 faces
  EXPECT_NO_THROW(run({}));
}

}  // namespace
}  // namespace skyleaf
