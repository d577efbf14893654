// The baseline skies: N equal lights, the published turtles, their scaling to a
// horizontal irradiance, and the names they are asked for by.
#include "skyleaf/sky/baseline_sky.h"

#include "skyleaf/core/error.h"

#include <gtest/gtest.h>

#include <cmath>

namespace skyleaf {
namespace {

double horizontal(const std::vector<Light>& lights) {
  double h = 0.0;
  for (const Light& l : lights) h += l.excitance * std::max(0.0, l.direction.z);
  return h;
}

TEST(BaselineSky, UniformHasNEqualLightsWithTheGivenHorizontalIrradiance) {
  for (int n : {1, 2, 9, 32, 100, 1000}) {
    const std::vector<Light> lights = baseline_lights(parse_baseline("uniform:" + std::to_string(n)), 123.0);
    ASSERT_EQ(lights.size(), static_cast<std::size_t>(n));
    for (const Light& l : lights) {
      EXPECT_EQ(l.kind, LightKind::kSky);
      EXPECT_EQ(l.excitance, lights.front().excitance) << "identical intensity, bit for bit";
      EXPECT_NEAR(glm::length(l.direction), 1.0, 1e-14);
      EXPECT_GT(l.direction.z, 0.0) << "upper hemisphere, above the horizon";
      EXPECT_NEAR(l.solid_angle_sr, kTwoPi / n, 1e-15);
    }
    EXPECT_NEAR(horizontal(lights), 123.0, 1e-12 * 123.0) << n;
    // The bands' midpoints average cos θ = 1/2 exactly, so E = 2·H/N: the uniform-radiance
    // sky's L·2π/N with πL = H, not merely a rescaled layout.
    EXPECT_NEAR(lights.front().excitance, 2.0 * 123.0 / n, 1e-12 * 123.0) << n;
  }
}

TEST(BaselineSky, UniformLayoutIsTheDocumentedGoldenSpiral) {
  // docs/compare.md lists these (elevation, azimuth) for N = 9 and 32.
  const std::vector<Vec3> d9 = uniform_directions(9);
  EXPECT_NEAR(90.0 - rad_to_deg(zenith_of(d9[0])), 70.81, 0.005);
  EXPECT_NEAR(rad_to_deg(azimuth_of(d9[0])), 0.0, 1e-12);
  EXPECT_NEAR(90.0 - rad_to_deg(zenith_of(d9[4])), 30.00, 0.005);
  EXPECT_NEAR(rad_to_deg(azimuth_of(d9[4])), 190.03, 0.005);
  EXPECT_NEAR(90.0 - rad_to_deg(zenith_of(d9[8])), 3.18, 0.005);
  EXPECT_NEAR(rad_to_deg(azimuth_of(d9[8])), 20.06, 0.005);
  const std::vector<Vec3> d32 = uniform_directions(32);
  EXPECT_NEAR(90.0 - rad_to_deg(zenith_of(d32[31])), 0.90, 0.005);
  EXPECT_NEAR(rad_to_deg(azimuth_of(d32[31])), 302.74, 0.005);
  // Even: every light's nearest neighbour is between 0.85 and 1.05 of the spacing
  // √(2π/N) an ideal packing would have (a ring layout fails this near the zenith).
  for (int n : {9, 32, 256}) {
    const std::vector<Vec3> d = uniform_directions(n);
    const double spacing = std::sqrt(kTwoPi / n);
    for (std::size_t i = 0; i < d.size(); ++i) {
      double nearest = kPi;
      for (std::size_t j = 0; j < d.size(); ++j)
        if (j != i) nearest = std::min(nearest, safe_acos(glm::dot(d[i], d[j])));
      EXPECT_GT(nearest, 0.85 * spacing) << "N " << n << " light " << i;
      EXPECT_LT(nearest, 1.05 * spacing) << "N " << n << " light " << i;
    }
  }
}

TEST(BaselineSky, UniformOfOneIsOneLightAtThirtyDegrees) {
  const std::vector<Vec3> d = uniform_directions(1);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NEAR(d[0].z, 0.5, 1e-15);
  const std::vector<Light> l = baseline_lights(parse_baseline("uniform:1"), 50.0);
  EXPECT_NEAR(l[0].excitance, 100.0, 1e-12);
}

TEST(BaselineSky, TurtlesMatchCaribusPublishedDirectionsAndWeights) {
  // Rows of openalea-incubator/caribu src/alinea/caribu_wralea/data/Turtle46soc.light:
  // weight and propagation vector (dx dy dz); the light comes from −d.
  struct Row {
    std::size_t index;
    double w, dx, dy, dz;
  };
  const std::vector<Row> rows46 = {{0, 0.0043, 0.9647, 0.2091, -0.1604},
                                   {12, 0.0055, -0.9823, 0, -0.1876},
                                   {21, 0.0197, 0.5649, 0.6437, -0.5162},
                                   {44, 0.0495, 0.1099, -0.3383, -0.9346},
                                   {45, 0.0481, 0, 0, -1}};
  const std::vector<TurtleSector> t46 = turtle_sectors(46, TurtleWeights::kStandardOvercast);
  ASSERT_EQ(t46.size(), 46u);
  for (const Row& r : rows46) {
    EXPECT_EQ(t46[r.index].weight, r.w) << r.index;
    EXPECT_NEAR(t46[r.index].direction.x, -r.dx, 1.5e-4) << r.index;
    EXPECT_NEAR(t46[r.index].direction.y, -r.dy, 1.5e-4) << r.index;
    EXPECT_NEAR(t46[r.index].direction.z, -r.dz, 1.5e-4) << r.index;
  }
  // Turtle16uoc.light, first row and the zenith.
  const std::vector<TurtleSector> t16 = turtle_sectors(16, TurtleWeights::kUniformOvercast);
  ASSERT_EQ(t16.size(), 16u);
  EXPECT_EQ(t16[0].weight, 0.1173);
  EXPECT_NEAR(t16[0].direction.z, 1.0, 1e-12);
  EXPECT_NEAR(t16[11].direction.x, -0.7947, 1.5e-4);
  EXPECT_NEAR(t16[11].direction.y, -0.5774, 1.5e-4);
  // Every table entry is filled (a short initializer list would leave zeros) and the
  // published weights sum to about 1.
  for (int sectors : {16, 46})
    for (TurtleWeights w : {TurtleWeights::kStandardOvercast, TurtleWeights::kUniformOvercast}) {
      double sum = 0.0;
      for (const TurtleSector& s : turtle_sectors(sectors, w)) {
        EXPECT_GT(s.weight, 0.0);
        EXPECT_GT(s.elevation_deg, 9.0);
        EXPECT_NEAR(glm::length(s.direction), 1.0, 1e-12);
        sum += s.weight;
      }
      EXPECT_NEAR(sum, 1.0, 1e-3) << sectors;
    }
  EXPECT_THROW(turtle_sectors(17, TurtleWeights::kUniformOvercast), InputError);
}

TEST(BaselineSky, TurtleLightsCarryTheHorizontalIrradianceInThePublishedShares) {
  for (const char* name : {"turtle:16", "turtle:46", "turtle:16:uoc", "turtle:46:soc"}) {
    const BaselineSpec spec = parse_baseline(name);
    const std::vector<Light> lights = baseline_lights(spec, 80.0);
    const std::vector<TurtleSector> sectors = turtle_sectors(spec.lights, spec.weights);
    ASSERT_EQ(lights.size(), sectors.size()) << name;
    double wsum = 0.0;
    for (const TurtleSector& s : sectors) wsum += s.weight;
    EXPECT_NEAR(horizontal(lights), 80.0, 1e-12 * 80.0) << name;
    for (std::size_t k = 0; k < lights.size(); ++k)
      EXPECT_NEAR(lights[k].excitance * lights[k].direction.z, 80.0 * sectors[k].weight / wsum, 1e-12) << name << k;
  }
}

TEST(BaselineSky, ZeroHorizontalGivesDarkLights) {
  for (const Light& l : baseline_lights(parse_baseline("uniform:9"), 0.0)) EXPECT_EQ(l.excitance, 0.0);
}

TEST(BaselineSky, NamesParseToCanonicalNamesLabelsAndKeys) {
  const BaselineSpec u = parse_baseline("uniform:32");
  EXPECT_EQ(u.kind, BaselineKind::kUniform);
  EXPECT_EQ(u.lights, 32);
  EXPECT_EQ(u.name(), "uniform:32");
  EXPECT_EQ(u.label(), "uniform-32 (reconstruction)");
  EXPECT_EQ(u.key(), "uniform_32");
  const BaselineSpec t = parse_baseline("turtle:46");
  EXPECT_EQ(t.kind, BaselineKind::kTurtle);
  EXPECT_EQ(t.weights, TurtleWeights::kStandardOvercast);
  EXPECT_EQ(t.name(), "turtle:46");
  EXPECT_EQ(parse_baseline("turtle:46:soc").name(), "turtle:46");
  EXPECT_EQ(t.label(), "turtle-46 SOC (CARIBU)");
  const BaselineSpec tu = parse_baseline("turtle:16:uoc");
  EXPECT_EQ(tu.name(), "turtle:16:uoc");
  EXPECT_EQ(tu.key(), "turtle_16_uoc");
  EXPECT_EQ(tu.label(), "turtle-16 UOC (CARIBU)");
  EXPECT_EQ(parse_baseline("uniform:1").lights, 1);
  EXPECT_EQ(parse_baseline("uniform:65536").lights, 65536);
}

TEST(BaselineSky, BadNamesAreInputErrors) {
  for (const char* bad : {"uniform:0", "uniform:", "uniform:-3", "uniform:+9", "uniform: 9", "uniform:9x", "uniform:9.0",
                          "uniform:65537", "uniform:99999999999", "turtle:17", "turtle:0", "turtle:", "turtle:46:foo",
                          "turtle:46:", "turtle:46:soc:x", "foo", "", "uniform", "UNIFORM:9", "turtle46", ":9"}) {
    try {
      parse_baseline(bad);
      ADD_FAILURE() << "'" << bad << "' was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("uniform:N"), std::string::npos) << "names the accepted forms: " << e.what();
    }
  }
}

}  // namespace
}  // namespace skyleaf
