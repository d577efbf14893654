// The ground plane's files (score/ground_output.h): the EXR is a top view with north up
// and east right, its header carries the grid, and the CSV and summary agree with it.
#include "test_util.h"

#include "skyleaf/report/exr.h"
#include "skyleaf/score/ground_output.h"
#include "skyleaf/score/scatter_output.h"

#include <gtest/gtest.h>

namespace skyleaf {
namespace {

// 3 × 2 cells of 1 m from (10, 20), one bright cell in the north-east corner.
GroundScore corner_ground() {
  GroundScore g;
  g.albedo = 0.25;
  g.map.grid.x0_m = 10.0;
  g.map.grid.y0_m = 20.0;
  g.map.grid.cell_x_m = g.map.grid.cell_y_m = 1.0;
  g.map.grid.nx = 3;
  g.map.grid.ny = 2;
  SensorLight shaded;
  shaded.sky_open_w_m2 = 60.0;  // what every cell would get with no plant
  g.map.cells.assign(6, shaded);
  g.map.cells[5].sun_w_m2 = 600.0;  // ix = 2 (east), iy = 1 (north)
  g.map.cells[5].sky_w_m2 = 60.0;
  g.map.open.sun_w_m2 = 600.0;
  g.map.open.sky_w_m2 = g.map.open.sky_open_w_m2 = 60.0;
  return g;
}

TEST(GroundOutput, TheMapIsATopViewNorthUpEastRight) {
  test::TempDir dir;
  SkySource sky;
  const std::vector<std::string> files = write_ground_outputs(corner_ground(), sky, dir / "", "plant");
  ASSERT_EQ(files.size(), 3u);
  ExrMetadata meta;
  const FloatImage im = read_exr(dir / "plant.ground.exr", &meta);
  ASSERT_EQ(im.width, 3);
  ASSERT_EQ(im.height, 2);
  EXPECT_EQ(im.at(2, 0), 660.0f) << "row 0 is the north row, the last column the east one";
  EXPECT_EQ(im.at(0, 1), 0.0f);
  bool found = false;
  for (const auto& [name, value] : meta.numbers)
    if (name == "skyleafX0_m") found = value == 10.0;
  EXPECT_TRUE(found);
  const std::string csv = test::read_file(dir / "plant.ground.csv");
  EXPECT_NE(csv.find("2,1,12.5,21.5,660,600,60,,1\n"), std::string::npos) << csv;  // no sun: an empty gap cell
  const nlohmann::ordered_json j = ground_plane_json(corner_ground(), sky);
  EXPECT_DOUBLE_EQ(j["mean_irradiance_w_m2"]["total"].get<double>(), 110.0);
  EXPECT_EQ(j["gap_fraction"]["sun"], "undefined");
  EXPECT_DOUBLE_EQ(j["gap_fraction"]["sky"].get<double>(), 1.0 / 6.0);
}

double metadata_number(const ExrMetadata& meta, const std::string& name, bool* found) {
  *found = false;
  for (const auto& [key, value] : meta.numbers)
    if (key == name) {
      *found = true;
      return value;
    }
  return 0.0;
}

TEST(GroundOutput, TheHeaderHoldsTheAlbedoUsed) {
  // Without optics, the sky's broadband albedo; with the plane in the scattering, the
  // optics file's per band and no broadband one (it was not used).
  test::TempDir dir;
  SkySource sky;
  bool found = false;
  write_ground_outputs(corner_ground(), sky, dir / "", "sky");
  ExrMetadata meta;
  read_exr(dir / "sky.ground.exr", &meta);
  EXPECT_EQ(metadata_number(meta, "skyleafAlbedo", &found), 0.25);
  EXPECT_TRUE(found);
  write_ground_outputs(corner_ground(), sky, dir / "", "optics", {{"par", 0.147}, {"far-red", 0.31}});
  meta = {};
  read_exr(dir / "optics.ground.exr", &meta);
  metadata_number(meta, "skyleafAlbedo", &found);
  EXPECT_FALSE(found) << "the sky's albedo was not used";
  EXPECT_EQ(metadata_number(meta, "skyleafAlbedo_par", &found), 0.147);
  EXPECT_TRUE(found);
  EXPECT_EQ(metadata_number(meta, "skyleafAlbedo_" + band_column_prefix("far-red"), &found), 0.31);
  EXPECT_TRUE(found);
  bool source = false;
  for (const auto& [key, value] : meta.strings) source |= key == "skyleafAlbedoSource" && value.find("optics") != std::string::npos;
  EXPECT_TRUE(source);
}

}  // namespace
}  // namespace skyleaf
