// The periodic tile's walk through the field's columns (periodic_tile.h) and the Embree
// scene that traces it: the exact wrap count a low sun needs, rays that never wrap or
// never leave the slab, leaves reaching over the tile's edge, and bad plots.
#include "skyleaf/trace/periodic_tile.h"
#include "skyleaf/core/error.h"
#include "skyleaf/trace/visibility.h"
#include "scene_builder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace skyleaf {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Vec3 sun(double zenith_deg, double azimuth_deg) {
  return direction_from_zenith_azimuth(deg_to_rad(zenith_deg), deg_to_rad(azimuth_deg));
}

PeriodicTile tile_0_75_by_0_2(double height_m) {
  PeriodicTile t;
  t.plot_x_m = 0.75;
  t.plot_y_m = 0.2;
  t.z_top_m = height_m;
  return t;
}

uint64_t walked_cells(const PeriodicTile& tile, const Vec3& o, const Vec3& d) {
  TileWalk w(tile, o, d, kInf);
  if (!w.active()) return 0;
  uint64_t cells = 1;
  while (w.next()) ++cells;
  return cells;
}

TEST(PeriodicTile, LowSunWrapsAsOftenAsTheGeometryNeeds) {
  // From the ground at the tile's centre, an 85° sun at azimuth 30° rises 2 m over a
  // horizontal run of 2 tan 85° = 22.86 m: 11.43 m east (15.24 tiles of 0.75 m, from
  // the centre: 15 walls) and 19.80 m north (98.99 tiles of 0.2 m: 99 walls).
  const PeriodicTile tile = tile_0_75_by_0_2(2.0);
  const Vec3 d = sun(85.0, 30.0);
  const double run_m = 2.0 * std::tan(deg_to_rad(85.0));
  const double walls_x = std::floor(0.5 + run_m * d.x / std::hypot(d.x, d.y) / 0.75);
  const double walls_y = std::floor(0.5 + run_m * d.y / std::hypot(d.x, d.y) / 0.2);
  const uint64_t expected = 1 + static_cast<uint64_t>(walls_x + walls_y);
  EXPECT_EQ(expected, 1u + 15u + 99u);
  EXPECT_EQ(tile_cell_count(tile, {0, 0, 0}, d, kInf), expected);
  EXPECT_EQ(walked_cells(tile, {0, 0, 0}, d), expected);
  // The count does not depend on the ray's length unit, and a ray from above the top
  // never meets the slab.
  EXPECT_EQ(tile_cell_count(tile, {0, 0, 0}, 3.0 * d, kInf), expected);
  EXPECT_EQ(tile_cell_count(tile, {0, 0, 2.5}, d, kInf), 0u);
  // Random origins and directions: the walk and the closed-form count agree.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 2000; ++k) {
    const Vec3 o{u(rng) * 3 - 1.5, u(rng) * 3 - 1.5, u(rng) * 2.2 - 0.1};
    const Vec3 dir = sun(89.0 * u(rng), 360.0 * u(rng));
    EXPECT_EQ(walked_cells(tile, o, dir), tile_cell_count(tile, o, dir, kInf)) << k;
  }
}

TEST(PeriodicTile, RaysThatNeverWrapOrNeverLeave) {
  const PeriodicTile tile = tile_0_75_by_0_2(2.0);
  // Straight up: one column, whatever the origin's column.
  EXPECT_EQ(tile_cell_count(tile, {5.1, -3.3, 0.5}, {0, 0, 1}, kInf), 1u);
  EXPECT_EQ(walked_cells(tile, {5.1, -3.3, 0.5}, {0, 0, 1}), 1u);
  // Straight down (the ground light) leaves through the bottom.
  EXPECT_EQ(tile_cell_count(tile, {0.1, 0.05, 1.0}, {0, 0, -1}, kInf), 1u);
  // Horizontal inside the slab: never leaves, more than the cap.
  EXPECT_GT(tile_cell_count(tile, {0, 0, 1}, {1, 0.3, 0}, kInf), kMaxTileCells);
  // ... but a finite t_far ends it.
  EXPECT_EQ(tile_cell_count(tile, {0, 0, 1}, {1, 0, 0}, 1.0), 2u);
}

// A "leaf" reaching over the tile's east edge: the tile is [−0.5, 0.5]² (plot 1 × 1 about
// the centre of a floor marker), the leaf spans x ∈ [0.2, 0.8] at z = 1.
Mesh leaf_over_the_edge() {
  test::SceneBuilder s;
  s.add_patch({0.2, -0.1, 1.0}, {0.6, 0, 0}, {0, 0.2, 0}, 1, "leaf");
  s.add_patch({-0.5, -0.5, 0.0}, {0.01, 0, 0}, {0, 1.0, 0}, 1, "strip");  // makes the bounds [−0.5, 0.8]
  return s.mesh;
}

TEST(PeriodicScene, LeavesReachingOverTheEdgeShadeTheNeighbourTile) {
  const Mesh mesh = leaf_over_the_edge();
  EmbreeSceneOptions options;
  PeriodicTile tile = make_periodic_tile(mesh_bounds(mesh), PlotSize{1.0, 1.0});
  tile.centre_x_m = 0.0;  // bounds centre is 0.15: put the tile at [−0.5, 0.5]
  tile.centre_y_m = 0.0;
  options.periodic = tile;
  const EmbreeScene scene(mesh, options);
  EXPECT_FALSE(scene.bounded());
  EXPECT_GT(scene.neighbour_triangle_count(), 0u) << "the west neighbour's leaf reaches into the tile";
  // Straight up from x = −0.35: under the west neighbour's leaf (x ∈ [−0.8, −0.2]), which
  // a ray wrap alone would miss (it never leaves the tile's column).
  const std::vector<Vec3> origins = {{-0.35, 0.0, 0.5}, {0.0, 0.0, 0.5}, {0.5, 0.0, 0.5}, {-0.1, 0.0, 0.5}};
  uint8_t out[4];
  scene.occluded(origins.data(), origins.size(), {0, 0, 1}, kInf, out);
  EXPECT_EQ(out[0], 1);
  EXPECT_EQ(out[1], 0);
  EXPECT_EQ(out[2], 1);
  EXPECT_EQ(out[3], 0);

  // Against an explicit 41 × 41 field of the same mesh, for random rays from the tile.
  const EmbreeScene field(explicit_field(mesh, tile, 20, 20));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int disagree = 0, blocked = 0;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    const Vec3 o{u(rng) - 0.5, u(rng) - 0.5, 0.5};
    const Vec3 d = sun(80.0 * u(rng), 360.0 * u(rng));  // within the explicit field's reach
    uint8_t a = 0, b = 0;
    scene.occluded(&o, 1, d, kInf, &a);
    field.occluded(&o, 1, d, kInf, &b);
    disagree += a != b;
    blocked += a;
  }
  EXPECT_EQ(disagree, 0);
  EXPECT_GT(blocked, n / 10);
}

TEST(PeriodicScene, HorizontalRaysAreBlockedAndAnEmptySlabIsNot) {
  const Mesh mesh = leaf_over_the_edge();
  EmbreeSceneOptions options;
  options.periodic = make_periodic_tile(mesh_bounds(mesh), PlotSize{1.0, 1.0});
  const EmbreeScene scene(mesh, options);
  const Vec3 o{0.0, 0.3, 0.5};
  uint8_t out = 9;
  scene.occluded(&o, 1, {1, 0.1, 0}, kInf, &out);
  EXPECT_EQ(out, 1) << "a horizontal ray never leaves the canopy's slab";
  const Vec3 above{0.0, 0.0, 1.5};
  scene.occluded(&above, 1, sun(60, 10), kInf, &out);
  EXPECT_EQ(out, 0);
}

TEST(PeriodicTile, SegmentsSpanABlockOfTilesWithinTheTriangleBudget) {
  // The maize's 0.2 m × 0.75 m tile, 1.79 m high: half the height is 4.5 and 1.2 tiles.
  PeriodicTile tile = tile_0_75_by_0_2(1.79);
  std::swap(tile.plot_x_m, tile.plot_y_m);
  const TileBlock maize = segment_block(tile, 15068);
  EXPECT_EQ(maize.copies_x, 5);
  EXPECT_EQ(maize.copies_y, 3);
  const TileBlock big = segment_block(tile, 1000000);
  EXPECT_EQ(big.copies_x * big.copies_y, 1) << "2 M triangles at most";
  const PeriodicTile b = block_tile(tile, maize);
  EXPECT_DOUBLE_EQ(b.plot_x_m, 1.0);
  EXPECT_DOUBLE_EQ(b.plot_y_m, 2.25);
  EXPECT_EQ(b.centre_x_m, tile.centre_x_m);
}

TEST(PeriodicTile, BadPlotsAreInputErrors) {
  Bounds b;
  b.lo = {-0.1, -0.8, 0.0};
  b.hi = {0.1, 0.8, 1.8};
  EXPECT_NO_THROW(make_periodic_tile(b, PlotSize{0.2, 0.75}));
  EXPECT_NO_THROW(make_periodic_tile(b, std::nullopt));
  EXPECT_THROW(make_periodic_tile(b, PlotSize{0.0, 0.75}), InputError);
  EXPECT_THROW(make_periodic_tile(b, PlotSize{-0.2, 0.75}), InputError);
  EXPECT_THROW(make_periodic_tile(b, PlotSize{0.2, kInf}), InputError);
  EXPECT_THROW(make_periodic_tile(b, PlotSize{0.2, std::nan("")}), InputError);
  EXPECT_THROW(make_periodic_tile(b, PlotSize{0.2, 0.5}), InputError) << "1.6 m of leaves over 3 tiles of 0.5 m";
  Bounds flat = b;
  flat.hi.x = flat.lo.x;
  EXPECT_THROW(make_periodic_tile(flat, std::nullopt), InputError);
  EXPECT_THROW(parse_plot_size("0.75"), InputError);
  EXPECT_THROW(parse_plot_size("0.75,x"), InputError);
  EXPECT_THROW(parse_plot_size(",0.2"), InputError);
  const PlotSize p = parse_plot_size("0.75,0.2");
  EXPECT_EQ(p.x_m, 0.75);
  EXPECT_EQ(p.y_m, 0.2);
}

}  // namespace
}  // namespace skyleaf
