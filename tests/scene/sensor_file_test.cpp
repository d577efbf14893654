// The sensor file (scene/sensor_file.h): points and bars, and every bad row named by line.
#include "skyleaf/core/error.h"
#include "skyleaf/scene/sensor_file.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace skyleaf {
namespace {

TEST(SensorFile, ReadsPointsAndBars) {
  const std::vector<SensorSpec> s = parse_sensor_csv(
      "# two sensors\nname,x,y,z,nx,ny,nz,x2,y2,z2,points\n"
      "top,0,0,2,0,0,5,,,,\n"
      "\"bar, low\",-0.5,0,0.1,0,0,1,0.5,0,0.1,11\n",
      "s.csv");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].name, "top");
  EXPECT_FALSE(s[0].is_bar());
  EXPECT_EQ(s[0].normal, Vec3(0, 0, 1)) << "normalised";
  EXPECT_EQ(s[0].line, 3u);
  EXPECT_EQ(s[1].name, "bar, low");
  EXPECT_EQ(s[1].points, 11);
  EXPECT_EQ(sensor_point(s[1], 0), Vec3(-0.5, 0, 0.1));
  EXPECT_EQ(sensor_point(s[1], 10), Vec3(0.5, 0, 0.1));
  EXPECT_NEAR(sensor_point(s[1], 5).x, 0.0, 1e-15);
}

TEST(SensorFile, PointSensorsNeedOnlySevenColumnsInAnyOrder) {
  const std::vector<SensorSpec> s = parse_sensor_csv("nz,ny,nx,z,y,x,name\n-1,0,0,1,2,3,down\n", "s.csv");
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].position_m, Vec3(3, 2, 1));
  EXPECT_EQ(s[0].normal, Vec3(0, 0, -1));
}

TEST(SensorFile, BadFilesNameTheFileAndLine) {
  const std::string h = "name,x,y,z,nx,ny,nz,x2,y2,z2,points\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {h + "a,0,0,x1,0,0,1,,,,\n", "s.csv:2:7: z 'x1' is not a finite number"},
      {h + "a,0,0,nan,0,0,1,,,,\n", "s.csv:2:7: z 'nan' is not a finite number"},
      {h + "a,0,0,0,0,0,0,,,,\n", "s.csv:2: the normal (0, 0, 0) has no direction"},
      {h + "a,0,0,0,0,0,inf,,,,\n", "s.csv:2:13: nz 'inf' is not a finite number"},
      {h + "a,0,0,0,1e200,1e200,0,,,,\n", "s.csv:2: the normal"},
      {h + "a,0,0,0,0,0,1,1,0,0,1\n", "s.csv:2:21: points '1' must be an integer from 2"},
      {h + "a,0,0,0,0,0,1,1,0,0,2.5\n", "s.csv:2:21: points '2.5' must be an integer"},
      {h + "a,0,0,0,0,0,1,0,0,0,5\n", "s.csv:2: the bar's two ends are the same point"},
      {h + "a,0,0,0,0,0,1,1,,0,5\n", "s.csv:2: a bar needs all of x2,y2,z2,points"},
      {h + "a,0,0,0,0,0,1,,,,\na,1,0,0,0,0,1,,,,\n", "s.csv:3:1: sensor name 'a' twice"},
      {h + ",0,0,0,0,0,1,,,,\n", "s.csv:2:1: a sensor needs a name"},
      {h + "a,0,0,0,0,0,1\n", "s.csv:2: 7 cells, the header has 11"},
      {"name,x,y,z,nx,ny,nz,colour\n", "s.csv:1:21: unknown column 'colour'"},
      {"name,x,y,z,nx,ny,nz,z\n", "s.csv:1:21: column 'z' twice"},
      {"name,x,y,z,nx,ny\n", "s.csv:1: the header needs a 'nz' column"},
      {"name,x,y,z,nx,ny,nz,points\n", "s.csv:1: a bar needs all of x2,y2,z2,points"},
      {h, "s.csv: the sensor file has a header but no sensor"},
      {"# nothing\n", "s.csv: empty sensor file"},
  };
  for (const auto& [text, message] : cases) {
    try {
      parse_sensor_csv(text, "s.csv");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what() << "\n  wanted: " << message;
    }
  }
}

TEST(SensorFile, RefusesMorePointsThanTheCap) {
  std::string text = "name,x,y,z,nx,ny,nz,x2,y2,z2,points\n";
  for (int i = 0; i < 11; ++i) text += "b" + std::to_string(i) + ",0,0,0,0,0,1,1,0,0,100000\n";
  EXPECT_THROW(parse_sensor_csv(text, "s.csv"), InputError);
}

}  // namespace
}  // namespace skyleaf
