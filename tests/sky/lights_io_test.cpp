#include "skyleaf/sky/lights_io.h"

#include "skyleaf/core/error.h"
#include "test_util.h"

#include <gtest/gtest.h>

namespace skyleaf {
namespace {

LightsFile sample() {
  LightsFile f;
  f.lights = {{0, LightKind::kSky, glm::normalize(Vec3{0.1, 0.2, 0.9}), 1.0 / 3.0, 0.0123},
              {5, LightKind::kSun, glm::normalize(Vec3{-0.3, 0.5, 0.4}), 812.5, kSunDiskSolidAngleSr},
              {6, LightKind::kGround, {0, 0, -1}, 40.0, kTwoPi}};
  return f;
}

TEST(LightsIo, RoundTripIsExact) {
  const LightsFile f = sample();
  const LightsFile g = parse_lights_csv(format_lights_csv(f), "x.csv");
  ASSERT_EQ(g.lights.size(), f.lights.size());
  for (std::size_t i = 0; i < f.lights.size(); ++i) {
    EXPECT_EQ(g.lights[i].id, f.lights[i].id);
    EXPECT_EQ(g.lights[i].kind, f.lights[i].kind);
    EXPECT_EQ(g.lights[i].excitance, f.lights[i].excitance);
    EXPECT_EQ(g.lights[i].solid_angle_sr, f.lights[i].solid_angle_sr);
    EXPECT_NEAR(glm::length(g.lights[i].direction - f.lights[i].direction), 0.0, 1e-15);
  }
  EXPECT_FALSE(g.relative);
}

TEST(LightsIo, RelativeModeIsLabelledAndRead) {
  LightsFile f = sample();
  f.relative = true;
  const std::string text = format_lights_csv(f);
  EXPECT_NE(text.find("units of Lz"), std::string::npos);
  EXPECT_TRUE(parse_lights_csv(text, "x.csv").relative);
}

TEST(LightsIo, AcceptsCrlf) {
  std::string text = format_lights_csv(sample());
  std::string crlf;
  for (char c : text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  EXPECT_EQ(parse_lights_csv(crlf, "x.csv").lights.size(), 3u);
}

void expect_error(const std::string& text, const std::string& fragment) {
  try {
    parse_lights_csv(text, "bad.csv");
    ADD_FAILURE() << "accepted: " << text;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.csv:"), std::string::npos) << e.what();
  }
}

TEST(LightsIo, RejectsMalformedRowsNamingTheLine) {
  const std::string h = "id,kind,dx,dy,dz,excitance_w_m2,solid_angle_sr\n";
  expect_error("", "no header");
  expect_error("id,kind\n", "expected the header");
  expect_error(h + "0,sky,0,0,1,1\n", "expected 7 columns");
  expect_error(h + "0,sky,0,0,1,1,0.1,9\n", "expected 7 columns");
  expect_error(h + "0,sky,0,0,1,abc,0.1\n", "excitance_w_m2");
  expect_error(h + "0,sky,0,0,1,nan,0.1\n", "finite");
  expect_error(h + "0,sky,0,0,1,inf,0.1\n", "finite");
  expect_error(h + "0,sky,0,0,2,1,0.1\n", "unit length");
  expect_error(h + "0,sky,0,0,1,-1,0.1\n", "negative");
  expect_error(h + "0,moon,0,0,1,1,0.1\n", "unknown light kind");
  expect_error(h + "0,sky,0,0,1,1,0.1\n0,sky,0,0,1,1,0.1\n", "duplicate light id");
  expect_error(h + "1.5,sky,0,0,1,1,0.1\n", "whole number");
  expect_error(h + "0,sky,0,0,1,1,0.1\n0,sky,0,0,1,1,0.1\n", "bad.csv:3");
  expect_error(h + "0,sky,0,0,1,1" + std::string(1, '\0') + "junk,0.1\n", "excitance_w_m2");  // NUL inside a cell
}

TEST(LightsIo, MissingFileIsAnInputError) {
  EXPECT_THROW(read_lights_csv("/nonexistent/lights.csv"), InputError);
}

}  // namespace
}  // namespace skyleaf
