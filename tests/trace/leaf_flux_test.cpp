#include "skyleaf/trace/leaf_flux.h"

#include "skyleaf/trace/brute_force_occluder.h"
#include "skyleaf/core/error.h"
#include "skyleaf/score/leaf_table.h"
#include "skyleaf/sky/sky.h"
#include "skyleaf/trace/triangle_samples.h"
#include "skyleaf/trace/visibility.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

namespace skyleaf {
namespace {

// Builds meshes in code: each add_* call appends one leaf.
struct SceneBuilder {
  Mesh mesh;
  uint32_t add_quad(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const std::string& name) {
    const uint32_t base = static_cast<uint32_t>(mesh.positions.size());
    mesh.positions.insert(mesh.positions.end(), {a, b, c, d});
    const uint32_t leaf = static_cast<uint32_t>(mesh.leaves.size());
    mesh.leaves.push_back({name, -1, true});
    for (const std::array<uint32_t, 3>& t : {std::array<uint32_t, 3>{base, base + 1, base + 2},
                                             std::array<uint32_t, 3>{base, base + 2, base + 3}}) {
      mesh.triangles.push_back(t);
      mesh.triangle_leaf.push_back(leaf);
      mesh.triangle_source_face.push_back(static_cast<uint32_t>(mesh.triangle_source_face.size()));
    }
    return leaf;
  }
  // `count` squares of half-side r, random centres in [−1, 1]² × [0, 1], random planes.
  void add_random_quads(std::mt19937_64& rng, int count, double r) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int i = 0; i < count; ++i) {
      const Vec3 c{u(rng), u(rng), 0.5 * u(rng) + 0.5};
      const Vec3 a = glm::normalize(Vec3{u(rng), u(rng), u(rng)}), b = glm::normalize(Vec3{u(rng), u(rng), u(rng)});
      add_quad(c - r * a - r * b, c + r * a - r * b, c + r * a + r * b, c - r * a + r * b, "leaf_" + std::to_string(i));
    }
  }
  // A horizontal square of side s centred at c, front face up.
  uint32_t add_square(const Vec3& c, double s, const std::string& name) {
    const double h = 0.5 * s;
    return add_quad(c + Vec3{-h, -h, 0}, c + Vec3{h, -h, 0}, c + Vec3{h, h, 0}, c + Vec3{-h, h, 0}, name);
  }
};

std::vector<Light> uniform_sky(int p) {
  SkyConditions c;
  c.model = parse_sky_model("uniform");
  c.relative = true;
  DiscretizeOptions o;
  o.lights = p;
  o.ground = GroundRule::kNone;
  return make_sky(c, o).lights;
}

// A CIE overcast-type sky (cie:12) with a sun 0.6 rad from the zenith, p sky lights.
Sky sunny_cie_sky(int p, double sun_azimuth_rad) {
  SkyConditions c;
  c.model = parse_sky_model("cie:12");
  c.timing = SunTiming::kFixed;
  c.sun_zenith_rad = 0.6;
  c.sun_azimuth_rad = sun_azimuth_rad;
  c.dhi_w_m2 = 120.0;
  c.dni_w_m2 = 700.0;
  DiscretizeOptions o;
  o.lights = p;
  return make_sky(c, o);
}

double lights_horizontal(const std::vector<Light>& lights) { return horizontal_irradiance(lights, LightKind::kSky); }

TEST(LeafFlux, UnshadedHorizontalLeafReceivesPiLA) {
  SceneBuilder s;
  s.add_square({0, 0, 0}, 0.1, "leaf");
  const std::vector<Light> sky = uniform_sky(256);
  const BruteForceOccluder occ(s.mesh);
  const FluxResult r = compute_flux(s.mesh, {}, sky, occ, {});
  const double flux = r.triangles[0].total_w() + r.triangles[1].total_w();
  // Exactly the lights' horizontal irradiance × area, which is π·L to 1e-9.
  EXPECT_NEAR(flux, lights_horizontal(sky) * 0.01, 1e-14);
  EXPECT_NEAR(flux, kPi * 0.01, 1e-9 * kPi * 0.01);
  EXPECT_EQ(r.triangles[0].back_w, 0.0);
}

TEST(LeafFlux, TiltedLeafReceivesTheViewFactorShare) {
  // A plane tilted by β sees (1 + cos β)/2 of a uniform sky on its upper face and
  // (1 − cos β)/2 on its lower face. Faces cut by the plane's horizon make the error,
  // which falls as p grows.
  const double beta = deg_to_rad(40.0);
  SceneBuilder s;
  const double h = 0.05, c = std::cos(beta) * h, z = std::sin(beta) * h;
  s.add_quad({-c, -h, -z}, {c, -h, z}, {c, h, z}, {-c, h, -z}, "tilted");
  const BruteForceOccluder occ(s.mesh);
  double previous = 1.0;
  for (int p : {64, 1024, 16384}) {
    const FluxResult r = compute_flux(s.mesh, {}, uniform_sky(p), occ, {});
    const double area = 4 * h * h;
    const double front = (r.triangles[0].front_w + r.triangles[1].front_w) / area;
    const double back = (r.triangles[0].back_w + r.triangles[1].back_w) / area;
    const double err = std::abs(front / (kPi * (1 + std::cos(beta)) / 2) - 1);
    EXPECT_LT(err, p == 64 ? 2e-2 : p == 1024 ? 3e-3 : 5e-4) << "p = " << p;
    EXPECT_LT(err, previous) << "error must fall with p";
    previous = err;
    const double back_err = std::abs(back / (kPi * (1 - std::cos(beta)) / 2) - 1);
    EXPECT_LT(back_err, p == 64 ? 0.1 : p == 1024 ? 1e-2 : 1e-3) << "p = " << p;
    EXPECT_NEAR(front + back, kPi, (p == 64 ? 2e-2 : p == 1024 ? 2e-3 : 1e-4) * kPi) << "p = " << p;
  }
}

TEST(LeafFlux, OpaqueSquareAboveBlocksTheZenithSun) {
  SceneBuilder s;
  s.add_square({0, 0, 0}, 0.02, "leaf");
  s.mesh.leaves[0].receiver = true;
  s.add_square({0, 0, 0.5}, 0.5, "roof");
  const std::vector<Light> sun = {{0, LightKind::kSun, {0, 0, 1}, 1000.0, kSunDiskSolidAngleSr}};
  const std::vector<uint8_t> receiver = {1, 1, 0, 0};
  for (int m : {1, 4, 16}) {
    FluxOptions o;
    o.samples = m;
    const FluxResult r = compute_flux(s.mesh, receiver, sun, BruteForceOccluder(s.mesh), o);
    EXPECT_EQ(r.triangles[0].sun_w + r.triangles[1].sun_w, 0.0);
    EXPECT_EQ(r.triangles[0].sun_seen_w_m2, 0.0);
    EXPECT_EQ(r.triangles[2].total_w(), 0.0) << "a non-receiver casts shadow but is not scored";
  }
  // A slanted sun that misses the roof reaches the leaf fully.
  const Vec3 slanted = glm::normalize(Vec3{1, 0, 0.5});
  const std::vector<Light> low = {{0, LightKind::kSun, slanted, 1000.0, kSunDiskSolidAngleSr}};
  const FluxResult r = compute_flux(s.mesh, receiver, low, BruteForceOccluder(s.mesh), {});
  EXPECT_NEAR(r.triangles[0].sun_w + r.triangles[1].sun_w, 1000.0 * slanted.z * 0.02 * 0.02, 1e-12);
  EXPECT_DOUBLE_EQ(r.triangles[0].sun_seen_w_m2, 1000.0);
}

TEST(LeafFlux, LeafInsideAClosedBoxReceivesNothing) {
  SceneBuilder s;
  s.add_square({0, 0, 0}, 0.1, "leaf");
  const double h = 0.5;
  const Vec3 v[8] = {{-h, -h, -h}, {h, -h, -h}, {h, h, -h}, {-h, h, -h}, {-h, -h, h}, {h, -h, h}, {h, h, h}, {-h, h, h}};
  const int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  for (const auto& f : faces) s.add_quad(v[f[0]], v[f[1]], v[f[2]], v[f[3]], "box");
  std::vector<uint8_t> receiver(s.mesh.triangle_count(), 0);
  receiver[0] = receiver[1] = 1;
  SkyConditions c;
  c.timing = SunTiming::kFixed;
  c.sun_zenith_rad = 0.5;
  c.dhi_w_m2 = 100.0;
  c.dni_w_m2 = 800.0;
  const Sky sky = make_sky(c, DiscretizeOptions{});
  const FluxResult r = compute_flux(s.mesh, receiver, sky.lights, BruteForceOccluder(s.mesh), {});
  EXPECT_EQ(r.triangles[0].total_w() + r.triangles[1].total_w(), 0.0);
  EXPECT_GT(r.rays, 0u);
}

TEST(LeafFlux, SymmetricSceneGivesSymmetricLeaves) {
  // Two leaves mirrored east–west under a sky symmetric about the north–south plane.
  SceneBuilder s;
  s.add_square({-0.3, 0, 0}, 0.1, "west");
  s.add_square({0.3, 0, 0}, 0.1, "east");
  s.add_square({0, 0, 0.2}, 0.3, "middle");
  SkyConditions c;
  c.model = parse_sky_model("cie:12");
  c.relative = true;
  c.sun_zenith_rad = deg_to_rad(35.0);
  c.sun_azimuth_rad = kPi;  // due south
  DiscretizeOptions o;
  o.lights = 1024;
  o.ground = GroundRule::kNone;
  const Sky sky = make_sky(c, o);
  const FluxResult r = compute_flux(s.mesh, {}, sky.lights, BruteForceOccluder(s.mesh), {});
  const std::vector<LeafFlux> leaves = leaf_fluxes(s.mesh, r, {});
  ASSERT_EQ(leaves.size(), 3u);
  EXPECT_NEAR(leaves[0].flux_w, leaves[1].flux_w, 2e-3 * leaves[0].flux_w);
  EXPECT_LT(leaves[0].flux_w, 0.99 * 0.01 * sky.budget.lights_horizontal) << "the middle leaf shades";
}

TEST(LeafFlux, EmbreeAgreesWithBruteForceOnRandomScenes) {
  std::mt19937_64 rng(11);
  for (int scene = 0; scene < 3; ++scene) {
    SceneBuilder s;
    s.add_random_quads(rng, 150, 0.08);
    const Sky sky = sunny_cie_sky(64, 2.0);
    FluxOptions fo;
    fo.samples = 4;
    const FluxResult brute = compute_flux(s.mesh, {}, sky.lights, BruteForceOccluder(s.mesh), fo);
    const FluxResult embree = compute_flux(s.mesh, {}, sky.lights, EmbreeScene(s.mesh), fo);
    EXPECT_EQ(brute.rays, embree.rays);
    double total = 0.0, diff = 0.0;
    for (std::size_t t = 0; t < s.mesh.triangle_count(); ++t) {
      total += brute.triangles[t].total_w();
      diff += std::abs(brute.triangles[t].total_w() - embree.triangles[t].total_w());
    }
    EXPECT_LT(diff, 1e-6 * total) << "scene " << scene << ": Σ|Δ| " << diff << " of " << total;
  }
}

TEST(LeafFlux, OneSidedSkipsLightsBehindAndCountsThem) {
  SceneBuilder s;
  s.add_square({0, 0, 0}, 0.1, "leaf");
  std::vector<Light> lights = uniform_sky(64);
  lights.push_back({1000, LightKind::kGround, {0, 0, -1}, 50.0, kTwoPi});
  FluxOptions front;
  front.sides = Sides::kFront;
  const FluxResult one = compute_flux(s.mesh, {}, lights, BruteForceOccluder(s.mesh), front);
  const FluxResult two = compute_flux(s.mesh, {}, lights, BruteForceOccluder(s.mesh), {});
  EXPECT_EQ(one.triangles[0].ground_w, 0.0);
  EXPECT_NEAR(two.triangles[0].ground_w, 50.0 * 0.005, 1e-12);
  EXPECT_EQ(one.pairs_skipped, 2u);
  EXPECT_EQ(two.rays, one.rays + 2u);
}

// The tiled loop must give, bit for bit, what the definition gives: every triangle's
// sums in light order, one shadow ray per sample. The reference here casts one ray per
// call in triangle order; the tiled loop runs with tiles of 1, 7 (a ragged tail) and
// 64 receivers (the floor for 320 receivers), and reports progress in light units.
TEST(LeafFlux, TiledLoopEqualsOneRayAtATimeBitForBit) {
  std::mt19937_64 rng(5);
  SceneBuilder s;
  s.add_random_quads(rng, 160, 0.1);
  const std::vector<Light> lights = sunny_cie_sky(16, 0.0).lights;
  const BruteForceOccluder occ(s.mesh);
  const int m = 4;
  const double offset = 1e-5;

  std::vector<TriangleFlux> want(s.mesh.triangle_count());
  uint64_t want_rays = 0;
  for (const Light& l : lights) {
    for (std::size_t t = 0; t < s.mesh.triangle_count(); ++t) {
      const Vec3 n = triangle_normal(s.mesh, t);
      const double cosine = glm::dot(n, l.direction);
      if (cosine == 0.0) continue;
      std::vector<Vec3> samples;
      append_triangle_samples(s.mesh.corner(t, 0), s.mesh.corner(t, 1), s.mesh.corner(t, 2), m, samples);
      int escaped = 0;
      for (const Vec3& p : samples) {
        const Vec3 origin = p + (cosine < 0.0 ? -offset : offset) * n;
        uint8_t hit = 0;
        occ.occluded(&origin, 1, l.direction, std::numeric_limits<double>::infinity(), &hit);
        escaped += !hit;
        ++want_rays;
      }
      if (escaped == 0) continue;
      const double visible = static_cast<double>(escaped) / m;
      const double flux = l.excitance * visible * std::abs(cosine) * triangle_area(s.mesh, t);
      TriangleFlux& f = want[t];
      (cosine < 0.0 ? f.back_w : f.front_w) += flux;
      if (l.kind == LightKind::kSun) {
        f.sun_w += flux;
        f.sun_seen_w_m2 += l.excitance * visible;
      } else if (l.kind == LightKind::kSky) {
        f.sky_w += flux;
      } else {
        f.ground_w += flux;
      }
    }
  }
  for (int tile : {1, 7, 100, 2048}) {
    FluxOptions fo;
    fo.samples = m;
    fo.ray_offset_m = offset;
    fo.chunk_triangles = tile;
    std::size_t last_done = 0, calls = 0;
    const FluxResult got = compute_flux(s.mesh, {}, lights, occ, fo, [&](std::size_t done, std::size_t total) {
      EXPECT_EQ(total, lights.size());
      EXPECT_GE(done, last_done);
      last_done = done;
      ++calls;
    });
    EXPECT_EQ(last_done, lights.size());
    EXPECT_GE(calls, 1u);
    EXPECT_EQ(got.rays, want_rays) << "tile " << tile;
    for (std::size_t t = 0; t < want.size(); ++t) {
      const TriangleFlux &g = got.triangles[t], &w = want[t];
      ASSERT_EQ(g.front_w, w.front_w) << "tile " << tile << " triangle " << t;
      ASSERT_EQ(g.back_w, w.back_w) << "tile " << tile << " triangle " << t;
      ASSERT_EQ(g.sun_w, w.sun_w) << "tile " << tile << " triangle " << t;
      ASSERT_EQ(g.sky_w, w.sky_w) << "tile " << tile << " triangle " << t;
      ASSERT_EQ(g.ground_w, w.ground_w) << "tile " << tile << " triangle " << t;
      ASSERT_EQ(g.sun_seen_w_m2, w.sun_seen_w_m2) << "tile " << tile << " triangle " << t;
    }
  }
}

TEST(LeafFlux, RejectsSampleCountsThatAreNotSquares) {
  SceneBuilder s;
  s.add_square({0, 0, 0}, 0.1, "leaf");
  FluxOptions o;
  o.samples = 3;
  EXPECT_THROW(compute_flux(s.mesh, {}, uniform_sky(16), BruteForceOccluder(s.mesh), o), InputError);
}

// "No ray that cannot change the answer" (issue #5): every skipped ray is counted.
TEST(RayCulling, LightsThatCarryNothingCastNoRays) {
  SceneBuilder s;
  s.add_square({0, 0, 0}, 0.1, "leaf");
  std::vector<Light> lights = uniform_sky(16);
  const FluxResult base = compute_flux(s.mesh, {}, lights, BruteForceOccluder(s.mesh), {});
  for (Light l : uniform_sky(16)) {
    l.excitance = 0.0;  // as a lights file may hold: night faces, a dark sector
    lights.push_back(l);
  }
  const FluxResult more = compute_flux(s.mesh, {}, lights, BruteForceOccluder(s.mesh), {});
  EXPECT_EQ(more.rays, base.rays);
  EXPECT_EQ(more.triangles[0].total_w(), base.triangles[0].total_w());
}

TEST(RayCulling, NoGroundLightWithoutAlbedoAndNoSunLightAtNight) {
  SkyConditions c;
  c.model = parse_sky_model("cie:12");
  c.timing = SunTiming::kInstant;
  c.at = parse_utc_time("2026-06-21T10:00Z");
  DiscretizeOptions o;
  o.lights = 64;
  o.albedo = 0.0;
  const auto count = [](const std::vector<Light>& lights, LightKind kind) {
    return std::count_if(lights.begin(), lights.end(), [&](const Light& l) { return l.kind == kind; });
  };
  const Sky day = make_sky(c, o);
  EXPECT_EQ(count(day.lights, LightKind::kGround), 0);
  EXPECT_EQ(count(day.lights, LightKind::kSun), 1);
  o.albedo = 0.2;
  EXPECT_EQ(count(make_sky(c, o).lights, LightKind::kGround), 1);
  c.at = parse_utc_time("2026-06-21T23:30Z");  // the sun is down at 52° N
  const Sky night = make_sky(c, o);
  EXPECT_TRUE(night.lights.empty()) << night.lights.size() << " lights at night";
}

TEST(RayCulling, OneSidedReceiversFacingUpCastNoGroundRays) {
  // Every receiver faces up: the ground light (from below) cannot reach a front face,
  // so not one ray goes to it; each sky light above casts m rays per triangle.
  SceneBuilder s;
  s.add_square({0, 0, 0}, 0.1, "a");
  s.add_square({0.3, 0, 0.2}, 0.1, "b");
  std::vector<Light> lights = uniform_sky(64);
  lights.push_back({1000, LightKind::kGround, {0, 0, -1}, 40.0, kTwoPi});
  FluxOptions front;
  front.sides = Sides::kFront;
  front.samples = 4;
  const FluxResult r = compute_flux(s.mesh, {}, lights, BruteForceOccluder(s.mesh), front);
  std::size_t above = 0;
  for (const Light& l : lights) above += l.direction.z > 0.0;
  EXPECT_EQ(r.rays, 4u * 4u * above);
  EXPECT_EQ(r.pairs_skipped, 4u * (lights.size() - above));
  for (const TriangleFlux& t : r.triangles) EXPECT_EQ(t.ground_w, 0.0);
}

TEST(RayCulling, NonReceiversAndZeroAreaTrianglesCastNoRays) {
  SceneBuilder s;
  s.add_square({0, 0, 0}, 0.1, "receiver");
  s.add_square({0, 0, 0.5}, 0.1, "shade");
  s.add_quad({1, 1, 1}, {1, 1, 1}, {1, 1, 1}, {1, 1, 1}, "point");  // zero area
  const std::vector<Light> lights = uniform_sky(16);
  const std::vector<uint8_t> receiver{1, 1, 0, 0, 1, 1};
  const FluxResult r = compute_flux(s.mesh, receiver, lights, BruteForceOccluder(s.mesh), {});
  EXPECT_EQ(r.rays, 2u * lights.size());  // two triangles, each light on one side
  for (std::size_t t = 2; t < 6; ++t) EXPECT_EQ(r.triangles[t].total_w(), 0.0) << t;
}

}  // namespace
}  // namespace skyleaf
