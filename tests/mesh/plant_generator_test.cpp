// The procedural plants: determinism, counts and sizes, mesh validity (finite, non-
// degenerate, consistent leaves, front faces up, stems closed and leaves open), the
// canopy's triangle target, analytic leaf areas, and the bundled OBJ files.
#include "skyleaf/core/error.h"
#include "skyleaf/mesh/mesh_io.h"
#include "skyleaf/mesh/plant_generator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace skyleaf {
namespace {

/// Checks everything every generated mesh promises.
void expect_valid(const Mesh& m, const std::string& what) {
  SCOPED_TRACE(what);
  const std::size_t nt = m.triangle_count();
  ASSERT_GT(nt, 0u);
  ASSERT_EQ(m.triangle_leaf.size(), nt);
  ASSERT_EQ(m.triangle_source_face.size(), nt);
  for (const Vec3& p : m.positions) {
    ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
    ASSERT_GE(p.z, -1e-9);
  }
  std::vector<std::size_t> per_leaf(m.leaves.size(), 0);
  uint32_t previous_leaf = 0;
  for (std::size_t t = 0; t < nt; ++t) {
    for (uint32_t v : m.triangles[t]) ASSERT_LT(v, m.positions.size());
    ASSERT_LT(m.triangle_leaf[t], m.leaves.size());
    ASSERT_GE(m.triangle_leaf[t], previous_leaf) << "organs not contiguous at triangle " << t;
    previous_leaf = m.triangle_leaf[t];
    ++per_leaf[m.triangle_leaf[t]];
    ASSERT_EQ(m.triangle_source_face[t], t);
    ASSERT_GT(triangle_area(m, t), 1e-10) << "triangle " << t;
  }
  std::set<std::string> names;
  const std::regex receivers("leaf.*");
  for (std::size_t l = 0; l < m.leaves.size(); ++l) {
    EXPECT_TRUE(names.insert(m.leaves[l].name).second) << "duplicate " << m.leaves[l].name;
    EXPECT_GT(per_leaf[l], 0u) << m.leaves[l].name;
    EXPECT_EQ(std::regex_match(m.leaves[l].name, receivers), m.leaves[l].receiver) << m.leaves[l].name;
  }
}

bool same_bits(const Mesh& a, const Mesh& b) {
  return a.positions.size() == b.positions.size() && a.triangles == b.triangles &&
         std::memcmp(a.positions.data(), b.positions.data(), a.positions.size() * sizeof(Vec3)) == 0;
}

/// Edge → number of triangles of one organ using it.
std::map<std::pair<uint32_t, uint32_t>, int> edge_uses(const Mesh& m, uint32_t leaf) {
  std::map<std::pair<uint32_t, uint32_t>, int> uses;
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    if (m.triangle_leaf[t] != leaf) continue;
    for (int c = 0; c < 3; ++c) {
      const uint32_t a = m.triangles[t][c], b = m.triangles[t][(c + 1) % 3];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  }
  return uses;
}

/// Fraction of the receivers' area whose front normal points up (n.z > 0).
double upward_area_fraction(const Mesh& m) {
  double up = 0.0, all = 0.0;
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    if (!m.leaves[m.triangle_leaf[t]].receiver) continue;
    const double a = triangle_area(m, t);
    all += a;
    if (triangle_normal(m, t).z > 0.0) up += a;
  }
  return up / all;
}

std::size_t count_receivers(const Mesh& m) { return mesh_stats(m).receiver_leaves; }

TEST(PlantGenerator, RosetteDefaults) {
  const Mesh m = make_rosette(RosetteParams{});
  expect_valid(m, "rosette");
  const MeshStats s = mesh_stats(m);
  EXPECT_EQ(s.receiver_leaves, 16u);
  EXPECT_EQ(s.leaves, 32u);  // + petioles
  EXPECT_GE(s.triangles, 300u);
  EXPECT_LE(s.triangles, 5000u);
  EXPECT_EQ(m.leaves[1].name, "leaf_000");
  EXPECT_EQ(m.leaves[0].name, "petiole_000");
  EXPECT_FALSE(m.leaves[0].receiver);
  EXPECT_NEAR(s.bounds.lo.z, 0.0, 1e-12);
  const double across = std::max(s.bounds.hi.x - s.bounds.lo.x, s.bounds.hi.y - s.bounds.lo.y);
  EXPECT_GE(across, 0.12);
  EXPECT_LE(across, 0.18);
  EXPECT_LE(s.bounds.hi.z, 0.06);
  EXPECT_GT(upward_area_fraction(m), 0.99);
}

TEST(PlantGenerator, MaizeDefaults) {
  const Mesh m = make_maize_like(MaizeParams{});
  expect_valid(m, "maize");
  const MeshStats s = mesh_stats(m);
  EXPECT_EQ(s.receiver_leaves, 12u);
  EXPECT_EQ(s.leaves, 13u);
  EXPECT_EQ(m.leaves[0].name, "stem");
  EXPECT_GE(s.triangles, 10000u);
  EXPECT_LE(s.triangles, 20000u);
  EXPECT_NEAR(s.bounds.lo.z, 0.0, 1e-12);
  EXPECT_GE(s.bounds.hi.z, 1.5);
  EXPECT_LE(s.bounds.hi.z, 2.0);
  EXPECT_GT(upward_area_fraction(m), 0.9);
  // Distichous: the horizontal centroid of each leaf is on the other side of the stem
  // from the previous leaf's.
  std::vector<Vec3> centroid(m.leaves.size(), Vec3{0.0});
  for (std::size_t t = 0; t < m.triangle_count(); ++t)
    centroid[m.triangle_leaf[t]] += triangle_area(m, t) * (m.corner(t, 0) + m.corner(t, 1) + m.corner(t, 2));
  for (std::size_t l = 2; l < m.leaves.size(); ++l) {
    const Vec3 a{centroid[l - 1].x, centroid[l - 1].y, 0.0}, b{centroid[l].x, centroid[l].y, 0.0};
    EXPECT_LT(glm::dot(glm::normalize(a), glm::normalize(b)), -0.8) << m.leaves[l].name;
  }
}

TEST(PlantGenerator, ShrubDefaults) {
  const Mesh m = make_shrub(ShrubParams{});
  expect_valid(m, "shrub");
  const MeshStats s = mesh_stats(m);
  EXPECT_GE(s.receiver_leaves, 300u);
  EXPECT_LE(s.receiver_leaves, 800u);
  EXPECT_GE(s.triangles, 20000u);
  EXPECT_LE(s.triangles, 50000u);
  EXPECT_EQ(m.leaves[0].name, "branch_000");
  EXPECT_NEAR(s.bounds.lo.z, 0.0, 1e-12);
  EXPECT_GE(s.bounds.hi.z, 0.7);
  EXPECT_LE(s.bounds.hi.z, 0.9);
  EXPECT_LE(s.bounds.hi.x - s.bounds.lo.x, 1.2);
  EXPECT_LE(s.bounds.hi.y - s.bounds.lo.y, 1.2);
  EXPECT_GT(upward_area_fraction(m), 0.999);
}

// The numbers data/plants/README.md gives for the bundled plants.
TEST(PlantGenerator, DefaultCountsAndAreasAsDocumented) {
  const MeshStats r = mesh_stats(make_rosette(RosetteParams{}));
  const MeshStats z = mesh_stats(make_maize_like(MaizeParams{}));
  const MeshStats b = mesh_stats(make_shrub(ShrubParams{}));
  EXPECT_EQ(r.triangles, 2592u);
  EXPECT_EQ(z.triangles, 15068u);
  EXPECT_EQ(b.triangles, 34260u);
  EXPECT_EQ(b.leaves, 741u);
  EXPECT_EQ(b.receiver_leaves, 540u);
  EXPECT_NEAR(r.receiver_area, 0.0100015, 1e-6);
  EXPECT_NEAR(z.receiver_area, 0.465683, 1e-5);
  EXPECT_NEAR(b.receiver_area, 0.524983, 1e-5);
}

TEST(PlantGenerator, SameSeedSameBitsOtherSeedOtherPlant) {
  RosetteParams r;
  MaizeParams z;
  ShrubParams b;
  CanopyParams c;
  c.target_triangles = 20000;
  EXPECT_TRUE(same_bits(make_rosette(r), make_rosette(r)));
  EXPECT_TRUE(same_bits(make_maize_like(z), make_maize_like(z)));
  EXPECT_TRUE(same_bits(make_shrub(b), make_shrub(b)));
  EXPECT_TRUE(same_bits(make_canopy(c), make_canopy(c)));
  const Mesh r1 = make_rosette(r), z1 = make_maize_like(z), b1 = make_shrub(b), c1 = make_canopy(c);
  r.seed = z.seed = b.seed = c.seed = 2;
  EXPECT_FALSE(same_bits(r1, make_rosette(r)));
  EXPECT_FALSE(same_bits(z1, make_maize_like(z)));
  EXPECT_FALSE(same_bits(b1, make_shrub(b)));
  EXPECT_FALSE(same_bits(c1, make_canopy(c)));
  c.kind = CanopyParams::Kind::kMaize;
  c.target_triangles = 100000;
  EXPECT_TRUE(same_bits(make_canopy(c), make_canopy(c)));
}

TEST(PlantGenerator, RosetteLeafAreaMatchesTheParametricShape) {
  for (int segments : {14, 100}) {
    RosetteParams p;
    p.size_jitter = 0.0;
    p.blade_segments = segments;
    const Mesh m = make_rosette(p);
    // Blade k: length B_k, width W_k = ratio·B_k, area W·B·∫₀¹ u√(1 − u) du / f_max.
    const double f_max = (2.0 / 3.0) * std::sqrt(1.0 / 3.0);
    double blades = 0.0, petioles = 0.0;
    for (int k = 0; k < p.leaf_count; ++k) {
      const double length = p.leaf_length * (1.0 - (1.0 - p.youngest_scale) * k / (p.leaf_count - 1.0));
      const double blade = (1.0 - p.petiole_fraction) * length;
      blades += p.blade_width_ratio * blade * blade * (4.0 / 15.0) / f_max;
      petioles += p.petiole_width * p.petiole_fraction * length;
    }
    const MeshStats s = mesh_stats(m);
    SCOPED_TRACE(segments);
    EXPECT_NEAR(s.receiver_area / blades, 1.0, segments == 14 ? 0.02 : 0.002);
    EXPECT_LE(s.receiver_area, blades);  // an inscribed polygon
    EXPECT_NEAR((s.total_area - s.receiver_area) / petioles, 1.0, 1e-3);
  }
}

TEST(PlantGenerator, ShrubAndCanopyLeavesAreInscribedEllipses) {
  // A flat leaf with S rows is the 2S-gon inscribed in its ellipse at equal parametric
  // angles: area S·sin(π/S)·(L/2)·(W/2).
  CanopyParams c;
  c.target_triangles = 50000;
  const Mesh canopy = make_canopy(c);
  const double polygon = c.leaf_segments * std::sin(kPi / c.leaf_segments) * 0.25 * c.leaf_length * c.leaf_width;
  const MeshStats cs = mesh_stats(canopy);
  EXPECT_NEAR(cs.receiver_area / (static_cast<double>(cs.receiver_leaves) * polygon), 1.0, 1e-9);

  ShrubParams b;
  b.size_jitter = 0.0;
  b.leaf_fold_deg = 0.0;  // bending a flat leaf about its width axis keeps its area
  const MeshStats bs = mesh_stats(make_shrub(b));
  const double leaf = b.leaf_segments * std::sin(kPi / b.leaf_segments) * 0.25 * b.leaf_length * b.leaf_width;
  EXPECT_NEAR(bs.receiver_area / (static_cast<double>(bs.receiver_leaves) * leaf), 1.0, 0.005);
}

TEST(PlantGenerator, CanopyHitsItsTriangleTarget) {
  for (std::size_t target : {1000u, 10007u, 123457u}) {
    CanopyParams c;
    c.target_triangles = target;
    const Mesh m = make_canopy(c);
    expect_valid(m, "canopy " + std::to_string(target));
    EXPECT_NEAR(static_cast<double>(m.triangle_count()), static_cast<double>(target), 0.05 * static_cast<double>(target));
    const MeshStats s = mesh_stats(m);
    EXPECT_GE(s.bounds.lo.z, c.canopy_bottom - 1e-12);
    EXPECT_LE(s.bounds.hi.z, c.canopy_top + 1e-12);
    EXPECT_GE(s.bounds.lo.x, -0.5 * c.plot_size_x - c.leaf_length);
    EXPECT_LE(s.bounds.hi.y, 0.5 * c.plot_size_y + c.leaf_length);
    EXPECT_GT(upward_area_fraction(m), 0.999);
  }
  using Kind = CanopyParams::Kind;
  for (Kind kind : {Kind::kLeaves, Kind::kRosette, Kind::kMaize, Kind::kShrub}) {
    CanopyParams c;
    c.kind = kind;
    const Mesh m = make_canopy(c);
    SCOPED_TRACE(static_cast<int>(kind));
    EXPECT_NEAR(static_cast<double>(m.triangle_count()), 1e6, 0.05e6);
    if (kind == Kind::kMaize) {
      expect_valid(m, "maize canopy");
      EXPECT_EQ(m.leaves[13].name, "stem_001");
      EXPECT_EQ(m.leaves[14].name, "leaf_001_000");
      EXPECT_NEAR(mesh_bounds(m).lo.z, 0.0, 1e-12);
    }
  }
}

TEST(PlantGenerator, CanopyLeafInclinationIsBounded) {
  CanopyParams c;
  c.target_triangles = 20000;
  c.max_inclination_deg = 30.0;
  const Mesh m = make_canopy(c);
  for (std::size_t t = 0; t < m.triangle_count(); ++t)
    ASSERT_GE(triangle_normal(m, t).z, std::cos(deg_to_rad(30.0)) - 1e-9);
}

TEST(PlantGenerator, StemsAndBranchesAreClosedLeavesAreOpen) {
  for (const Mesh& m : {make_maize_like(MaizeParams{}), make_rosette(RosetteParams{}), make_shrub(ShrubParams{})}) {
    for (uint32_t l = 0; l < m.leaves.size() && l < 60; ++l) {
      const auto uses = edge_uses(m, l);
      int boundary = 0;
      for (const auto& e : uses) {
        EXPECT_LE(e.second, 2) << m.leaves[l].name;
        boundary += e.second == 1;
      }
      const bool woody = m.leaves[l].name == "stem" || m.leaves[l].name.rfind("branch_", 0) == 0;
      if (woody) {
        EXPECT_EQ(boundary, 0) << m.leaves[l].name;
      } else {
        EXPECT_GT(boundary, 0) << m.leaves[l].name;
      }
    }
  }
  // The stem's walls face away from its axis.
  const Mesh maize = make_maize_like(MaizeParams{});
  for (std::size_t t = 0; t < maize.triangle_count() && maize.triangle_leaf[t] == 0; ++t) {
    const Vec3 c = (maize.corner(t, 0) + maize.corner(t, 1) + maize.corner(t, 2)) / 3.0;
    const Vec3 n = triangle_normal(maize, t);
    if (std::abs(n.z) > 0.99) {
      EXPECT_EQ(n.z > 0.0, c.z > 0.5);  // caps: the top faces up, the bottom down
    } else {
      EXPECT_GT(glm::dot(n, Vec3{c.x, c.y, 0.0}), 0.0);
    }
  }
}

TEST(PlantGenerator, OtherParametersStayValid) {
  RosetteParams r;
  r.leaf_count = 1;
  r.petiole_fraction = 0.0;
  r.curl_deg = -30.0;
  r.blade_segments = 2;
  r.blade_columns = 1;
  expect_valid(make_rosette(r), "one-leaf rosette");
  EXPECT_EQ(count_receivers(make_rosette(r)), 1u);
  MaizeParams z;
  z.leaf_count = 1;
  z.bottom_droop_deg = z.top_droop_deg = 180.0;
  z.first_leaf_height = z.last_leaf_height = 0.05;
  z.leaf_segments = 2;
  z.leaf_columns = 2;
  expect_valid(make_maize_like(z), "one-leaf maize");
  ShrubParams b;
  b.levels = 2;
  b.main_branches = 1;
  b.leaves_per_twig = 1;
  b.leaf_segments = 2;
  b.leaf_columns = 1;
  expect_valid(make_shrub(b), "minimal shrub");
}

TEST(PlantGenerator, RejectsInvalidParameters) {
  RosetteParams r;
  r.leaf_count = 0;
  EXPECT_THROW(make_rosette(r), InputError);
  MaizeParams z;
  z.leaf_columns = 9;
  EXPECT_THROW(make_maize_like(z), InputError);
  ShrubParams b;
  b.height = -1.0;
  EXPECT_THROW(make_shrub(b), InputError);
  CanopyParams c;
  c.target_triangles = 0;
  EXPECT_THROW(make_canopy(c), InputError);
  c = CanopyParams{};
  c.canopy_top = c.canopy_bottom + 0.5 * c.leaf_length;
  EXPECT_THROW(make_canopy(c), InputError);
}

// data/plants/*.obj are make_*(defaults) as written by write_obj: the same organs in the
// same order, the same triangles, positions to the 9 digits written.
TEST(PlantGenerator, BundledPlantsAreTheDefaults) {
  const std::string dir = std::string(SKYLEAF_TEST_DATA) + "/../../data/plants/";
  const std::pair<const char*, Mesh> plants[] = {{"rosette.obj", make_rosette(RosetteParams{})},
                                                 {"maize.obj", make_maize_like(MaizeParams{})},
                                                 {"shrub.obj", make_shrub(ShrubParams{})}};
  for (const auto& [file, generated] : plants) {
    SCOPED_TRACE(file);
    MeshLoadReport report;
    const Mesh loaded = load_mesh(dir + file, MeshLoadOptions{}, &report);
    EXPECT_EQ(report.skipped_degenerate, 0u);
    EXPECT_TRUE(report.groups_split_into_components.empty());
    ASSERT_EQ(loaded.leaves.size(), generated.leaves.size());
    for (std::size_t l = 0; l < loaded.leaves.size(); ++l) EXPECT_EQ(loaded.leaves[l].name, generated.leaves[l].name);
    EXPECT_TRUE(loaded.triangles == generated.triangles);
    EXPECT_TRUE(loaded.triangle_leaf == generated.triangle_leaf);
    ASSERT_EQ(loaded.positions.size(), generated.positions.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < loaded.positions.size(); ++i)
      worst = std::max(worst, glm::length(loaded.positions[i] - generated.positions[i]));
    EXPECT_LT(worst, 1e-8);
  }
}

}  // namespace
}  // namespace skyleaf
