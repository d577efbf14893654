// The scene file (JSON and CSV) and the instance table: what they accept, their defaults,
// and every refusal naming the file and the element or line.
#include "skyleaf/scene/instance_table.h"
#include "skyleaf/scene/scene_description.h"

#include "skyleaf/core/error.h"
#include "test_util.h"

#include <gtest/gtest.h>

namespace skyleaf {
namespace {

// The InputError message of `f`, "" when it does not throw one.
template <typename F>
std::string refusal(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string json_refusal(const std::string& text) {
  return refusal([&] { parse_scene_json(text, "s.json", "base"); });
}
std::string csv_refusal(const std::string& text) {
  return refusal([&] { parse_scene_csv(text, "s.csv", "base"); });
}

TEST(SceneJson, ReadsEveryFieldAndResolvesPathsAgainstTheScenesFolder) {
  const SceneDescription s = parse_scene_json(
      R"({"meshes": [
           {"path": "maize.obj", "instances": "field.csv", "transform": {"translate": [1, 2.5, -3], "rotate_z_deg": 30, "scale": 0.5}},
           {"path": "/abs/trunk.ply", "name": "trunk", "role": "occluder", "up": "y", "unit": "cm"}]})",
      "s.json", "scenes/a");
  ASSERT_EQ(s.meshes.size(), 2u);
  const SceneMeshEntry& a = s.meshes[0];
  EXPECT_EQ(a.path, "scenes/a/maize.obj");
  EXPECT_EQ(a.instances_path, "scenes/a/field.csv");
  EXPECT_EQ(a.name, "maize");
  EXPECT_EQ(a.role, SceneRole::kReceiver);
  EXPECT_EQ(a.load.up, MeshLoadOptions::Up::kZ);
  EXPECT_EQ(a.load.unit_to_m, 1.0);
  EXPECT_EQ(a.transform.translate_m, Vec3(1.0, 2.5, -3.0));
  EXPECT_EQ(a.transform.rotate_z_deg, 30.0);
  EXPECT_EQ(a.transform.scale, 0.5);
  const SceneMeshEntry& b = s.meshes[1];
  EXPECT_EQ(b.path, "/abs/trunk.ply");
  EXPECT_EQ(b.name, "trunk");
  EXPECT_EQ(b.role, SceneRole::kOccluder);
  EXPECT_EQ(b.load.up, MeshLoadOptions::Up::kY);
  EXPECT_EQ(b.load.unit_to_m, 0.01);
  EXPECT_EQ(b.transform.scale, 1.0);
  EXPECT_TRUE(b.instances_path.empty());
}

TEST(SceneJson, RefusalsNameTheElementPath) {
  const std::string ok = R"({"path": "a.obj"})";
  EXPECT_NE(json_refusal(R"({"meshes": [)" + ok + R"(, {"path": "b.obj", "colour": 3}]})").find("s.json: meshes[1].colour: unknown key"),
            std::string::npos);
  EXPECT_NE(json_refusal(R"({"meshes": [)" + ok + "," + ok + R"(, {"path": "b.obj", "transform": {"scale": 0}}]})")
                .find("s.json: meshes[2].transform.scale"),
            std::string::npos);
  EXPECT_NE(json_refusal(R"({"meshes": [{"path": "b.obj", "transform": {"scale": -1}}]})").find("meshes[0].transform.scale"),
            std::string::npos);
  EXPECT_NE(json_refusal(R"({"meshes": [{"path": "b.obj", "transform": {"translate": [1, 2]}}]})")
                .find("meshes[0].transform.translate"),
            std::string::npos);
  EXPECT_NE(json_refusal(R"({"meshes": [{"path": "b.obj", "transform": {"translate": [1, "x", 2]}}]})")
                .find("meshes[0].transform.translate[1]: must be a number"),
            std::string::npos);
  // JSON has no infinity, but 1e999 overflows to one: refused as non-finite.
  EXPECT_NE(json_refusal(R"({"meshes": [{"path": "b.obj", "transform": {"rotate_z_deg": 1e999}}]})").find("s.json"),
            std::string::npos);
  EXPECT_NE(json_refusal(R"({"meshes": [{"path": "b.obj", "role": "shade"}]})").find("meshes[0].role: unknown role 'shade'"),
            std::string::npos);
  EXPECT_NE(json_refusal(R"({"meshes": [{"path": "b.obj", "role": "occluder"}]})").find("s.json: no mesh has the role receiver"),
            std::string::npos);
  EXPECT_NE(json_refusal(R"({"meshes": []})").find("s.json: the scene lists no mesh"), std::string::npos);
  EXPECT_NE(json_refusal(R"({"meshes": [{"name": "x"}]})").find("meshes[0]: has no path"), std::string::npos);
  EXPECT_NE(json_refusal(R"({"meshes": [{"path": "b.obj", "unit": "in"}]})").find("meshes[0].unit"), std::string::npos);
  EXPECT_NE(json_refusal(R"({"mesh": []})").find("(top level).mesh: unknown key"), std::string::npos);
  EXPECT_NE(json_refusal(R"({"meshes": [)").find("s.json: not valid JSON"), std::string::npos);
}

TEST(SceneCsv, ReadsRowsWithDefaultsForEmptyCells) {
  const SceneDescription s = parse_scene_csv(
      "# a plant in two files\npath,role,unit,x,y,z,rotate_z_deg,scale,instances\n"
      "foliage.obj,receiver,,1,2,3,90,2,\ntrunk.obj,occluder,mm,,,,,,rows.csv\n",
      "s.csv", "d");
  ASSERT_EQ(s.meshes.size(), 2u);
  EXPECT_EQ(s.meshes[0].path, "d/foliage.obj");
  EXPECT_EQ(s.meshes[0].transform.translate_m, Vec3(1.0, 2.0, 3.0));
  EXPECT_EQ(s.meshes[0].transform.rotate_z_deg, 90.0);
  EXPECT_EQ(s.meshes[0].transform.scale, 2.0);
  EXPECT_EQ(s.meshes[0].load.unit_to_m, 1.0);
  EXPECT_EQ(s.meshes[1].role, SceneRole::kOccluder);
  EXPECT_EQ(s.meshes[1].load.unit_to_m, 0.001);
  EXPECT_EQ(s.meshes[1].transform.scale, 1.0);
  EXPECT_EQ(s.meshes[1].instances_path, "d/rows.csv");
  EXPECT_EQ(s.meshes[1].where, "s.csv:4");
}

TEST(SceneCsv, RefusalsNameTheLineAndColumn) {
  EXPECT_NE(csv_refusal("path,colour\na.obj,red\n").find("s.csv:1:6: unknown column 'colour'"), std::string::npos);
  EXPECT_NE(csv_refusal("path,scale\na.obj,1\nb.obj,0\n").find("s.csv:3:7: the scale must be"), std::string::npos);
  EXPECT_NE(csv_refusal("path,x\na.obj,nan\n").find("s.csv:2:7"), std::string::npos);
  EXPECT_NE(csv_refusal("path,x\na.obj,1e999\n").find("s.csv:2:7: the translation must be finite"), std::string::npos);
  EXPECT_NE(csv_refusal("path,x\na.obj,1x\n").find("s.csv:2:7: x '1x' is not a number"), std::string::npos);
  EXPECT_NE(csv_refusal("path,role\na.obj,sun\n").find("s.csv:2:7: unknown role 'sun'"), std::string::npos);
  EXPECT_NE(csv_refusal("path,role\na.obj,occluder\n").find("s.csv: no mesh has the role receiver"), std::string::npos);
  EXPECT_NE(csv_refusal("path,role\na.obj\n").find("s.csv:2: 1 cells, the header has 2"), std::string::npos);
  EXPECT_NE(csv_refusal("role\nreceiver\n").find("s.csv:1: no path column"), std::string::npos);
  EXPECT_NE(csv_refusal("").find("s.csv: empty scene file"), std::string::npos);
}

TEST(SceneFile, RefusesAMissingMeshOrTableNamingTheEntry) {
  test::TempDir dir;
  test::write_file(dir / "a.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  test::write_file(dir / "s.json", R"({"meshes": [{"path": "a.obj"}, {"path": "gone.obj"}]})");
  EXPECT_NE(refusal([&] { read_scene_file(dir / "s.json"); }).find("s.json: meshes[1]: the mesh file"), std::string::npos);
  test::write_file(dir / "s.csv", "path,instances\na.obj,\na.obj,rows.csv\n");
  EXPECT_NE(refusal([&] { read_scene_file(dir / "s.csv"); }).find("s.csv:3: the instance table"), std::string::npos);
  test::write_file(dir / "s.txt", "path\na.obj\n");
  EXPECT_NE(refusal([&] { read_scene_file(dir / "s.txt"); }).find("must end in .json or .csv"), std::string::npos);
  test::write_file(dir / "ok.json", R"({"meshes": [{"path": "a.obj"}]})");
  EXPECT_EQ(read_scene_file(dir / "ok.json").meshes.at(0).path, dir / "a.obj");
}

TEST(InstanceTable, ReadsColumnsInAnyOrderWithDefaults) {
  const std::vector<SceneInstance> a = parse_instance_table("x,y\n0,0\n0.75,-0.2\n", "t.csv");
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[1].offset_m, Vec3(0.75, -0.2, 0.0));
  EXPECT_EQ(a[1].rotate_z_deg, 0.0);
  EXPECT_EQ(a[1].line, 3u);
  const std::vector<SceneInstance> b = parse_instance_table("# field\nrot_deg,z,y,x\n45,0.1,2,3\n", "t.csv");
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b[0].offset_m, Vec3(3.0, 2.0, 0.1));
  EXPECT_EQ(b[0].rotate_z_deg, 45.0);
}

TEST(InstanceTable, RefusesABadRowNamingItsLine) {
  auto why = [](const std::string& text) { return refusal([&] { parse_instance_table(text, "t.csv"); }); };
  EXPECT_NE(why("x,y\n0,0\n1,zz\n").find("t.csv:3:3: y 'zz' is not a finite number"), std::string::npos);
  EXPECT_NE(why("x,y\n0,0\n1,inf\n").find("t.csv:3:3"), std::string::npos);
  EXPECT_NE(why("x,y\n0,0\n1\n").find("t.csv:3: 1 cells"), std::string::npos);
  EXPECT_NE(why("x,y,w\n").find("t.csv:1:5: unknown column 'w'"), std::string::npos);
  EXPECT_NE(why("x,z\n1,2\n").find("t.csv:1: the header needs x and y"), std::string::npos);
  EXPECT_NE(why("x,y,x\n").find("column 'x' twice"), std::string::npos);
  EXPECT_NE(why("x,y\n").find("t.csv: the instance table has a header but no instance"), std::string::npos);
  EXPECT_NE(why("").find("t.csv: empty instance table"), std::string::npos);
}

}  // namespace
}  // namespace skyleaf
