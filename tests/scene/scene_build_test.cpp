// Flattening: transforms against positions worked by hand, each file's frame options,
// the copies' bookkeeping (mesh, instance, role per triangle and leaf) and the faces
// accounted for over all meshes.
#include "skyleaf/scene/instance_selection.h"
#include "skyleaf/scene/scene.h"

#include "skyleaf/core/error.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <cmath>

namespace skyleaf {
namespace {

TEST(ScenePlacement, ScaleThenRotateThenTranslateThenTheInstance) {
  SceneTransform t;
  t.scale = 2.0;
  t.rotate_z_deg = 90.0;
  t.translate_m = {1.0, 2.0, 3.0};
  SceneInstance i;
  i.rotate_z_deg = 90.0;
  i.offset_m = {10.0, 0.0, 0.0};
  // (1,0,0) ×2 → (2,0,0), a quarter turn → (0,2,0), + (1,2,3) → (1,4,3); the instance
  // turns that to (−4,1,3) and moves it to (6,1,3). Quarter turns are exact.
  EXPECT_EQ(place_point({1.0, 0.0, 0.0}, t, i), Vec3(6.0, 1.0, 3.0));
  EXPECT_EQ(place_point({0.0, 0.0, 0.5}, t, i), Vec3(8.0, 1.0, 4.0));
  t = {};
  t.rotate_z_deg = 30.0;
  i = {};
  i.offset_m = {0.0, 0.0, -1.0};
  const Vec3 p = place_point({2.0, 0.0, 0.0}, t, i);
  EXPECT_NEAR(p.x, std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(p.y, 1.0, 1e-15);
  EXPECT_EQ(p.z, -1.0);
  t.rotate_z_deg = -270.0;  // = +90
  EXPECT_EQ(place_point({1.0, 0.0, 0.0}, t, {}), Vec3(0.0, 1.0, 0.0));
}

TEST(SceneBuild, CopiesEveryInstanceKeepingItsMeshInstanceAndRole) {
  test::TempDir dir;
  // A triangle in cm with y up: file (0,0,0),(100,0,0),(0,100,0) is ENU (0,0,0),(1,0,0),(0,0,1).
  test::write_file(dir / "tri.obj", "v 0 0 0\nv 100 0 0\nv 0 100 0\ng blade\nf 1 2 3\n");
  // A square of two triangles and one degenerate face, in metres.
  test::write_file(dir / "sq.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\ng roof\nf 1 2 3\nf 1 3 4\nf 1 1 2\n");
  test::write_file(dir / "rows.csv", "x,y,z,rot_deg\n0,0,0,0\n5,0,0,90\n0,5,1,180\n");
  test::write_file(dir / "s.json",
                   R"({"meshes": [{"path": "tri.obj", "up": "y", "unit": "cm", "instances": "rows.csv"},
                                   {"path": "sq.obj", "name": "shade", "role": "occluder",
                                    "transform": {"translate": [0, 0, 2], "scale": 3}}]})");
  SceneBuildOptions all;
  all.flatten_all = true;
  const LoadedScene s = load_scene(dir / "s.json", all);
  ASSERT_EQ(s.mesh.triangle_count(), 3u + 2u);
  EXPECT_TRUE(s.instanced.empty());
  ASSERT_EQ(s.layout.parts.size(), 4u);
  // Instance 1: turned a quarter and moved to (5,0,0): ENU (1,0,0) → (0,1,0) → (5,1,0).
  EXPECT_EQ(s.mesh.corner(1, 1), Vec3(5.0, 1.0, 0.0));
  EXPECT_EQ(s.mesh.corner(1, 2), Vec3(5.0, 0.0, 1.0));
  // Instance 2: a half turn and (0,5,1): (1,0,0) → (−1,0,0) → (−1,5,1).
  EXPECT_EQ(s.mesh.corner(2, 1), Vec3(-1.0, 5.0, 1.0));
  // The occluder: scaled by 3 and lifted by 2.
  EXPECT_EQ(s.mesh.corner(3, 2), Vec3(3.0, 3.0, 2.0));
  for (std::size_t t = 0; t < 3; ++t) {
    const ScenePart& p = s.layout.parts[s.layout.triangle_part[t]];
    EXPECT_EQ(p.mesh, 0u);
    EXPECT_EQ(p.instance, t);
    EXPECT_EQ(p.role, SceneRole::kReceiver);
    EXPECT_TRUE(s.mesh.leaves[s.mesh.triangle_leaf[t]].receiver);
    EXPECT_EQ(s.mesh.leaves[s.mesh.triangle_leaf[t]].name, "component_0");  // one group: its components
  }
  EXPECT_EQ(s.layout.parts[s.layout.triangle_part[4]].role, SceneRole::kOccluder);
  EXPECT_FALSE(s.mesh.leaves[s.mesh.triangle_leaf[4]].receiver);
  ASSERT_EQ(s.layout.leaf_part.size(), s.mesh.leaves.size());
  EXPECT_EQ(s.mesh.leaves.size(), 4u);
  // Faces: 3 copies of 1 scored face, 1 copy of 3 faces of which 1 skipped; they add up.
  EXPECT_EQ(s.report.faces_in_file, 3u + 3u);
  EXPECT_EQ(s.report.faces_scored, 3u + 2u);
  EXPECT_EQ(s.report.skipped_degenerate, 1u);
  EXPECT_EQ(s.report.faces_in_file, s.report.faces_scored + s.report.skipped_degenerate);
  EXPECT_EQ(s.report.triangles, s.mesh.triangle_count());
  EXPECT_EQ(s.layout.meshes[1].report.faces_in_file, 3u);
  EXPECT_EQ(s.layout.meshes[0].instances, 3u);
  EXPECT_EQ(s.layout.meshes[1].name, "shade");
}

TEST(SceneBuild, WritesOutTheSelectedReceiverCopiesAndInstancesTheRest) {
  test::TempDir dir;
  test::write_file(dir / "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\ng blade\nf 1 2 3\n");
  test::write_file(dir / "sq.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\ng roof\nf 1 2 3\nf 1 3 4\n");
  test::write_file(dir / "rows.csv", "x,y,z,rot_deg\n0,0,0,0\n5,0,0,90\n0,5,1,37\n");
  test::write_file(dir / "s.json",
                   R"({"meshes": [{"path": "tri.obj", "instances": "rows.csv", "transform": {"scale": 2}},
                                   {"path": "sq.obj", "role": "occluder", "instances": "rows.csv",
                                    "transform": {"translate": [0, 0, 2]}}]})");
  SceneBuildOptions centre;
  centre.instances = "1";
  const LoadedScene s = load_scene(dir / "s.json", centre);
  SceneBuildOptions all;
  all.flatten_all = true;
  const LoadedScene flat = load_scene(dir / "s.json", all);
  // Only instance 1 of the receiver is written out, exactly where flattening puts it.
  ASSERT_EQ(s.mesh.triangle_count(), 1u);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(s.mesh.corner(0, c), flat.mesh.corner(1, c));
  EXPECT_EQ(s.layout.parts[s.layout.triangle_part[0]].instance, 1u);
  // The receiver's copies 0 and 2 and the occluder's three: two prototypes, five instances.
  ASSERT_EQ(s.instanced.prototypes.size(), 2u);
  EXPECT_EQ(s.layout.prototypes, 2u);
  ASSERT_EQ(s.instanced.instances.size(), 5u);
  EXPECT_EQ(s.instanced.virtual_triangle_count(), 2u * 1u + 3u * 2u);
  EXPECT_EQ(s.layout.meshes[0].flattened, 1u);
  EXPECT_EQ(s.layout.meshes[1].flattened, 0u);
  ASSERT_EQ(s.layout.parts.size(), 6u);
  for (std::size_t k = 0; k < 6; ++k) EXPECT_EQ(s.layout.parts[k].flattened, k == 1) << k;
  // Each instance placed is a flattened copy, point for point (37° included: the same
  // double arithmetic); the bounds of both are those of the whole scene written out.
  const std::size_t flat_part[5] = {0, 2, 3, 4, 5};
  for (std::size_t i = 0; i < 5; ++i) {
    const MeshInstance& inst = s.instanced.instances[i];
    const Mesh& proto = s.instanced.prototypes[inst.prototype];
    std::size_t t0 = 0;
    while (flat.layout.triangle_part[t0] != flat_part[i]) ++t0;
    for (std::size_t t = 0; t < proto.triangle_count(); ++t)
      for (int c = 0; c < 3; ++c)
        EXPECT_EQ(apply(inst.transform, proto.positions[proto.triangles[t][static_cast<std::size_t>(c)]]),
                  flat.mesh.corner(t0 + t, c)) << "instance " << i;
  }
  const Bounds both = bounds_union(mesh_bounds(s.mesh), instanced_bounds(s.instanced));
  EXPECT_EQ(both.lo, mesh_bounds(flat.mesh).lo);
  EXPECT_EQ(both.hi, mesh_bounds(flat.mesh).hi);
  // The summary's numbers count every copy, however it was built.
  EXPECT_EQ(s.report.faces_in_file, flat.report.faces_in_file);
  EXPECT_EQ(s.report.triangles, flat.report.triangles);
  EXPECT_THROW(load_scene(dir / "s.json", SceneBuildOptions{"3", false, {}}), InputError);
}

TEST(SceneBuild, ABadInstanceRowNamesTheTableAndLine) {
  test::TempDir dir;
  test::write_file(dir / "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  test::write_file(dir / "rows.csv", "x,y\n0,0\n1,nan\n");
  test::write_file(dir / "s.csv", "path,instances\ntri.obj,rows.csv\n");
  try {
    load_scene(dir / "s.csv");
    FAIL() << "accepted a NaN instance";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(dir / "rows.csv:3:3"), std::string::npos) << e.what();
  }
}

TEST(InstanceSelection, ListsAndRangesOfZeroBasedIndices) {
  EXPECT_EQ(parse_instance_list("1,3-4", 6), (std::vector<uint8_t>{0, 1, 0, 1, 1, 0}));
  EXPECT_EQ(parse_instance_list("0", 1), (std::vector<uint8_t>{1}));
  for (const char* bad : {"", "a", "3-1", "-1", "1-", "1,,2", "6", "2-6"})
    EXPECT_THROW(parse_instance_list(bad, 6), InputError) << bad;
}

}  // namespace
}  // namespace skyleaf
