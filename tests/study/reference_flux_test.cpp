#include "skyleaf/study/reference_flux.h"

#include "skyleaf/trace/brute_force_occluder.h"
#include "skyleaf/core/error.h"
#include "skyleaf/score/leaf_table.h"
#include "skyleaf/sky/sky.h"
#include "skyleaf/trace/visibility.h"
#include "scene_builder.h"
#include "test_skies.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cstring>
#include <random>

namespace skyleaf {
namespace {

using test::SceneBuilder;

// The reference ignores the faces: 4 lights suffice.
Sky uniform_relative_sky() { return test::uniform_relative_sky(4); }

// CIE 12 with the Bird clear-sky sun, Wageningen, 21 June 2026 10:00 UTC.
Sky clear_summer_sky(int p) { return test::sky_of(test::wageningen_at("cie:12", "2026-06-21T10:00Z"), p); }

ReferenceOptions reference_options(int n, ReferenceGround ground) {
  ReferenceOptions o;
  o.samples_per_side = n;
  o.ground = ground;
  return o;
}

double side_se(const Mesh& mesh, const ReferenceResult& r, uint32_t leaf, bool front) {
  double v = 0.0;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    if (mesh.triangle_leaf[t] == leaf) {
      const double se = front ? r.triangles[t].front_se_w : r.triangles[t].back_se_w;
      v += se * se;
    }
  return std::sqrt(v);
}

TEST(ReferenceFlux, UnshadedHorizontalLeafUnderUniformSkyGetsPiA) {
  SceneBuilder s;
  s.add_square({0, 0, 0}, 0.1, "leaf");
  const BruteForceOccluder occ(s.mesh);
  const ReferenceResult r =
      compute_reference_flux(s.mesh, {}, uniform_relative_sky(), occ, reference_options(4096, ReferenceGround::kNone));
  ASSERT_EQ(r.leaves.size(), 1u);
  const LeafReference& leaf = r.leaves[0];
  const double expected = kPi * 0.01;
  EXPECT_LT(leaf.relative_se(), 0.01);
  // Cosine-weighted sampling is the perfect importance sampling of a uniform sky seen
  // unshaded: every sample weighs exactly π, so the standard error is 0 and the
  // estimate exact up to rounding.
  EXPECT_NEAR(leaf.flux_w, expected, std::max(4.0 * leaf.se_w, 1e-12 * expected));
  EXPECT_EQ(leaf.back_w, 0.0);
  EXPECT_EQ(r.samples, 2u * 2u * 4096u);
  EXPECT_EQ(r.rays, 2u * 4096u) << "the back sees only the (absent) ground: no rays";
}

TEST(ReferenceFlux, TiltedLeafGetsTheViewFactorShares) {
  const double beta = deg_to_rad(40.0), area = 0.01;
  SceneBuilder s;
  s.add_tilted({0, 0, 0}, 0.1, beta, "tilted");
  const BruteForceOccluder occ(s.mesh);
  const ReferenceResult r =
      compute_reference_flux(s.mesh, {}, uniform_relative_sky(), occ, reference_options(4096, ReferenceGround::kNone));
  const LeafReference& leaf = r.leaves[0];
  const double front = kPi * (1 + std::cos(beta)) / 2 * area, back = kPi * (1 - std::cos(beta)) / 2 * area;
  const double se_front = side_se(s.mesh, r, 0, true), se_back = side_se(s.mesh, r, 0, false);
  EXPECT_GT(se_front, 0.0);
  EXPECT_LT(se_front, 0.01 * front);
  EXPECT_NEAR(leaf.front_w, front, 4 * se_front);
  EXPECT_NEAR(leaf.back_w, back, 4 * se_back);
  EXPECT_NEAR(leaf.flux_w, kPi * area, 4 * leaf.se_w);
}

TEST(ReferenceFlux, TiltedLeafGroundIsotropicAgainstSingleLight) {
  // b·E_h over a plane of tilt β: (1 − cos β)/2 on the upper face and (1 + cos β)/2 on
  // the lower one from a Lambertian ground; max(0, ∓cos β) from one upward light.
  const double beta = deg_to_rad(55.0), area = 0.01;
  SceneBuilder s;
  s.add_tilted({0, 0, 0}, 0.1, beta, "tilted");
  const BruteForceOccluder occ(s.mesh);
  SkyConditions c;
  c.model = parse_sky_model("uniform");
  c.relative = true;
  const Sky sky = make_sky(c, DiscretizeOptions{});
  const double ground_e = sky.options.albedo * sky.budget.global_horizontal;
  ASSERT_NEAR(ground_e, 0.2 * kPi, 1e-9);
  const ReferenceResult iso = compute_reference_flux(s.mesh, {}, sky, occ, reference_options(4096, ReferenceGround::kIsotropic));
  EXPECT_NEAR(iso.ground_radiance, ground_e / kPi, 1e-15);
  EXPECT_NEAR(iso.leaves[0].ground_w, ground_e * area, 4 * iso.leaves[0].ground_se_w);
  EXPECT_GT(iso.leaves[0].ground_se_w, 0.0);
  const ReferenceResult one = compute_reference_flux(s.mesh, {}, sky, occ, reference_options(4096, ReferenceGround::kSingleLight));
  EXPECT_NEAR(one.leaves[0].ground_w, ground_e * std::cos(beta) * area, 1e-12) << "a delta, shadow-tested exactly";
  EXPECT_EQ(one.leaves[0].ground_se_w, 0.0);
  // The sky part does not depend on the ground rule (same streams, same samples above).
  EXPECT_EQ(one.leaves[0].sky_w, iso.leaves[0].sky_w);
}

TEST(ReferenceFlux, LeafUnderALowWideRoofGetsAlmostNothingFromTheSky) {
  SceneBuilder s;
  s.add_square({0, 0, 0}, 0.1, "leaf");
  s.add_square({0, 0, 0.002}, 1.0, "roof");
  const std::vector<uint8_t> receiver = {1, 1, 0, 0};
  const BruteForceOccluder occ(s.mesh);
  const ReferenceResult r =
      compute_reference_flux(s.mesh, receiver, uniform_relative_sky(), occ, reference_options(4096, ReferenceGround::kNone));
  ASSERT_EQ(r.leaves.size(), 1u) << "the roof casts shadow but is not scored";
  // Only elevations below atan(0.002 / 0.45) ≈ 0.25° pass under the roof: ~2e-5 of π.
  EXPECT_LT(r.leaves[0].sky_w, 1e-3 * kPi * 0.01);
  EXPECT_EQ(r.triangles[2].total_w(), 0.0);
}

TEST(ReferenceFlux, LeafInsideAClosedBoxGetsExactlyZero) {
  SceneBuilder s;
  s.add_square({0, 0, 0}, 0.1, "leaf");
  const double h = 0.5;
  const Vec3 v[8] = {{-h, -h, -h}, {h, -h, -h}, {h, h, -h}, {-h, h, -h}, {-h, -h, h}, {h, -h, h}, {h, h, h}, {-h, h, h}};
  const int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  for (const auto& f : faces) s.add_patch(v[f[0]], v[f[1]] - v[f[0]], v[f[3]] - v[f[0]], 1, "box");
  std::vector<uint8_t> receiver(s.mesh.triangle_count(), 0);
  receiver[0] = receiver[1] = 1;
  const EmbreeScene scene(s.mesh);
  for (ReferenceGround g : {ReferenceGround::kIsotropic, ReferenceGround::kSingleLight}) {
    const ReferenceResult r = compute_reference_flux(s.mesh, receiver, clear_summer_sky(4), scene, reference_options(1024, g));
    EXPECT_EQ(r.leaves[0].flux_w, 0.0);
    EXPECT_EQ(r.leaves[0].se_w, 0.0);
    EXPECT_EQ(r.leaves[0].relative_se(), 0.0);
    EXPECT_GT(r.rays, 2u * 2u * 1024u) << "sky, sun and ground rays were all cast";
  }
}

// `leaves` tilted leaves scattered in a 1 m × 1 m × 0.7 m box, not touching each
// other, each a k × k grid of quads, then (with `probe`) one more leaf below all of
// them, so that nothing can come between it and the ground. Returns the leaf normals.
std::vector<Vec3> random_scene(SceneBuilder& s, int leaves, int k, bool probe = false) {
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> centres, normals;
  const auto add = [&](const Vec3& c, double beta, double azimuth, double w, double l) {
    const Vec3 n = direction_from_zenith_azimuth(beta, azimuth);
    const Vec3 e1 = glm::normalize(glm::cross(Vec3{0, 0, 1}, n) + Vec3{1e-9, 0, 0});
    const Vec3 e2 = glm::cross(n, e1);
    s.add_patch(c - 0.5 * w * e1 - 0.5 * l * e2, w * e1, l * e2, k, "leaf_" + std::to_string(centres.size()));
    centres.push_back(c);
    normals.push_back(glm::normalize(glm::cross(e1, e2)));
  };
  while (static_cast<int>(centres.size()) < leaves) {
    const Vec3 c{u(gen) - 0.5, u(gen) - 0.5, 0.1 + 0.7 * u(gen)};
    bool clear = true;
    for (const Vec3& o : centres) clear &= glm::length(o - c) > 0.17;  // bounding spheres apart
    if (!clear) continue;
    const double beta = deg_to_rad(80.0) * u(gen), azimuth = kTwoPi * u(gen);
    const double w = 0.06 + 0.04 * u(gen), l = 0.08 + 0.04 * u(gen);
    add(c, beta, azimuth, w, l);
  }
  if (probe) add({0.05, -0.1, -0.2}, deg_to_rad(60.0), deg_to_rad(200.0), 0.1, 0.1);
  return normals;
}

// Largest |discretized − reference| / s.e. over the leaves, for one flux component.
template <typename Scored, typename Ref>
double worst_z(const std::vector<LeafFlux>& disc, const ReferenceResult& ref, Scored scored, Ref reference) {
  double worst = 0.0;
  for (std::size_t l = 0; l < disc.size(); ++l) {
    const auto [value, se] = reference(ref.leaves[l]);
    const double diff = std::abs(scored(disc[l]) - value);
    worst = std::max(worst, diff == 0.0 ? 0.0 : diff / se);
  }
  return worst;
}

TEST(ReferenceFlux, AgreesWithTheDiscretizedIntegratorOnARandomScene) {
  SceneBuilder s;
  random_scene(s, 50, 2, true);
  const EmbreeScene scene(s.mesh);
  const Sky sky = clear_summer_sky(4096);
  ASSERT_EQ(sky.budget.sun_lights, 1);
  FluxOptions fo;
  fo.samples = 16;
  const std::vector<LeafFlux> disc = leaf_fluxes(s.mesh, compute_flux(s.mesh, {}, sky.lights, scene, fo), {});
  // N = 512 gives per-leaf standard errors of ~0.3–1.3 %: the integrator's own
  // point-sampling error at m = 16 (~1 % on a partly sunlit leaf of 8 triangles; see
  // the next test) must fit in 4 of them, so a much finer reference would fail on
  // the integrator's error, not on the sky's.
  const ReferenceResult ref =
      compute_reference_flux(s.mesh, {}, sky, scene, reference_options(512, ReferenceGround::kSingleLight));
  ASSERT_EQ(disc.size(), ref.leaves.size());
  double worst = 0.0;
  for (std::size_t l = 0; l < disc.size(); ++l) {
    const LeafReference& r = ref.leaves[l];
    worst = std::max(worst, std::abs(disc[l].flux_w - r.flux_w) / r.se_w);
    EXPECT_GT(r.se_w, 0.0);
    EXPECT_LT(std::abs(disc[l].flux_w - r.flux_w), 4.0 * r.se_w)
        << r.name << ": discretized " << disc[l].flux_w << " W, reference " << r.flux_w << " ± " << r.se_w << " W";
  }
  std::printf("worst |z| %.2f over %zu leaves; largest relative s.e. %.2f %%\n", worst, disc.size(),
              100 * ref.max_relative_se);
}

TEST(ReferenceFlux, IntegratorSamplePointsConvergeToTheReference) {
  // The sun and the ground light are the same parallel lights on both sides, so what
  // is left is how the triangle is sampled: the integrator's m stratified points
  // against uniform random points. With m = 1024 it must agree within the reference's
  // much smaller errors; m = 16 is visibly further off.
  SceneBuilder s;
  random_scene(s, 50, 2, true);
  const EmbreeScene scene(s.mesh);
  const Sky sky = clear_summer_sky(4);
  std::vector<Light> deltas;
  for (const Light& l : sky.lights)
    if (l.kind != LightKind::kSky) deltas.push_back(l);
  ASSERT_EQ(deltas.size(), 2u);
  SkyRadiance none;  // no diffuse sky: the reference sees the deltas alone
  Sky only = sky;
  only.radiance = none;
  const ReferenceResult ref =
      compute_reference_flux(s.mesh, {}, only, scene, reference_options(4096, ReferenceGround::kSingleLight));
  const auto sun = [](const LeafReference& r) { return std::pair{r.sun_w, r.sun_se_w}; };
  const auto ground = [](const LeafReference& r) { return std::pair{r.ground_w, r.ground_se_w}; };
  double previous = 1e9;
  for (int m : {16, 1024}) {
    FluxOptions fo;
    fo.samples = m;
    const std::vector<LeafFlux> disc = leaf_fluxes(s.mesh, compute_flux(s.mesh, {}, deltas, scene, fo), {});
    const double z_sun = worst_z(disc, ref, [](const LeafFlux& f) { return f.flux_sun_w; }, sun);
    const double z_ground = worst_z(disc, ref, [](const LeafFlux& f) { return f.flux_ground_w; }, ground);
    std::printf("m = %d: worst |z| sun %.2f, ground light %.2f (N = 4096)\n", m, z_sun, z_ground);
    if (m == 1024) {
      EXPECT_LT(z_sun, 4.0);
      EXPECT_LT(z_ground, 4.0);
    }
    EXPECT_LT(std::max(z_sun, z_ground), previous);
    previous = std::max(z_sun, z_ground);
    for (std::size_t l = 0; l < disc.size(); ++l) EXPECT_EQ(ref.leaves[l].sky_w, 0.0);
  }
}

TEST(ReferenceFlux, IsotropicGroundMinusTheSingleLightIsTheViewFactorDifference) {
  // For a leaf nothing lies below, the isotropic ground gives each face
  // b·E_h·(1 − cos β)/2 and the single upward light b·E_h·max(0, −cos β) (β of the
  // back face = π − β): b·E_h·A·(1 − |cos β|) over both faces.
  SceneBuilder s;
  const std::vector<Vec3> normals = random_scene(s, 50, 2, true);
  const EmbreeScene scene(s.mesh);
  const Sky sky = clear_summer_sky(4096);
  FluxOptions fo;
  fo.samples = 16;
  const std::vector<LeafFlux> disc = leaf_fluxes(s.mesh, compute_flux(s.mesh, {}, sky.lights, scene, fo), {});
  const ReferenceResult iso =
      compute_reference_flux(s.mesh, {}, sky, scene, reference_options(2048, ReferenceGround::kIsotropic));
  const double ground_e = sky.options.albedo * sky.budget.global_horizontal;
  int checked = 0;
  for (std::size_t l = 0; l < disc.size(); ++l) {
    double top = -1e9, lowest_other = 1e9;
    for (std::size_t t = 0; t < s.mesh.triangle_count(); ++t)
      for (int c = 0; c < 3; ++c) {
        const double z = s.mesh.corner(t, c).z;
        if (s.mesh.triangle_leaf[t] == l) top = std::max(top, z);
        else lowest_other = std::min(lowest_other, z);
      }
    if (lowest_other < top) continue;  // something may come between it and the ground
    ++checked;
    const double cb = normals[l].z, a = iso.leaves[l].triangle_area_m2;
    const double both_faces = (1 - cb) / 2 - std::max(0.0, -cb) + (1 + cb) / 2 - std::max(0.0, cb);
    EXPECT_NEAR(iso.leaves[l].ground_w - disc[l].flux_ground_w, ground_e * a * both_faces, 4 * iso.leaves[l].ground_se_w)
        << iso.leaves[l].name;
    EXPECT_NEAR(disc[l].flux_ground_w, ground_e * a * std::abs(cb), 1e-12) << "the probe sees the ground light unshaded";
  }
  EXPECT_EQ(checked, 1) << "the probe leaf";
}

std::vector<uint64_t> bits(const ReferenceResult& r) {
  std::vector<uint64_t> out;
  for (const TriangleReference& t : r.triangles)
    for (double v : {t.front_w, t.back_w, t.front_se_w, t.back_se_w, t.sky_w, t.sun_w, t.ground_w}) {
      uint64_t b;
      std::memcpy(&b, &v, sizeof b);
      out.push_back(b);
    }
  return out;
}

TEST(ReferenceFlux, DeterministicForASeedWhateverTheThreadCount) {
  SceneBuilder s;
  random_scene(s, 20, 2);
  const EmbreeScene scene(s.mesh);
  const Sky sky = clear_summer_sky(4);
  const ReferenceOptions o = reference_options(64, ReferenceGround::kIsotropic);
  std::vector<uint64_t> one, two;
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
    one = bits(compute_reference_flux(s.mesh, {}, sky, scene, o));
  }
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
    two = bits(compute_reference_flux(s.mesh, {}, sky, scene, o));
  }
  EXPECT_EQ(one, two);
  EXPECT_EQ(bits(compute_reference_flux(s.mesh, {}, sky, scene, o)), one);
  ReferenceOptions other = o;
  other.seed = 2;
  EXPECT_NE(bits(compute_reference_flux(s.mesh, {}, sky, scene, other)), one);
}

TEST(ReferenceFlux, AdaptiveDoublingReachesTheTargetAndContinuesTheStreams) {
  SceneBuilder s;
  random_scene(s, 20, 1);
  const EmbreeScene scene(s.mesh);
  const Sky sky = clear_summer_sky(4);
  ReferenceOptions o = reference_options(16, ReferenceGround::kIsotropic);
  o.target_relative_se = 0.01;
  const ReferenceResult r = compute_reference_flux(s.mesh, {}, sky, scene, o);
  EXPECT_TRUE(r.converged);
  EXPECT_GT(r.rounds, 2);
  EXPECT_LT(r.max_relative_se, 0.01);
  for (const LeafReference& l : r.leaves) EXPECT_LT(l.relative_se(), 0.01) << l.name;
  // A leaf doubled to 16·2^j samples holds exactly what one round of that many gives.
  const int n = r.triangles[0].samples_per_side;
  EXPECT_GT(n, 16);
  const ReferenceResult fixed = compute_reference_flux(s.mesh, {}, sky, scene, reference_options(n, ReferenceGround::kIsotropic));
  EXPECT_EQ(fixed.triangles[0].front_w, r.triangles[0].front_w);
  EXPECT_EQ(fixed.triangles[0].back_se_w, r.triangles[0].back_se_w);
}

TEST(ReferenceFlux, FrontOnlyAndBadOptions) {
  SceneBuilder s;
  s.add_tilted({0, 0, 0}, 0.1, deg_to_rad(30.0), "tilted");
  const BruteForceOccluder occ(s.mesh);
  ReferenceOptions o = reference_options(128, ReferenceGround::kNone);
  o.sides = Sides::kFront;
  const ReferenceResult r = compute_reference_flux(s.mesh, {}, uniform_relative_sky(), occ, o);
  EXPECT_EQ(r.leaves[0].back_w, 0.0);
  EXPECT_GT(r.leaves[0].front_w, 0.0);
  EXPECT_EQ(r.samples, 2u * 128u);
  for (auto bad : {+[](ReferenceOptions& x) { x.samples_per_side = 1; }, +[](ReferenceOptions& x) { x.max_samples_per_side = 8; },
                   +[](ReferenceOptions& x) { x.target_relative_se = -0.1; }, +[](ReferenceOptions& x) { x.adaptive_floor = 2; },
                   +[](ReferenceOptions& x) { x.ray_offset_m = NAN; }}) {
    ReferenceOptions b = reference_options(128, ReferenceGround::kNone);
    bad(b);
    EXPECT_THROW(compute_reference_flux(s.mesh, {}, uniform_relative_sky(), occ, b), InputError);
  }
  EXPECT_EQ(parse_reference_ground("single-light"), ReferenceGround::kSingleLight);
  EXPECT_THROW(parse_reference_ground("flat"), InputError);
}

}  // namespace
}  // namespace skyleaf
