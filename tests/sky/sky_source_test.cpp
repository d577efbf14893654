// The sky a plant is scored under carries its face count p as a field, read once from
// sky.json (or set from the computed sky), so no lower layer parses sky.json again.
#include "skyleaf/core/error.h"
#include "skyleaf/sky/sky_output.h"
#include "skyleaf/sky/sky_source.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <string>

using namespace skyleaf;

namespace {

Sky small_sky(int p) {
  SkyConditions c;
  c.model = parse_sky_model("uniform");
  c.timing = SunTiming::kFixed;
  c.sun_zenith_rad = 0.5;
  c.dhi_w_m2 = 100.0;
  c.dni_w_m2 = 300.0;
  DiscretizeOptions d;
  d.lights = p;
  return make_sky(c, d);
}

void replace_in_file(const std::string& path, const std::string& from, const std::string& to) {
  std::string text = test::read_file(path);
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  test::write_file(path, text);
}

}  // namespace

TEST(SkySource, FaceCountOfAComputedSky) {
  EXPECT_EQ(sky_source(small_sky(64)).face_count, 64);
  EXPECT_EQ(sky_source(small_sky(1024)).face_count, 1024);
}

TEST(SkySource, FaceCountReadFromTheDirectory) {
  test::TempDir dir;
  write_sky_outputs(small_sky(256), dir.path().string(), 32);
  const SkySource s = read_sky_directory(dir.path().string());
  EXPECT_EQ(s.face_count, 256);
  EXPECT_EQ(s.origin, dir.path().string());
  EXPECT_DOUBLE_EQ(s.span_seconds, 0.0);  // a fixed sun has no span
}

TEST(SkySource, NoSkyJsonLeavesTheFaceCountToTheLightIds) {
  test::TempDir dir;
  write_sky_outputs(small_sky(16), dir.path().string(), 32);
  std::filesystem::remove(dir / "sky.json");
  EXPECT_EQ(read_sky_directory(dir.path().string()).face_count, 0);
}

TEST(SkySource, ABadFaceCountInSkyJsonNamesTheFile) {
  test::TempDir dir;
  write_sky_outputs(small_sky(64), dir.path().string(), 32);
  replace_in_file(dir / "sky.json", "\"p\": 64", "\"p\": 100");
  try {
    read_sky_directory(dir.path().string());
    FAIL() << "p = 100 accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sky.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("100"), std::string::npos) << e.what();
  }
}
