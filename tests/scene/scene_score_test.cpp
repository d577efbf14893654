// A scene scores like the same triangles written out as one file: the bundled maize as
// three instances against an explicit copy, a plant in two files against the one-file
// plant, and an occluder that shades but is never in the table.
#include "skyleaf/score/scene_score.h"

#include "skyleaf/core/error.h"
#include "exact_obj.h"
#include "test_skies.h"
#include "test_util.h"

#include <gtest/gtest.h>

namespace skyleaf {
namespace {

const std::string kMaize = std::string(SKYLEAF_SOURCE_DIR) + "/data/plants/maize.obj";

// A CIE clear sky around a fixed sun with measured DHI and DNI.
SkySource sun_and_sky(double zenith_deg, int lights) {
  return sky_source(test::sky_of(test::fixed_sun("cie:12", deg_to_rad(zenith_deg), deg_to_rad(200.0), 120.0, 700.0), lights));
}

void expect_same_leaves(const PlantScore& a, const PlantScore& b) {
  ASSERT_EQ(a.leaves.size(), b.leaves.size());
  for (std::size_t l = 0; l < a.leaves.size(); ++l) {
    EXPECT_EQ(a.leaves[l].flux_w, b.leaves[l].flux_w) << "leaf " << l << " must be bit-identical";
    EXPECT_EQ(a.leaves[l].flux_sun_w, b.leaves[l].flux_sun_w) << "leaf " << l;
    EXPECT_EQ(a.leaves[l].flux_ground_w, b.leaves[l].flux_ground_w) << "leaf " << l;
    EXPECT_EQ(a.leaves[l].leaf_area_m2, b.leaves[l].leaf_area_m2) << "leaf " << l;
  }
  EXPECT_EQ(a.flux.rays, b.flux.rays);
}

TEST(SceneScore, ThreeInstancesOfTheMaizeEqualTheCopiesWrittenOut) {
  test::TempDir dir;
  // Close enough (0.3 m) that the copies shade each other: rows, turns and a lift.
  const std::vector<SceneInstance> rows = {{{0.0, 0.0, 0.0}, 0.0, 0}, {{0.3, 0.0, 0.0}, 90.0, 0}, {{0.0, 0.25, 0.5}, 180.0, 0}};
  test::write_file(dir / "rows.csv", "x,y,z,rot_deg\n0,0,0,0\n0.3,0,0,90\n0,0.25,0.5,180\n");
  test::write_file(dir / "s.json",
                   R"({"meshes": [{"path": ")" + kMaize + R"(", "instances": "rows.csv"}]})");
  const Mesh maize = load_mesh(kMaize, {}, nullptr);
  std::string obj;
  std::size_t base = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    Mesh copy = maize;
    for (Vec3& p : copy.positions) p = place_point(p, SceneTransform{}, rows[i]);
    test::append_exact_obj(obj, base, copy, "copy" + std::to_string(i) + "_");
  }
  test::write_file(dir / "explicit.obj", obj);

  const SkySource sky = sun_and_sky(50.0, 64);
  ScoreOptions o;
  const PlantScore scene = score_scene(dir / "s.json", sky, o);
  const PlantScore copies = score_plant(dir / "explicit.obj", sky, o);
  EXPECT_EQ(scene.leaves.size(), 3 * maize.leaves.size());
  expect_same_leaves(scene, copies);
  // The copies shade each other: the same leaf differs between instances.
  const std::size_t n = maize.leaves.size();
  EXPECT_NE(scene.leaves[1].flux_w, scene.leaves[n + 1].flux_w);
  ASSERT_TRUE(scene.layout);
  EXPECT_EQ(scene.layout->parts[scene.layout->leaf_part[scene.leaves[n + 1].leaf]].instance, 1u);
  EXPECT_EQ(scene.report.faces_in_file, 3 * 15068u);
  EXPECT_EQ(scene.report.faces_in_file, scene.report.faces_scored + scene.report.skipped_degenerate);

  // --instances 1: the other copies still shade, so instance 1's leaves are unchanged.
  o.instances = "1";
  const PlantScore one = score_scene(dir / "s.json", sky, o);
  ASSERT_EQ(one.leaves.size(), n);
  for (std::size_t l = 0; l < n; ++l) EXPECT_EQ(one.leaves[l].flux_w, scene.leaves[n + l].flux_w) << l;
}

TEST(SceneScore, APlantInTwoFilesEqualsTheOneFilePlantWithTheStemNotReceiving) {
  test::TempDir dir;
  const Mesh maize = load_mesh(kMaize, {}, nullptr);
  const auto is_stem = [&](std::size_t t) { return maize.leaves[maize.triangle_leaf[t]].name == "stem"; };
  std::string stem, foliage, whole;
  std::size_t b0 = 0, b1 = 0, b2 = 0;
  test::append_exact_obj(stem, b0, maize, "", is_stem);
  test::append_exact_obj(foliage, b1, maize, "", [&](std::size_t t) { return !is_stem(t); });
  test::append_exact_obj(whole, b2, maize, "");  // the stem comes first in the bundled file
  ASSERT_TRUE(is_stem(0));
  test::write_file(dir / "stem.obj", stem);
  test::write_file(dir / "foliage.obj", foliage);
  test::write_file(dir / "whole.obj", whole);
  test::write_file(dir / "plant.csv", "path,role\nstem.obj,occluder\nfoliage.obj,receiver\n");

  const SkySource sky = sun_and_sky(35.0, 64);
  ScoreOptions o;
  o.flux.samples = 4;
  const PlantScore scene = score_scene(dir / "plant.csv", sky, o);
  o.receivers = "leaf.*";
  const PlantScore plant = score_plant(dir / "whole.obj", sky, o);
  EXPECT_EQ(scene.leaves.size(), 12u);
  expect_same_leaves(scene, plant);
  for (const LeafFlux& l : scene.leaves) EXPECT_NE(l.name, "stem");
}

TEST(SceneScore, AnOccluderShadesTheReceiversButIsNotInTheTable) {
  test::TempDir dir;
  const Mesh maize = load_mesh(kMaize, {}, nullptr);
  const Bounds b = mesh_bounds(maize);
  // A roof 1 m above the plant, 1 m wider on every side: under a sun at the zenith no
  // receiver sees the sun.
  char roof[512];
  std::snprintf(roof, sizeof roof, "v %.17g %.17g %.17g\nv %.17g %.17g %.17g\nv %.17g %.17g %.17g\nv %.17g %.17g %.17g\ng roof\nf 1 2 3 4\n",
                b.lo.x - 1, b.lo.y - 1, b.hi.z + 1, b.hi.x + 1, b.lo.y - 1, b.hi.z + 1, b.hi.x + 1, b.hi.y + 1,
                b.hi.z + 1, b.lo.x - 1, b.hi.y + 1, b.hi.z + 1);
  test::write_file(dir / "roof.obj", roof);
  test::write_file(dir / "alone.json", R"({"meshes": [{"path": ")" + kMaize + R"("}]})");
  test::write_file(dir / "roofed.json",
                   R"({"meshes": [{"path": ")" + kMaize + R"("}, {"path": "roof.obj", "role": "occluder"}]})");
  const SkySource sky = sun_and_sky(0.0, 64);
  const PlantScore alone = score_scene(dir / "alone.json", sky, {});
  const PlantScore roofed = score_scene(dir / "roofed.json", sky, {});
  ASSERT_EQ(alone.leaves.size(), roofed.leaves.size());
  double sun_alone = 0.0, total_alone = 0.0, total_roofed = 0.0;
  for (std::size_t l = 0; l < alone.leaves.size(); ++l) {
    EXPECT_EQ(roofed.leaves[l].flux_sun_w, 0.0) << roofed.leaves[l].name;
    EXPECT_LE(roofed.leaves[l].flux_w, alone.leaves[l].flux_w) << roofed.leaves[l].name;
    EXPECT_NE(roofed.leaves[l].name, "roof");
    sun_alone += alone.leaves[l].flux_sun_w;
    total_alone += alone.leaves[l].flux_w;
    total_roofed += roofed.leaves[l].flux_w;
  }
  EXPECT_GT(sun_alone, 0.0);
  EXPECT_LT(total_roofed, 0.5 * total_alone);
  // The roof still counts among the faces read.
  EXPECT_EQ(roofed.report.faces_in_file, alone.report.faces_in_file + 1);
}

TEST(SceneScore, RefusesInstancesOnAPlantAndAScenesSelectionOfNoReceiver) {
  test::TempDir dir;
  test::write_file(dir / "t.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\ng a\nf 1 2 3\n");
  test::write_file(dir / "s.csv", "path,role\nt.obj,receiver\nt.obj,occluder\n");
  ScoreOptions o;
  o.instances = "0";
  EXPECT_THROW(score_plant(dir / "t.obj", sun_and_sky(0.0, 16), o), InputError);
  o.instances = "1";
  EXPECT_THROW(score_scene(dir / "s.csv", sun_and_sky(0.0, 16), o), InputError);
}

}  // namespace
}  // namespace skyleaf
