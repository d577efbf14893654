// A scene traced with Embree instances against the same scene with every copy written
// out (SceneBuildOptions::flatten_all, today's flattening): a 3 × 3 maize field whose
// centre plant receives, turned by quarter turns and by an arbitrary angle, and a plant
// among occluder-only instanced copies. The rays are the same (same origins, offsets
// and shift, flux_receivers.h); only the instanced triangles are met through Embree's
// float transform, which could flip a ray through an exact edge. Measured: with the
// neighbours instanced no ray does, every leaf's flux is bit-identical (13 of 13 leaves,
// 994 488 rays, quarter and 37° turns), so those tests hold that; with the receiving
// plant's own stem instanced, one leaf differs by 4e-6 (its test says so). Each test
// prints what it measured.
#include "skyleaf/scene/instance_selection.h"
#include "skyleaf/score/scene_score.h"

#include "skyleaf/core/error.h"

#include "exact_obj.h"
#include "test_skies.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>

namespace skyleaf {
namespace {

const std::string kMaize = std::string(SKYLEAF_SOURCE_DIR) + "/data/plants/maize.obj";

SkySource sun_and_sky(double zenith_deg, int lights) {
  return sky_source(test::sky_of(test::fixed_sun("cie:12", deg_to_rad(zenith_deg), deg_to_rad(200.0), 120.0, 700.0), lights));
}

// The scene with every copy written out into the mesh and one BVH, scored as before instancing.
PlantScore score_written_out(const std::string& path, const SkySource& sky, const ScoreOptions& options) {
  LoadedScene l = load_scene(path, SceneBuildOptions{"", true, {}});
  EXPECT_TRUE(l.instanced.empty());
  PreparedPlant p;
  p.plant_path = path;
  p.mesh = std::move(l.mesh);
  p.report = std::move(l.report);
  p.layout = std::make_shared<const SceneLayout>(std::move(l.layout));
  const std::vector<uint8_t> receiver = plant_receivers(p, options);
  build_scene(p);
  return trace_plant(p, receiver, sky, options);
}

struct LeafDifference {
  std::size_t leaves_differing = 0;
  double max_relative = 0.0;
};

LeafDifference compare_leaves(const PlantScore& a, const PlantScore& b) {
  LeafDifference d;
  EXPECT_EQ(a.leaves.size(), b.leaves.size());
  EXPECT_EQ(a.flux.rays, b.flux.rays);
  EXPECT_EQ(a.flux.ray_offset_m, b.flux.ray_offset_m);
  for (std::size_t l = 0; l < std::min(a.leaves.size(), b.leaves.size()); ++l) {
    EXPECT_EQ(a.leaves[l].name, b.leaves[l].name);
    EXPECT_EQ(a.leaves[l].leaf_area_m2, b.leaves[l].leaf_area_m2);
    if (a.leaves[l].flux_w == b.leaves[l].flux_w) continue;
    ++d.leaves_differing;
    d.max_relative = std::max(d.max_relative, std::abs(a.leaves[l].flux_w - b.leaves[l].flux_w) /
                                                  std::max(std::abs(b.leaves[l].flux_w), 1e-300));
  }
  return d;
}

// A 3 × 3 field at 0.3 m × 0.25 m (close enough that the plants shade the centre one),
// copy k turned by k × deg.
void write_field(const test::TempDir& dir, double deg) {
  std::string rows = "x,y,rot_deg\n";
  for (int k = 0; k < 9; ++k)
    rows += std::to_string(0.3 * (k % 3)) + "," + std::to_string(0.25 * (k / 3)) + "," + std::to_string(deg * k) + "\n";
  test::write_file(dir / "field.csv", rows);
  test::write_file(dir / "s.json", R"({"meshes": [{"path": ")" + kMaize + R"(", "instances": "field.csv"}]})");
}

LeafDifference centre_plant_difference(double deg) {
  test::TempDir dir;
  write_field(dir, deg);
  const SkySource sky = sun_and_sky(50.0, 64);
  ScoreOptions o;
  o.instances = "4";
  const PlantScore instanced = score_scene(dir / "s.json", sky, o);
  const PlantScore written = score_written_out(dir / "s.json", sky, o);
  EXPECT_EQ(instanced.instanced_copies, 8u);
  EXPECT_EQ(instanced.mesh.triangle_count(), 15068u);
  EXPECT_EQ(written.instanced_copies, 0u);
  EXPECT_EQ(instanced.report.faces_in_file, written.report.faces_in_file);
  EXPECT_LT(instanced.embree_memory_bytes, written.embree_memory_bytes / 2);
  const LeafDifference d = compare_leaves(instanced, written);
  std::cout << "  turns of " << deg << "°: " << d.leaves_differing << " of " << instanced.leaves.size()
            << " leaves differ, by at most " << d.max_relative << " (relative); " << instanced.flux.rays << " rays\n";
  return d;
}

TEST(InstancedSceneScore, TheCentrePlantOfAQuarterTurnedFieldScoresAsWrittenOut) {
  const LeafDifference d = centre_plant_difference(90.0);
  EXPECT_EQ(d.leaves_differing, 0u);
  EXPECT_EQ(d.max_relative, 0.0);
}

TEST(InstancedSceneScore, TheCentrePlantOfAnArbitrarilyTurnedFieldScoresAsWrittenOut) {
  const LeafDifference d = centre_plant_difference(37.0);
  EXPECT_EQ(d.leaves_differing, 0u);
  EXPECT_EQ(d.max_relative, 0.0);
}

TEST(InstancedSceneScore, APlantAmongOccluderOnlyInstancesScoresAsWrittenOut) {
  test::TempDir dir;
  // The receiver alone at the origin (no table: written out), eight occluder copies around it.
  std::string rows = "x,y,rot_deg\n";
  for (int k = 0; k < 9; ++k)
    if (k != 4) rows += std::to_string(0.3 * (k % 3 - 1)) + "," + std::to_string(0.25 * (k / 3 - 1)) + ",90\n";
  test::write_file(dir / "ring.csv", rows);
  test::write_file(dir / "s.json", R"({"meshes": [{"path": ")" + kMaize + R"("},
      {"path": ")" + kMaize + R"(", "name": "neighbours", "role": "occluder", "instances": "ring.csv"}]})");
  const SkySource sky = sun_and_sky(40.0, 64);
  const PlantScore instanced = score_scene(dir / "s.json", sky, {});
  const PlantScore written = score_written_out(dir / "s.json", sky, {});
  EXPECT_EQ(instanced.instanced_copies, 8u);
  EXPECT_EQ(instanced.instanced_triangles, 8u * 15068u);
  ASSERT_TRUE(instanced.layout);
  EXPECT_EQ(instanced.layout->meshes[1].flattened, 0u);
  const LeafDifference d = compare_leaves(instanced, written);
  std::cout << "  occluder ring: " << d.leaves_differing << " of " << instanced.leaves.size()
            << " leaves differ, by at most " << d.max_relative << "\n";
  EXPECT_EQ(d.leaves_differing, 0u);
  EXPECT_EQ(d.max_relative, 0.0);
  // The neighbours do shade: the plant alone gets more.
  test::write_file(dir / "alone.json", R"({"meshes": [{"path": ")" + kMaize + R"("}]})");
  const PlantScore alone = score_scene(dir / "alone.json", sky, {});
  double in_ring = 0.0, by_itself = 0.0;
  for (const LeafFlux& l : instanced.leaves) in_ring += l.flux_w;
  for (const LeafFlux& l : alone.leaves) by_itself += l.flux_w;
  EXPECT_LT(in_ring, 0.9 * by_itself);
}

TEST(InstancedSceneScore, AReceiverMeshWithNoLeafThatReceivesIsInstanced) {
  test::TempDir dir;
  // The maize as stem and foliage files, both receivers, on one 3 × 3 table; --receivers
  // 'leaf.*' leaves the stem nothing to receive, so its copies are instanced.
  const Mesh maize = load_mesh(kMaize, {}, nullptr);
  const auto is_stem = [&](std::size_t t) { return maize.leaves[maize.triangle_leaf[t]].name == "stem"; };
  std::string stem, foliage;
  std::size_t b0 = 0, b1 = 0;
  test::append_exact_obj(stem, b0, maize, "", is_stem);
  test::append_exact_obj(foliage, b1, maize, "", [&](std::size_t t) { return !is_stem(t); });
  test::write_file(dir / "stem.obj", stem);
  test::write_file(dir / "foliage.obj", foliage);
  write_field(dir, 90.0);
  test::write_file(dir / "parts.csv", "path,instances\nstem.obj,field.csv\nfoliage.obj,field.csv\n");
  const SkySource sky = sun_and_sky(45.0, 64);
  ScoreOptions o;
  o.receivers = "leaf.*";
  o.instances = "4";
  const PlantScore instanced = score_scene(dir / "parts.csv", sky, o);
  const PlantScore written = score_written_out(dir / "parts.csv", sky, o);
  ASSERT_TRUE(instanced.layout);
  EXPECT_EQ(instanced.layout->meshes[0].flattened, 0u) << "the stem receives nothing";
  EXPECT_EQ(instanced.layout->meshes[1].flattened, 1u) << "the centre plant's foliage";
  EXPECT_EQ(instanced.instanced_copies, 9u + 8u);
  const LeafDifference d = compare_leaves(instanced, written);
  std::cout << "  stem instanced: " << d.leaves_differing << " of " << instanced.leaves.size()
            << " leaves differ, by at most " << d.max_relative << " (relative); " << instanced.flux.rays << " rays\n";
  EXPECT_EQ(instanced.leaves.size(), 12u);
  // Measured: 1 of 12 leaves differs, by 4.0e-6 (relative; 942 480 rays): the plant's own
  // stem, now met through the float transform, stands next to its leaves, so a few edge
  // rays flip. The bound holds that measure with a margin of 2.5.
  EXPECT_LE(d.leaves_differing, 1u);
  EXPECT_LE(d.max_relative, 1e-5);
  // A pattern no leaf of any mesh matches is still refused.
  o.receivers = "petal.*";
  EXPECT_THROW(score_scene(dir / "parts.csv", sky, o), InputError);
}

}  // namespace
}  // namespace skyleaf
