// Numerical stability at the extremes of the scene and of the discretization
// (issue 5, docs/stability.md): the finest sky p = 65536 with m = 16 sample points, and
// leaves of 1 mm² in scenes 10 km from the origin. Every result must be finite and agree
// with the Monte Carlo reference and with the analytic answer where there is one.
#include "skyleaf/trace/brute_force_occluder.h"
#include "skyleaf/trace/leaf_flux.h"
#include "skyleaf/score/leaf_table.h"
#include "skyleaf/mesh/plant_generator.h"
#include "skyleaf/study/reference_flux.h"
#include "skyleaf/sky/sky.h"
#include "skyleaf/trace/visibility.h"

#include "scene_builder.h"
#include "stability_checks.h"
#include "test_skies.h"

#include <gtest/gtest.h>

#include <cstdio>

namespace skyleaf {
namespace {

using test::SceneBuilder;
using test::samples;
using test::shading_scene;

// Exact flux of shading_scene's leaves under a zenith sun of excitance E: E × sunlit
// plan area (low 0.01, tilted 0.02, top 0.01 m² at scale 1); and under the upward
// ground light G: only low's back face sees it, G × 0.04 m².
struct ExactZenith {
  double sun[3], ground[3];
};
ExactZenith exact_zenith(double scale, double sun_w_m2, double ground_w_m2) {
  const double a = scale * scale;
  return {{0.01 * a * sun_w_m2, 0.02 * a * sun_w_m2, 0.01 * a * sun_w_m2}, {0.04 * a * ground_w_m2, 0.0, 0.0}};
}

// CIE 12 with a fixed sun at the zenith, DHI 100 and DNI 800 W/m², the single upward
// ground light of albedo 0.2 (b·E_h = 180 W/m²).
Sky zenith_sun_sky(int p) { return test::sky_of(test::fixed_sun("cie:12", 0.0, 0.0, 100.0, 800.0), p); }

// CIE 12 with the Bird clear-sky sun at Wageningen, 21 June 2026 07:30 UTC: a slanted
// sun (zenith 54.8°, azimuth 96.4°), so that no ray runs along an axis.
Sky slanted_sun_sky(int p) { return test::sky_of(test::wageningen_at("cie:12", "2026-06-21T07:30Z"), p); }

// One line per leaf: the sky component against the reference's, for the log.
void print_sky_against_reference(const test::Compared& c) {
  for (std::size_t l = 0; l < c.leaves.size(); ++l) {
    const LeafFlux& d = c.leaves[l];
    const LeafReference& r = c.reference.leaves[l];
    std::printf("  %s: sky %.6e W, reference %.6e ± %.2e W (%+.3f %%); sun %.6e W, ground %.6e W\n", d.name.c_str(),
                d.flux_sky_w, r.sky_w, r.sky_se_w, 100 * (d.flux_sky_w / r.sky_w - 1), d.flux_sun_w, d.flux_ground_w);
  }
}

Mesh translated(Mesh mesh, const Vec3& by) {
  for (Vec3& v : mesh.positions) v += by;
  return mesh;
}

// (a) The finest sky on leaves that see all of it: a horizontal leaf gets π·L·A (the
// moment rule is exact for an unshaded plane whose horizon no face straddles), a tilted
// one the view factors (1 ± cos β)/2, whose error comes from the faces its horizon
// cuts and keeps falling at p = 65536 (below the p = 16384 bounds of leaf_flux_test).
TEST(StabilityScene, FinestSkyOnUnshadedLeavesIsAnalytic) {
  const Sky sky = test::uniform_relative_sky(65536);
  ASSERT_EQ(sky.lights.size(), 65536u);
  test::expect_finite(sky);
  const double area = 0.01, beta = deg_to_rad(40.0);
  // One leaf per scene: side by side they would hide a little of each other's horizon.
  const auto score = [&](bool tilted) {
    SceneBuilder s;
    tilted ? s.add_tilted({0, 0, 0}, 0.1, beta, "tilted") : s.add_square({0, 0, 0}, 0.1, "flat");
    const FluxResult r = compute_flux(s.mesh, {}, sky.lights, EmbreeScene(s.mesh), samples(16));
    test::expect_finite(r);
    EXPECT_EQ(r.rays, 16u * 65536u * 2u) << "two triangles, every light faces one side";
    const std::vector<LeafFlux> leaves = leaf_fluxes(s.mesh, r, {});
    test::expect_finite(leaves);
    return leaves.at(0);
  };
  const LeafFlux flat = score(false), tilted = score(true);
  EXPECT_NEAR(flat.flux_front_w, kPi * area, 1e-9 * kPi * area);
  EXPECT_EQ(flat.flux_back_w, 0.0) << "no ground light, no sky below the horizon";
  const double front = kPi * (1 + std::cos(beta)) / 2 * area, back = kPi * (1 - std::cos(beta)) / 2 * area;
  const double front_err = tilted.flux_front_w / front - 1, back_err = tilted.flux_back_w / back - 1;
  const double sum_err = tilted.flux_w / (kPi * area) - 1;
  std::printf("p = 65536, m = 16: flat %+.2e, tilted front %+.2e, back %+.2e, both faces %+.2e\n",
              flat.flux_w / (kPi * area) - 1, front_err, back_err, sum_err);
  // Measured: front −7.9e-6, back −5.9e-5, both −1.4e-5 (p = 16384 allows 5e-4, 1e-3, 1e-4).
  EXPECT_LT(std::abs(front_err), 3e-5);
  EXPECT_LT(std::abs(back_err), 2e-4);
  EXPECT_LT(std::abs(sum_err), 5e-5);
}

// (a) p = 65536 and m = 16 on leaves that shade one another: finite, the sun and the
// ground exact (shadow edges on triangle edges), the sky within 4 reference standard
// errors plus 1e-3 of itself (the faces a silhouette straddles count wholly lit or
// shaded; at p = 65536 they are 0.8° across — docs/stability.md).
TEST(StabilityScene, FinestSkyAndSamplesMatchTheReference) {
  const Mesh mesh = shading_scene(1.0);
  const Sky sky = zenith_sun_sky(65536);
  test::expect_finite(sky);
  ASSERT_EQ(sky.budget.sun_lights, 1);
  const test::Compared c =
      test::compare_with_reference(mesh, {}, sky, EmbreeScene(mesh), 16, 16384, {1e-3, 0.0}, "p = 65536, m = 16");
  const std::vector<LeafFlux>& disc = c.leaves;
  const ExactZenith exact = exact_zenith(1.0, 800.0, sky.budget.ground_excitance);
  for (int l = 0; l < 3; ++l) {
    EXPECT_NEAR(disc[l].flux_sun_w, exact.sun[l], 1e-12 * exact.sun[0]) << disc[l].name;
    EXPECT_NEAR(disc[l].flux_ground_w, exact.ground[l], 1e-12 * exact.ground[0]) << disc[l].name;
  }
  print_sky_against_reference(c);
  std::printf("p = 65536, m = 16: %llu rays; worst |Φ − Φ_ref| / allowed %.2f\n",
              static_cast<unsigned long long>(c.flux.rays), c.worst);
}

// Largest relative difference between two flux results, triangle by triangle and
// component by component, relative to the largest triangle flux (so a triangle in deep
// shade does not turn a rounding difference into a large ratio).
double largest_relative_difference(const FluxResult& a, const FluxResult& b) {
  double scale = 0.0, diff = 0.0;
  for (std::size_t t = 0; t < a.triangles.size(); ++t) {
    const TriangleFlux &x = a.triangles[t], &y = b.triangles[t];
    scale = std::max(scale, x.total_w());
    for (auto [u, v] : {std::pair{x.front_w, y.front_w}, std::pair{x.back_w, y.back_w}, std::pair{x.sun_w, y.sun_w},
                        std::pair{x.sky_w, y.sky_w}, std::pair{x.ground_w, y.ground_w}})
      diff = std::max(diff, std::abs(u - v));
  }
  return scale > 0.0 ? diff / scale : diff;
}

const Vec3 kFarOffsets[] = {{1e4, 1e4, 0.0}, {0.0, 0.0, 1e4}};

// (c) A millimetre scene: shading_scene at 1/200 scale (low and tilted are 1 mm², top
// 0.29 mm²), at the origin and 10 km from it. Its flux must match the centred scene's
// to float precision (the geometry is the same to 1e-12 m, 1e-9 of a leaf), the sun
// must stay exact (no leak into a shaded triangle, no self-shadowing of a lit one),
// and it must agree with the reference there.
TEST(StabilityScene, MillimetreLeavesFarFromTheOrigin) {
  const double scale = 1.0 / 200.0;
  const Mesh centred = shading_scene(scale);
  ASSERT_NEAR(triangle_area(centred, 0) * 8, 1e-6, 1e-18);
  for (const Sky& sky : {zenith_sun_sky(4096), slanted_sun_sky(4096)}) {
    const bool zenith = sky.conditions.timing == SunTiming::kFixed;
    const FluxResult base = compute_flux(centred, {}, sky.lights, EmbreeScene(centred), samples(16));
    test::expect_finite(base);
    for (const Vec3& offset : kFarOffsets) {
      const Mesh far = translated(centred, offset);
      const EmbreeScene scene(far);
      const FluxResult r = compute_flux(far, {}, sky.lights, scene, samples(16));
      test::expect_finite(r);
      const double d = largest_relative_difference(base, r);
      std::printf("%s sun, offset (%g, %g, %g): largest triangle difference %.2e of the largest flux\n",
                  zenith ? "zenith" : "slanted", offset.x, offset.y, offset.z, d);
      EXPECT_LT(d, 1e-7) << "float precision of a 1 mm leaf 10 km out";
      const std::vector<LeafFlux> disc = leaf_fluxes(far, r, {});
      test::expect_finite(disc);
      // The front of top and the back of low see every light of their side: exactly eq. 6
      // with V = 1, so no sample shadows its own leaf.
      const uint32_t top_triangle = 16, low_triangle = 0;
      const double a = triangle_area(far, top_triangle);
      const Vec3 n = triangle_normal(far, top_triangle);
      EXPECT_NEAR(r.triangles[top_triangle].front_w,
                  test::unshaded_flux(sky.lights, LightKind::kSky, n, a) + test::unshaded_flux(sky.lights, LightKind::kSun, n, a),
                  1e-9 * r.triangles[top_triangle].front_w);
      EXPECT_NEAR(r.triangles[low_triangle].back_w, sky.budget.ground_excitance * triangle_area(far, low_triangle),
                  1e-9 * r.triangles[low_triangle].back_w);
      if (zenith) {
        const ExactZenith exact = exact_zenith(scale, 800.0, sky.budget.ground_excitance);
        for (int l = 0; l < 3; ++l) {
          EXPECT_NEAR(disc[l].flux_sun_w, exact.sun[l], 1e-9 * exact.sun[0]) << disc[l].name;
          EXPECT_NEAR(disc[l].flux_ground_w, exact.ground[l], 1e-9 * exact.ground[0]) << disc[l].name;
        }
        for (std::size_t t = 0; t < far.triangle_count(); ++t)
          if (base.triangles[t].sun_w == 0.0) {
            EXPECT_EQ(r.triangles[t].sun_w, 0.0) << "sun leaks to triangle " << t;
          }
      }
    }
    if (!zenith) continue;  // a slanted sun's shadow edges cross triangles: m = 16 is not exact there
    // The reference 10 km out, through the double-precision brute-force occluder (which
    // does not recentre): the same answer as the integrator, within its error. Sky
    // faces at p = 4096 are 3° across: 2e-3 of the sky flux (docs/stability.md).
    const Mesh far = translated(centred, kFarOffsets[0]);
    const test::Compared c = test::compare_with_reference(far, {}, sky, BruteForceOccluder(far), 16, 16384,
                                                          {2e-3, 0.0}, "1 mm leaves 10 km out");
    EXPECT_LT(largest_relative_difference(base, c.flux), 1e-7) << "brute force against Embree, 10 km out";
    print_sky_against_reference(c);
    const double worst = c.worst;
    std::printf("zenith sun, 10 km out: worst |Φ − Φ_ref| / allowed %.2f\n", worst);
  }
}

// A millimetre scene at UTM-like distances (1e6–1e7 m): the ray offset's floor of 64
// double spacings of the farthest coordinate keeps origins in front of their own leaf
// (without it, 1e-6 of a 1 mm radius is below the spacing of doubles at 1e7 m and half
// of the difference below was lost: 0.50 of the largest flux, docs/stability.md).
TEST(StabilityScene, MillimetreSceneAtUtmDistances) {
  const Mesh centred = shading_scene(1.0 / 200.0);
  const Sky sky = slanted_sun_sky(1024);
  const FluxResult base = compute_flux(centred, {}, sky.lights, EmbreeScene(centred), samples(16));
  for (const Vec3& offset : {Vec3{1e6, 1e6, 0.0}, Vec3{4e6, 7e6, 0.0}, Vec3{0.0, 0.0, 1e7}}) {
    const Mesh far = translated(centred, offset);
    const FluxResult r = compute_flux(far, {}, sky.lights, EmbreeScene(far), samples(16));
    test::expect_finite(r);
    const double d = largest_relative_difference(base, r);
    std::printf("offset (%g, %g, %g): largest triangle difference %.2e, ray offset %.2e m\n", offset.x, offset.y,
                offset.z, d, r.ray_offset_m);
    // The corners themselves are only known to ε·|x| = 2e-9 m at 1e7 m, 2e-6 of a 1 mm
    // leaf; areas and shadow edges move by a few times that (measured 1.1e-5).
    EXPECT_LT(d, 1e-4) << "a 1 mm scene " << glm::length(offset) << " m out";
  }
}

// (c) Leaves of 1 mm² in a plant of normal size (the default rosette, 14 cm across,
// 2592 triangles), at the origin and 10 km from it: one above a blade (its front sees
// every light, its back is hidden from the ground), one under a blade (hidden from the
// zenith sun), one tilted 45° beside the rosette (its horizon partly hidden).
TEST(StabilityScene, MillimetreLeavesInAPlantFarFromTheOrigin) {
  SceneBuilder s;
  s.mesh = make_rosette(RosetteParams{});
  const std::size_t plant_triangles = s.mesh.triangle_count();
  const double side = 1e-3;
  s.add_square({0.0, 0.05, 0.06}, side, "mm_above");
  s.add_square({0.0, 0.05, 0.002}, side, "mm_under");
  s.add_tilted({0.12, 0.0, 0.01}, side, deg_to_rad(45.0), "mm_tilted");
  const Mesh& centred = s.mesh;
  std::vector<uint8_t> mm(centred.triangle_count(), 0);
  for (std::size_t t = plant_triangles; t < mm.size(); ++t) mm[t] = 1;
  const Sky sky = zenith_sun_sky(256);  // the whole plant receives: kept cheap
  const FluxResult base = compute_flux(centred, {}, sky.lights, EmbreeScene(centred), samples(4));
  test::expect_finite(base);
  const std::vector<LeafFlux> base_leaves = leaf_fluxes(centred, base, {});
  const std::size_t first_mm = base_leaves.size() - 3;
  ASSERT_EQ(base_leaves[first_mm + 1].name, "mm_under");
  ASSERT_EQ(base_leaves[first_mm + 1].flux_sun_w, 0.0) << "a blade hides it from the zenith sun";
  for (const Vec3& offset : kFarOffsets) {
    const Mesh far = translated(centred, offset);
    const EmbreeScene scene(far);
    const FluxResult r = compute_flux(far, {}, sky.lights, scene, samples(4));
    test::expect_finite(r);
    const std::vector<LeafFlux> leaves = leaf_fluxes(far, r, {});
    test::expect_finite(leaves);
    const double d = largest_relative_difference(base, r);
    std::printf("rosette, offset (%g, %g, %g): largest triangle difference %.2e of the largest flux\n", offset.x,
                offset.y, offset.z, d);
    EXPECT_LT(d, 1e-7);
    for (std::size_t l = first_mm; l < leaves.size(); ++l) {
      EXPECT_NEAR(leaves[l].flux_w, base_leaves[l].flux_w, 1e-7 * base_leaves[l].flux_w) << leaves[l].name;
      EXPECT_GT(leaves[l].flux_w, 0.0) << leaves[l].name;
    }
    // mm_above's front sees every light: eq. 6 with V = 1 (no self-shadowing); the sun
    // reaches mm_above and mm_tilted whole and mm_under not at all (no leak).
    const std::size_t above = plant_triangles, tilted = plant_triangles + 4;
    const double a = triangle_area(far, above);
    EXPECT_NEAR(r.triangles[above].front_w,
                test::unshaded_flux(sky.lights, LightKind::kSky, {0, 0, 1}, a) + 800.0 * a, 1e-9 * r.triangles[above].front_w);
    EXPECT_NEAR(leaves[first_mm].flux_sun_w, 800.0 * side * side, 1e-9 * 800.0 * side * side);
    EXPECT_EQ(leaves[first_mm + 1].flux_sun_w, 0.0);
    EXPECT_NEAR(leaves[first_mm + 2].flux_sun_w, 800.0 * side * side * triangle_normal(far, tilted).z,
                1e-9 * 800.0 * side * side);
  }
  // The reference for the three 1 mm² leaves, 10 km out, within 4 s.e. + 2e-3 (sky, p = 4096).
  const Mesh far = translated(centred, kFarOffsets[1]);
  const test::Compared c = test::compare_with_reference(far, mm, zenith_sun_sky(4096), EmbreeScene(far), 16, 16384,
                                                        {2e-3, 0.0}, "1 mm leaves in a rosette 10 km up");
  print_sky_against_reference(c);
  const double worst = c.worst;
  std::printf("rosette 10 km up: worst |Φ − Φ_ref| / allowed %.2f\n", worst);
}

}  // namespace
}  // namespace skyleaf
