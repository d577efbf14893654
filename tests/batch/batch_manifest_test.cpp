// The batch manifest: a row is complete only with its entry, the same sources, and
// every output at the recorded size and hash.
#include "skyleaf/batch/batch_manifest.h"

#include "test_util.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace skyleaf {
namespace {

namespace fs = std::filesystem;

struct Fixture {
  test::TempDir dir;
  std::string out = dir / "out";
  std::string made_from;

  Fixture() {
    RowSources s;
    fs::create_directories(dir.path() / "in");
    write(dir / "in/plant.obj", "v 0 0 0\n");
    s.inputs.push_back({"plant", dir / "in/plant.obj", digest_file(dir / "in/plant.obj")});
    s.parameters_json = R"({"samples":1})";
    made_from = made_from_json(s);
    fs::create_directories(row_directory(out, "r1"));
    write(row_directory(out, "r1") + "/a.csv", "leaf,flux\n0,1.5\n");
    write(row_directory(out, "r1") + "/a.ply", std::string(1000, 'p'));
    ManifestEntry e;
    e.row = 1;
    e.id = "r1";
    e.made_from = made_from;
    for (const char* f : {"a.csv", "a.ply"}) e.outputs.push_back({f, digest_file(row_directory(out, "r1") + "/" + f)});
    write_manifest_entry(out, e);
  }
  static void write(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }
};

TEST(BatchManifest, CompleteRowRoundTrips) {
  Fixture f;
  EXPECT_TRUE(row_is_complete(f.out, "r1", f.made_from));
  const std::optional<ManifestEntry> e = read_manifest_entry(f.out, "r1");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->row, 1u);
  ASSERT_EQ(e->outputs.size(), 2u);
  EXPECT_EQ(e->outputs[1].digest.bytes, 1000u);
  EXPECT_EQ(e->made_from, f.made_from);
  EXPECT_FALSE(row_is_complete(f.out, "r2", f.made_from)) << "no entry";
}

TEST(BatchManifest, OtherSourcesMakeTheRowIncomplete) {
  Fixture f;
  RowSources s;
  s.inputs.push_back({"plant", f.dir / "in/plant.obj", digest_file(f.dir / "in/plant.obj")});
  s.parameters_json = R"({"samples":4})";
  EXPECT_FALSE(row_is_complete(f.out, "r1", made_from_json(s))) << "another parameter";
  s.parameters_json = R"({"samples":1})";
  EXPECT_TRUE(row_is_complete(f.out, "r1", made_from_json(s)));
  Fixture::write(f.dir / "in/plant.obj", "v 0 0 1\n");  // same size, other bytes
  s.inputs[0].digest = digest_file(f.dir / "in/plant.obj");
  EXPECT_FALSE(row_is_complete(f.out, "r1", made_from_json(s))) << "another plant";
}

TEST(BatchManifest, MissingTruncatedOrAlteredOutputs) {
  {
    Fixture f;
    fs::remove(row_directory(f.out, "r1") + "/a.ply");
    EXPECT_FALSE(row_is_complete(f.out, "r1", f.made_from));
  }
  {
    Fixture f;
    fs::resize_file(row_directory(f.out, "r1") + "/a.ply", 999);
    EXPECT_FALSE(row_is_complete(f.out, "r1", f.made_from));
  }
  {
    Fixture f;
    Fixture::write(row_directory(f.out, "r1") + "/a.csv", "leaf,flux\n0,1.6\n");
    EXPECT_FALSE(row_is_complete(f.out, "r1", f.made_from)) << "same size, other bytes";
  }
  {
    Fixture f;
    Fixture::write(manifest_entry_path(f.out, "r1"), "{\"row\": 1, \"id\": \"r1\"");
    EXPECT_FALSE(row_is_complete(f.out, "r1", f.made_from)) << "a damaged entry";
    EXPECT_FALSE(read_manifest_entry(f.out, "r1"));
  }
  {
    Fixture f;
    remove_manifest_entry(f.out, "r1");
    EXPECT_FALSE(row_is_complete(f.out, "r1", f.made_from));
    EXPECT_NO_THROW(remove_manifest_entry(f.out, "r1")) << "removing a missing entry is no error";
  }
}

}  // namespace
}  // namespace skyleaf
