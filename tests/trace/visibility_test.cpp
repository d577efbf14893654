// Embree back end against the double-precision brute force, plus the contract's corner
// cases: t_far, origins on a surface, scenes far from the world origin, empty scenes,
// and the Morton order that makes ray batches coherent.
#include "skyleaf/trace/brute_force_occluder.h"
#include "skyleaf/core/error.h"
#include "skyleaf/core/morton_order.h"
#include "skyleaf/trace/visibility.h"

#include <gtest/gtest.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <vector>

namespace skyleaf {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

const std::vector<OcclusionMode> kAllModes = {OcclusionMode::kSingle,   OcclusionMode::kPacket4,
                                              OcclusionMode::kPacket8,  OcclusionMode::kPacket16,
                                              OcclusionMode::kStream,   OcclusionMode::kStreamCoherent};

void add_triangle(Mesh& mesh, const Vec3& a, const Vec3& b, const Vec3& c) {
  const auto base = static_cast<uint32_t>(mesh.positions.size());
  mesh.positions.insert(mesh.positions.end(), {a, b, c});
  mesh.triangles.push_back({base, base + 1, base + 2});
  mesh.triangle_leaf.push_back(0);
  mesh.triangle_source_face.push_back(static_cast<uint32_t>(mesh.triangles.size() - 1));
}

/// Unit square [0,1]² at height z, split along its diagonal (0,0)–(1,1).
Mesh square_at(double z) {
  Mesh mesh;
  mesh.positions = {{0, 0, z}, {1, 0, z}, {1, 1, z}, {0, 1, z}};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  mesh.triangle_leaf = {0, 0};
  mesh.triangle_source_face = {0, 1};
  mesh.leaves = {Leaf{"square", -1, true}};
  return mesh;
}

Vec3 random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  for (;;) {
    const Vec3 v{n(rng), n(rng), n(rng)};
    const double len = glm::length(v);
    if (len > 1e-6) return v / len;
  }
}

/// A few hundred random triangles in the unit box: a third spanning the box (large,
/// crossing each other), the rest small (≤ 0.1), so rays see both kinds.
Mesh random_scene(std::mt19937_64& rng, int triangles) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Mesh mesh;
  for (int t = 0; t < triangles; ++t) {
    const Vec3 a{u(rng), u(rng), u(rng)};
    if (t % 3 == 0) {
      add_triangle(mesh, a, {u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)});
    } else {
      add_triangle(mesh, a, a + 0.1 * Vec3{u(rng), u(rng), u(rng)}, a + 0.1 * Vec3{u(rng), u(rng), u(rng)});
    }
  }
  mesh.leaves = {Leaf{"random", -1, true}};
  return mesh;
}

Mesh translated(Mesh mesh, const Vec3& by) {
  for (Vec3& p : mesh.positions) p += by;
  return mesh;
}

std::vector<uint8_t> query(const VisibilityQuery& q, const std::vector<Vec3>& origins, const Vec3& dir,
                           double t_far) {
  std::vector<uint8_t> out(origins.size(), 7);  // 7: "not written", caught by the checks below
  q.occluded(origins.data(), origins.size(), dir, t_far, out.data());
  return out;
}

uint8_t query1(const VisibilityQuery& q, const Vec3& origin, const Vec3& dir, double t_far = kInf) {
  return query(q, {origin}, dir, t_far)[0];
}

// ---- Geometry for classifying disagreements as grazing -----------------------------

Vec3 closest_on_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

/// Distance between segments [p0,p1] and [q0,q1] (Ericson, Real-Time Collision
/// Detection §5.1.9).
double segment_segment_distance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = glm::dot(d1, d1), e = glm::dot(d2, d2), f = glm::dot(d2, r);
  double s = 0.0, t = 0.0;
  if (a <= 0.0 && e <= 0.0) return glm::length(r);
  if (a <= 0.0) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = glm::dot(d1, r);
    if (e <= 0.0) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = glm::dot(d1, d2);
      const double denom = a * e - b * b;
      s = denom > 0.0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return glm::length((p0 + s * d1) - (q0 + t * d2));
}

/// Distance from p to the (filled) triangle abc.
double point_triangle_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = glm::cross(b - a, c - a);
  const double n2 = glm::dot(n, n);
  if (n2 > 0.0) {
    const Vec3 q = p - glm::dot(p - a, n) / n2 * n;  // projection onto the plane
    const bool inside = glm::dot(glm::cross(b - a, q - a), n) >= 0.0 && glm::dot(glm::cross(c - b, q - b), n) >= 0.0 &&
                        glm::dot(glm::cross(a - c, q - c), n) >= 0.0;
    if (inside) return glm::length(p - q);
  }
  return std::min({glm::length(p - closest_on_segment(p, a, b)), glm::length(p - closest_on_segment(p, b, c)),
                   glm::length(p - closest_on_segment(p, c, a))});
}

/// Whether moving the segment by `tol` could change its answer: it passes within tol of
/// an edge of some triangle, or one of its ends lies within tol of a triangle.
bool grazes(const Mesh& mesh, const Vec3& origin, const Vec3& dir, double t_far, double tol) {
  const Vec3 end = origin + std::min(t_far, 1e3) * dir;  // 1e3 × |dir| is far outside every test scene
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const Vec3 &a = mesh.corner(t, 0), &b = mesh.corner(t, 1), &c = mesh.corner(t, 2);
    if (segment_segment_distance(origin, end, a, b) < tol || segment_segment_distance(origin, end, b, c) < tol ||
        segment_segment_distance(origin, end, c, a) < tol) {
      return true;
    }
    if (point_triangle_distance(origin, a, b, c) < tol) return true;
    if (t_far < 1e3 && point_triangle_distance(end, a, b, c) < tol) return true;
  }
  return false;
}

class EmbreeModeTest : public ::testing::TestWithParam<OcclusionMode> {
 protected:
  EmbreeScene scene_of(const Mesh& mesh) const {
    EmbreeSceneOptions options;
    options.mode = GetParam();
    return EmbreeScene(mesh, options);
  }
};

std::string mode_test_name(const ::testing::TestParamInfo<OcclusionMode>& info) {
  return occlusion_mode_name(info.param);
}

// ---- Agreement with the brute force ------------------------------------------------

TEST_P(EmbreeModeTest, RandomScenesAgreeWithBruteForceExceptGrazingRays) {
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> u(-0.2, 1.2);
  std::uniform_real_distribution<double> tf(0.05, 1.5);
  std::size_t rays = 0, occluded = 0, disagreements = 0, grazing_disagreements = 0;
  for (int scene_index = 0; scene_index < 4; ++scene_index) {
    const Mesh mesh = random_scene(rng, 300);
    const EmbreeScene embree = scene_of(mesh);
    const BruteForceOccluder brute(mesh);
    for (int d = 0; d < 12; ++d) {
      const Vec3 dir = random_unit(rng) * (d % 3 == 0 ? 2.5 : 1.0);  // some non-unit directions
      const double t_far = d % 2 == 0 ? kInf : tf(rng);
      // 1001: not a multiple of any packet or stream block, so tails are exercised.
      std::vector<Vec3> origins(1001);
      for (Vec3& o : origins) o = {u(rng), u(rng), u(rng)};
      const std::vector<uint8_t> got = query(embree, origins, dir, t_far);
      const std::vector<uint8_t> want = query(brute, origins, dir, t_far);
      for (std::size_t i = 0; i < origins.size(); ++i) {
        ASSERT_LE(got[i], 1) << "entry " << i << " not written";
        ++rays;
        occluded += want[i];
        if (got[i] != want[i]) {
          ++disagreements;
          if (grazes(mesh, origins[i], dir, t_far, 1e-6)) ++grazing_disagreements;
        }
      }
    }
  }
  std::cout << "[ info     ] " << occlusion_mode_name(GetParam()) << ": " << disagreements << " disagreements ("
            << grazing_disagreements << " grazing) in " << rays << " rays\n";
  // The scenes are dense enough that both answers are common.
  EXPECT_GT(occluded, rays / 5);
  EXPECT_LT(occluded, rays * 4 / 5);
  // Every disagreement must be a ray grazing an edge (or ending on a triangle) within
  // 1e-6; float rounding of a unit-box scene is ~1e-7, so there are at most a handful.
  EXPECT_EQ(disagreements, grazing_disagreements);
  EXPECT_LE(disagreements, 3u);
}

TEST_P(EmbreeModeTest, ConcurrentChunksGiveTheSerialAnswer) {
  std::mt19937_64 rng(7);
  const Mesh mesh = random_scene(rng, 300);
  const EmbreeScene embree = scene_of(mesh);
  std::uniform_real_distribution<double> u(-0.2, 1.2);
  std::vector<Vec3> origins(50000);
  for (Vec3& o : origins) o = {u(rng), u(rng), u(rng)};
  const Vec3 dir = random_unit(rng);
  const std::vector<uint8_t> serial = query(embree, origins, dir, kInf);
  std::vector<uint8_t> parallel(origins.size(), 7);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, origins.size(), 777), [&](const tbb::blocked_range<std::size_t>& r) {
    embree.occluded(origins.data() + r.begin(), r.size(), dir, kInf, parallel.data() + r.begin());
  });
  EXPECT_EQ(serial, parallel);
}

// ---- Simple geometry -----------------------------------------------------------------

TEST_P(EmbreeModeTest, OpaqueSquareBlocksTheZenithButNotASlantedRayThatMissesIt) {
  const Mesh mesh = square_at(1.0);
  const EmbreeScene embree = scene_of(mesh);
  const BruteForceOccluder brute(mesh);
  const Vec3 below{0.5, 0.6, 0.0};
  const Vec3 zenith{0, 0, 1};
  const Vec3 slanted = glm::normalize(Vec3{1.0, 0.0, 1.0});  // reaches z = 1 at x = 1.5
  for (const VisibilityQuery* q : {static_cast<const VisibilityQuery*>(&embree), static_cast<const VisibilityQuery*>(&brute)}) {
    SCOPED_TRACE(q->name());
    EXPECT_EQ(query1(*q, below, zenith), 1);
    EXPECT_EQ(query1(*q, below, slanted), 0);
    EXPECT_EQ(query1(*q, below, -zenith), 0);  // away from the square
    EXPECT_EQ(query1(*q, {0.5, 0.5, 2.0}, -zenith), 1);  // from above: back faces occlude too
    EXPECT_EQ(query1(*q, {0.3, 0.3, 0.0}, zenith), 1);   // exactly on the shared diagonal
  }
}

TEST_P(EmbreeModeTest, OccludersBeyondTFarDoNotCount) {
  const Mesh mesh = square_at(1.0);
  const EmbreeScene embree = scene_of(mesh);
  const BruteForceOccluder brute(mesh);
  const Vec3 below{0.4, 0.7, 0.0};
  for (const VisibilityQuery* q : {static_cast<const VisibilityQuery*>(&embree), static_cast<const VisibilityQuery*>(&brute)}) {
    SCOPED_TRACE(q->name());
    EXPECT_EQ(query1(*q, below, {0, 0, 1}, 0.5), 0);
    EXPECT_EQ(query1(*q, below, {0, 0, 1}, 0.999), 0);
    EXPECT_EQ(query1(*q, below, {0, 0, 1}, 1.001), 1);
    EXPECT_EQ(query1(*q, below, {0, 0, 1}, 2.0), 1);
    // t counts multiples of |direction|: the square is at t = 0.25 along (0,0,4).
    EXPECT_EQ(query1(*q, below, {0, 0, 4}, 0.2), 0);
    EXPECT_EQ(query1(*q, below, {0, 0, 4}, 0.3), 1);
  }
  EXPECT_EQ(query1(brute, below, {0, 0, 1}, 1.0), 1);  // the interval is closed at t_far
}

TEST_P(EmbreeModeTest, FarFromTheWorldOriginAnswersAsNearIt) {
  const Vec3 far{1e4, -1e4, 50.0};
  std::mt19937_64 rng(99);
  Mesh near_mesh = random_scene(rng, 300);
  // A 1 mm leaf fragment at (0.5, 0.5, 1.05): at 10 km from the origin a float step is
  // ~1 mm, so without the recentring this triangle would collapse or move by its size.
  add_triangle(near_mesh, {0.5, 0.5, 1.05}, {0.501, 0.5, 1.05}, {0.5, 0.501, 1.05});
  const Mesh far_mesh = translated(near_mesh, far);
  const EmbreeScene near_scene = scene_of(near_mesh);
  const EmbreeScene far_scene = scene_of(far_mesh);
  const BruteForceOccluder far_brute(far_mesh);

  std::uniform_real_distribution<double> u(-0.2, 1.2);
  std::size_t differ = 0, rays = 0;
  for (int d = 0; d < 8; ++d) {
    const Vec3 dir = random_unit(rng);
    std::vector<Vec3> near_origins(1000), far_origins(1000);
    for (std::size_t i = 0; i < near_origins.size(); ++i) {
      near_origins[i] = {u(rng), u(rng), u(rng)};
      far_origins[i] = near_origins[i] + far;
    }
    const auto a = query(near_scene, near_origins, dir, kInf);
    const auto b = query(far_scene, far_origins, dir, kInf);
    const auto c = query(far_brute, far_origins, dir, kInf);
    for (std::size_t i = 0; i < a.size(); ++i, ++rays) {
      if (a[i] != b[i] || b[i] != c[i]) {
        ++differ;
        EXPECT_TRUE(grazes(near_mesh, near_origins[i], dir, kInf, 1e-6)) << "ray " << i << " of direction " << d;
      }
    }
  }
  EXPECT_LE(differ, 3u) << "of " << rays;

  // Just above every other triangle, straight up: only the 1 mm fragment is in the way.
  const Vec3 up{0, 0, 1};
  for (const Vec3& offset : {Vec3{0.0}, far}) {
    const EmbreeScene& scene = offset == far ? far_scene : near_scene;
    SCOPED_TRACE(offset == far ? "far" : "near");
    EXPECT_EQ(query1(scene, offset + Vec3{0.5002, 0.5002, 1.04}, up), 1);   // under its middle
    EXPECT_EQ(query1(scene, offset + Vec3{0.5008, 0.5008, 1.04}, up), 0);   // 0.4 mm past its hypotenuse
    EXPECT_EQ(query1(scene, offset + Vec3{0.4997, 0.5002, 1.04}, up), 0);   // 0.3 mm past its left edge
    EXPECT_EQ(query1(scene, offset + Vec3{0.5002, 0.5002, 1.051}, up), 0);  // 1 mm above it
  }
}

// ---- Origins on a surface: why the integrator offsets them --------------------------

TEST_P(EmbreeModeTest, OriginExactlyOnAnAxisAlignedTriangleIsNotOccludedByIt) {
  // tnear = 0 and Embree accepts only t > tnear: a hit at exactly t = 0 does not count.
  // With the triangle in a coordinate plane every value involved is exact in float, so
  // this holds for every direction, even toward the back face.
  const Mesh mesh = square_at(0.0);
  const EmbreeScene embree = scene_of(mesh);
  const BruteForceOccluder brute(mesh);
  std::mt19937_64 rng(5);
  for (int i = 0; i < 64; ++i) {
    const Vec3 dir = random_unit(rng);
    EXPECT_EQ(query1(embree, {0.25, 0.5, 0.0}, dir), 0) << "direction " << i;
    EXPECT_EQ(query1(brute, {0.25, 0.5, 0.0}, dir), 0) << "direction " << i;
  }
}

TEST_P(EmbreeModeTest, OriginsOnTiltedLeavesNeedTheNormalOffset) {
  // Origins at the centroids of tilted leaves (the integrator's sample points are on
  // the leaf) round off the leaf plane, so with tnear = 0 about half the rays toward the
  // lit side hit their own leaf; the same happens in double precision. That is measured
  // and documented here rather than hidden behind a t_near epsilon: the integrator
  // lifts origins off the leaf along the normal by 1e-6 × the scene's bounding radius,
  // and with that lift no ray hits its own leaf (float rounding of the scene is
  // ~6e-8 × its size; 1e-8 × radius still lets ~3 % through, 1e-7 × radius none).
  std::mt19937_64 rng(11);
  Mesh mesh;
  for (int i = 0; i < 2000; ++i) {
    // Leaves 5 m apart in a 250 m × 200 m field: only a leaf itself can be in the way,
    // and the scene is large enough for float rounding to matter (radius ≈ 157 m).
    const Vec3 centre{5.0 * (i % 50), 5.0 * (i / 50), 1.0};
    const Vec3 n = random_unit(rng);
    const Vec3 t1 = glm::normalize(glm::cross(n, std::abs(n.z) < 0.9 ? Vec3{0, 0, 1} : Vec3{1, 0, 0}));
    const Vec3 t2 = glm::cross(n, t1);
    add_triangle(mesh, centre + 0.05 * t1, centre + 0.05 * (-0.5 * t1 + 0.866 * t2), centre + 0.05 * (-0.5 * t1 - 0.866 * t2));
  }
  const EmbreeScene embree = scene_of(mesh);
  const BruteForceOccluder brute(mesh);
  const double lift = 1e-6 * mesh_bounds(mesh).radius();
  std::size_t on_leaf_embree = 0, on_leaf_brute = 0, lifted_embree = 0, lifted_brute = 0;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const Vec3 centroid = (mesh.corner(t, 0) + mesh.corner(t, 1) + mesh.corner(t, 2)) / 3.0;
    const Vec3 n = triangle_normal(mesh, t);
    Vec3 dir = random_unit(rng);
    if (glm::dot(dir, n) < 0.0) dir = -dir;  // toward the lit side, as the integrator casts
    on_leaf_embree += query1(embree, centroid, dir);
    on_leaf_brute += query1(brute, centroid, dir);
    lifted_embree += query1(embree, centroid + lift * n, dir);
    lifted_brute += query1(brute, centroid + lift * n, dir);
  }
  EXPECT_EQ(lifted_embree, 0u);
  EXPECT_EQ(lifted_brute, 0u);
  const double n = static_cast<double>(mesh.triangle_count());
  EXPECT_GT(on_leaf_embree, 0.3 * n);
  EXPECT_LT(on_leaf_embree, 0.7 * n);
  EXPECT_GT(on_leaf_brute, 0.3 * n);
  EXPECT_LT(on_leaf_brute, 0.7 * n);
  std::cout << "[ info     ] " << occlusion_mode_name(GetParam()) << ": rays from on-leaf origins hitting their own leaf: "
            << on_leaf_embree << " of " << mesh.triangle_count() << " (brute force " << on_leaf_brute << ")\n";
}

// ---- Watertightness ------------------------------------------------------------------

/// A 64 × 64 grid of quads (two triangles each) over [0,1]², gently curved so that it is
/// not planar.
Mesh tessellated_surface(int n) {
  Mesh mesh;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = static_cast<double>(i) / n, y = static_cast<double>(j) / n;
      mesh.positions.push_back({x, y, 1.0 + 0.05 * std::sin(3.0 * x) * std::cos(2.0 * y)});
    }
  const auto vid = [n](int i, int j) { return static_cast<uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      mesh.triangles.push_back({vid(i, j), vid(i + 1, j), vid(i + 1, j + 1)});
      mesh.triangles.push_back({vid(i, j), vid(i + 1, j + 1), vid(i, j + 1)});
    }
  return mesh;
}

/// Slanted rays from z = 0 that would cross the surface at `targets`.
std::size_t leaks(const EmbreeScene& scene, const std::vector<Vec3>& targets) {
  std::size_t count = 0;
  for (const Vec3& dir : {glm::normalize(Vec3{0.1, 0.05, 1.0}), glm::normalize(Vec3{-0.2, 0.3, 1.0})}) {
    std::vector<Vec3> origins;
    for (const Vec3& target : targets) origins.push_back(target - dir * (target.z / dir.z));
    const auto got = query(scene, origins, dir, kInf);
    count += static_cast<std::size_t>(std::count(got.begin(), got.end(), 0));
  }
  return count;
}

/// Points of the surface exactly on a shared edge (midpoints of horizontal, vertical
/// and diagonal edges) and exactly at the shared (interior) vertices.
void exact_targets(const Mesh& mesh, int n, std::vector<Vec3>& edge_points, std::vector<Vec3>& vertices) {
  for (int j = 1; j < 2 * n; ++j)
    for (int i = 1; i < 2 * n; ++i) {
      const Vec3& a = mesh.positions[static_cast<std::size_t>((j / 2) * (n + 1) + i / 2)];
      const Vec3& b = mesh.positions[static_cast<std::size_t>(((j + 1) / 2) * (n + 1) + (i + 1) / 2)];
      (i % 2 == 0 && j % 2 == 0 ? vertices : edge_points).push_back(0.5 * (a + b));
    }
}

TEST_P(EmbreeModeTest, RobustSceneLetsNoLightThroughSharedEdges) {
  // Rays aimed exactly at shared edges (midpoints of the horizontal, vertical and
  // diagonal edges) and shared vertices. With RTC_SCENE_FLAG_ROBUST no edge lets a ray
  // through; Embree 3 still has tiny cracks at vertices (a known limitation, see
  // embree issue #188), measured here at < 0.5 % of exact vertex hits.
  const int n = 64;
  const Mesh mesh = tessellated_surface(n);
  std::vector<Vec3> edge_points, vertices;
  exact_targets(mesh, n, edge_points, vertices);
  EmbreeSceneOptions options;
  options.mode = GetParam();
  options.robust = true;
  const EmbreeScene robust(mesh, options);
  EXPECT_EQ(leaks(robust, edge_points), 0u) << "of " << 2 * edge_points.size();
  EXPECT_LE(leaks(robust, vertices), 2 * vertices.size() / 200) << "of " << 2 * vertices.size();
}

TEST_P(EmbreeModeTest, DefaultSceneLeaksOnlyAtExactEdgeHits) {
  // Without the robust flag, rays aimed exactly at an edge or vertex do slip through
  // (here 6 % of exact edge hits and 18 % of exact vertex hits), but such rays are a
  // set of measure zero: of rays at random points of the surface about one in 2 million
  // leaks. That is the trade for ~25 % more rays per second, and why the default is
  // not robust.
  const int n = 64;
  const Mesh mesh = tessellated_surface(n);
  const EmbreeScene scene = scene_of(mesh);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0.01, 0.99);
  std::vector<Vec3> random_points(100000);
  for (Vec3& p : random_points) {
    p = {u(rng), u(rng), 0.0};
    p.z = 1.0 + 0.05 * std::sin(3.0 * p.x) * std::cos(2.0 * p.y);  // on (or within 1e-4 of) the surface
  }
  const std::size_t leaked = leaks(scene, random_points);
  EXPECT_LE(leaked, 2u) << "of " << 2 * random_points.size();
  std::vector<Vec3> edge_points, vertices;
  exact_targets(mesh, n, edge_points, vertices);
  std::cout << "[ info     ] " << occlusion_mode_name(GetParam()) << ": leaked " << leaked << " of "
            << 2 * random_points.size() << " rays at random points, " << leaks(scene, edge_points) << " of "
            << 2 * edge_points.size() << " at exact edge points, " << leaks(scene, vertices) << " of "
            << 2 * vertices.size() << " at exact vertices\n";
}

// ---- Edge cases ----------------------------------------------------------------------

TEST_P(EmbreeModeTest, EmptySceneOccludesNothing) {
  Mesh empty;
  Mesh points_only;
  points_only.positions = {{0, 0, 0}, {1, 1, 1}};
  for (const Mesh* mesh : {&empty, &points_only}) {
    const EmbreeScene embree = scene_of(*mesh);
    const BruteForceOccluder brute(*mesh);
    const std::vector<Vec3> origins(37, Vec3{0.5});
    for (const auto& got : {query(embree, origins, {0, 0, 1}, kInf), query(brute, origins, {0, 0, 1}, kInf)}) {
      EXPECT_EQ(std::count(got.begin(), got.end(), 0), 37);
    }
    EXPECT_EQ(embree.triangle_count(), 0u);
  }
}

TEST_P(EmbreeModeTest, DegenerateTrianglesNeverOcclude) {
  Mesh mesh;
  add_triangle(mesh, {0, 0, 1}, {1, 1, 1}, {2, 2, 1});   // collinear
  add_triangle(mesh, {0.5, 0.5, 1}, {0.5, 0.5, 1}, {0.5, 0.5, 1});  // a point
  const EmbreeScene embree = scene_of(mesh);
  EXPECT_EQ(query1(embree, {0.5, 0.5, 0}, {0, 0, 1}), 0);
  EXPECT_EQ(query1(embree, {1, 1, 0}, {0, 0, 1}), 0);
}

TEST_P(EmbreeModeTest, ZeroRaysWriteNothing) {
  const EmbreeScene embree = scene_of(square_at(1.0));
  uint8_t sentinel = 9;
  embree.occluded(nullptr, 0, {0, 0, 1}, kInf, &sentinel);
  EXPECT_EQ(sentinel, 9);
}

INSTANTIATE_TEST_SUITE_P(AllModes, EmbreeModeTest, ::testing::ValuesIn(kAllModes), mode_test_name);

TEST(EmbreeScene, EveryBuildQualityAndTheRobustFlagAgreeWithTheBruteForce) {
  std::mt19937_64 rng(29);
  const Mesh mesh = random_scene(rng, 300);
  const BruteForceOccluder brute(mesh);
  std::uniform_real_distribution<double> u(-0.2, 1.2);
  std::vector<Vec3> origins(3000);
  for (Vec3& o : origins) o = {u(rng), u(rng), u(rng)};
  const Vec3 dir = random_unit(rng);
  const auto want = query(brute, origins, dir, kInf);
  for (BvhQuality quality : {BvhQuality::kLow, BvhQuality::kMedium, BvhQuality::kHigh}) {
    for (bool robust : {false, true}) {
      EmbreeSceneOptions options;
      options.quality = quality;
      options.robust = robust;
      const auto got = query(EmbreeScene(mesh, options), origins, dir, kInf);
      std::size_t differ = 0;
      for (std::size_t i = 0; i < got.size(); ++i) {
        if (got[i] != want[i]) {
          ++differ;
          EXPECT_TRUE(grazes(mesh, origins[i], dir, kInf, 1e-6));
        }
      }
      EXPECT_LE(differ, 2u) << "quality " << static_cast<int>(quality) << " robust " << robust;
    }
  }
}

TEST(EmbreeScene, ReportsBuildStatisticsAndName) {
  std::mt19937_64 rng(1);
  const EmbreeScene scene(random_scene(rng, 1000));
  EXPECT_EQ(scene.triangle_count(), 1000u);
  EXPECT_GE(scene.build_seconds(), 0.0);
  // At least the float vertex and index buffers (3000 × 12 + 1000 × 12 bytes).
  EXPECT_GE(scene.memory_bytes(), 48000u);
  EXPECT_GE(scene.peak_memory_bytes(), scene.memory_bytes());
  EXPECT_EQ(std::string(scene.name()), std::string("embree/") + occlusion_mode_name(scene.mode()));
}

TEST(EmbreeScene, ModeCanBeChangedAndTheSceneMoved) {
  EmbreeScene a(square_at(1.0));
  a.set_mode(OcclusionMode::kPacket8);
  EXPECT_EQ(a.mode(), OcclusionMode::kPacket8);
  EXPECT_STREQ(a.name(), "embree/packet8");
  EmbreeScene b(std::move(a));
  EXPECT_EQ(query1(b, {0.5, 0.5, 0}, {0, 0, 1}), 1);
  EXPECT_DOUBLE_EQ(b.origin_shift().z, 1.0);
}

TEST(EmbreeScene, RejectsBadMeshes) {
  Mesh bad_index = square_at(1.0);
  bad_index.triangles[1][2] = 4;
  EXPECT_THROW(EmbreeScene{bad_index}, InputError);
  EXPECT_THROW(BruteForceOccluder{bad_index}, InputError);
  Mesh nan_vertex = square_at(1.0);
  nan_vertex.positions[2].y = std::nan("");
  EXPECT_THROW(EmbreeScene{nan_vertex}, InputError);
}

// ---- Morton order ----------------------------------------------------------------------

TEST(MortonOrder, IsAPermutation) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-3.0, 8.0);
  std::vector<Vec3> points(10000);
  for (Vec3& p : points) p = {u(rng), u(rng), 0.1 * u(rng)};
  points[5] = points[6];  // a duplicate
  std::vector<uint32_t> order = morton_order(points);
  ASSERT_EQ(order.size(), points.size());
  std::sort(order.begin(), order.end());
  for (uint32_t i = 0; i < order.size(); ++i) ASSERT_EQ(order[i], i);
  EXPECT_TRUE(morton_order({}).empty());
}

TEST(MortonOrder, SortsCubeCornersXFastestThenYThenZ) {
  // Corner k of the cube has x = bit 0, y = bit 1, z = bit 2 of k; given shuffled, the
  // Z curve visits them in the order k = 0 … 7.
  std::vector<Vec3> corners;
  const std::vector<int> shuffled = {5, 2, 7, 0, 3, 6, 1, 4};
  for (int k : shuffled) corners.push_back({k & 1, (k >> 1) & 1, (k >> 2) & 1});
  const std::vector<uint32_t> order = morton_order(corners);
  std::vector<int> visited;
  for (uint32_t i : order) visited.push_back(shuffled[i]);
  EXPECT_EQ(visited, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
}

TEST(MortonOrder, SortsAFourByFourGridAlongTheZCurve) {
  // 2-D (z = 0, a flat axis quantises to 0): the classic Z of a 4 × 4 grid.
  std::vector<Vec3> points;
  for (int y = 3; y >= 0; --y)
    for (int x = 3; x >= 0; --x) points.push_back({x, y, 0});
  std::vector<std::pair<int, int>> visited;
  for (uint32_t i : morton_order(points)) visited.push_back({static_cast<int>(points[i].x), static_cast<int>(points[i].y)});
  const std::vector<std::pair<int, int>> want = {{0, 0}, {1, 0}, {0, 1}, {1, 1}, {2, 0}, {3, 0}, {2, 1}, {3, 1},
                                                 {0, 2}, {1, 2}, {0, 3}, {1, 3}, {2, 2}, {3, 2}, {2, 3}, {3, 3}};
  EXPECT_EQ(visited, want);
}

TEST(MortonOrder, EqualPointsKeepTheirInputOrderAndCodesInterleave) {
  EXPECT_EQ(morton_order({Vec3{1.0}, Vec3{1.0}, Vec3{1.0}}), (std::vector<uint32_t>{0, 1, 2}));
  const Vec3 lo{0.0}, hi{1.0};
  EXPECT_EQ(morton_code({0, 0, 0}, lo, hi), 0u);
  EXPECT_EQ(morton_code({1, 1, 1}, lo, hi), (uint64_t{1} << 63) - 1);  // all 63 bits set
  EXPECT_EQ(morton_code({1, 0, 0}, lo, hi), 0x1249249249249249ull);    // x: every third bit from 0
  EXPECT_EQ(morton_code({0, 1, 0}, lo, hi), 0x1249249249249249ull << 1);
  EXPECT_EQ(morton_code({-5, 0.5, 9}, lo, hi), morton_code({0, 0.5, 1}, lo, hi));  // clamped onto the box
}

TEST(MortonOrder, MakesNeighboursInTheListNeighboursInSpace) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  std::vector<Vec3> points(20000);
  for (Vec3& p : points) p = {u(rng), u(rng), 0.2 * u(rng)};
  auto mean_step = [&](const std::vector<uint32_t>& order) {
    double sum = 0.0;
    for (std::size_t k = 1; k < order.size(); ++k) sum += glm::length(points[order[k]] - points[order[k - 1]]);
    return sum / static_cast<double>(order.size() - 1);
  };
  std::vector<uint32_t> identity(points.size());
  std::iota(identity.begin(), identity.end(), 0u);
  // Random order steps ~5 m; along the curve ~2× the mean spacing (≈ 0.2 m) with
  // occasional jumps between octants.
  EXPECT_LT(mean_step(morton_order(points)), 0.15 * mean_step(identity));
}

}  // namespace
}  // namespace skyleaf
