#include "skyleaf/sky/discretize.h"

#include "skyleaf/core/error.h"
#include "skyleaf/sky/face_quadrature.h"
#include "skyleaf/sky/sky.h"

#include <gtest/gtest.h>

namespace skyleaf {
namespace {

SkyConditions fixed_sun(const std::string& model, double zenith_deg, double azimuth_deg = 180.0) {
  SkyConditions c;
  c.model = parse_sky_model(model);
  c.relative = true;
  c.timing = SunTiming::kFixed;
  c.sun_zenith_rad = deg_to_rad(zenith_deg);
  c.sun_azimuth_rad = deg_to_rad(azimuth_deg);
  return c;
}

DiscretizeOptions lights(int p, ExcitanceRule rule = ExcitanceRule::kMoment) {
  DiscretizeOptions o;
  o.lights = p;
  o.rule = rule;
  o.ground = GroundRule::kNone;
  return o;
}

TEST(Discretize, UniformAndOvercastAreExactToOneInABillion) {
  for (int p : {16, 256, 4096, 65536}) {
    const Sky u = make_sky(fixed_sun("uniform", 30.0), lights(p));
    EXPECT_NEAR(u.budget.lights_horizontal, kPi, 1e-9 * kPi) << "uniform, p = " << p;
    EXPECT_NEAR(u.budget.exact_horizontal, kPi, 1e-12 * kPi);
    const Sky o = make_sky(fixed_sun("overcast", 30.0), lights(p));
    EXPECT_NEAR(o.budget.lights_horizontal, 7.0 * kPi / 9.0, 1e-9 * kPi) << "overcast, p = " << p;
    EXPECT_NEAR(o.budget.exact_horizontal, 7.0 * kPi / 9.0, 1e-12 * kPi);
  }
}

TEST(Discretize, UniformSkyMomentsAreTheFacesExactMoments) {
  const Sky u = make_sky(fixed_sun("uniform", 0.0), lights(256));
  const std::vector<SphericalTriangle> faces = hemisphere_faces(256);
  ASSERT_EQ(u.lights.size(), faces.size());
  for (const Light& l : u.lights) {
    const Vec3 m = first_moment(faces[static_cast<std::size_t>(l.id)]);
    EXPECT_NEAR(l.excitance, glm::length(m), 1e-10 * glm::length(m));
    EXPECT_NEAR(glm::dot(l.direction, glm::normalize(m)), 1.0, 1e-12);
  }
}

// The acceptance figure: every CIE type, every sun from the zenith to 89.9°,
// p ≥ 256: the lights' horizontal irradiance within 0.01 % of the exact value.
TEST(Discretize, MomentLightsWithinOneInTenThousandForEveryCieSky) {
  double worst = 0.0;
  std::string where;
  for (int p : {256, 1024, 4096, 16384, 65536})
    for (int type = 1; type <= 15; ++type)
      for (double z0 : {0.0, 15.0, 45.0, 75.0, 89.9}) {
        const Sky s = make_sky(fixed_sun("cie:" + std::to_string(type), z0, 123.0), lights(p));
        const double err = std::abs(s.budget.relative_difference);
        if (err > worst) {
          worst = err;
          where = "cie:" + std::to_string(type) + " sun " + std::to_string(z0) + " p " + std::to_string(p);
        }
      }
  EXPECT_LT(worst, 1e-4) << "worst " << worst << " at " << where;
}

TEST(Discretize, CornersIsSolidAngleTimesPaper) {
  const Sky paper = make_sky(fixed_sun("paper-clear", 40.0), lights(64, ExcitanceRule::kPaper));
  const Sky corners = make_sky(fixed_sun("paper-clear", 40.0), lights(64, ExcitanceRule::kCorners));
  ASSERT_EQ(paper.lights.size(), corners.lights.size());
  for (std::size_t k = 0; k < paper.lights.size(); ++k) {
    EXPECT_NEAR(corners.lights[k].excitance, paper.lights[k].excitance * paper.lights[k].solid_angle_sr, 1e-14);
    EXPECT_EQ(corners.lights[k].direction, paper.lights[k].direction);
  }
}

TEST(Discretize, EveryLightIsFiniteAndUnitForExtremeSuns) {
  for (double z0 : {0.0, 1e-7, 89.99, 90.0, 90.01, 135.0, 180.0})
    for (const char* model : {"paper-clear", "cie:1", "cie:15", "overcast"})
      for (ExcitanceRule rule : {ExcitanceRule::kMoment, ExcitanceRule::kCorners, ExcitanceRule::kPaper}) {
        const Sky s = make_sky(fixed_sun(model, z0), lights(1024, rule));
        for (const Light& l : s.lights) {
          ASSERT_TRUE(std::isfinite(l.excitance) && l.excitance > 0.0) << model << " " << z0;
          ASSERT_NEAR(glm::length(l.direction), 1.0, 1e-12);
          ASSERT_GE(l.direction.z, 0.0);
        }
        EXPECT_TRUE(std::isfinite(s.budget.relative_difference));
      }
}

TEST(Discretize, MomentQuadratureConvergesWithSubLevels) {
  // The default sub-levels agree with two more levels to 2e-6 per face on a peaked
  // sky, 5e-5 on the faces that hold the indicatrix's cusp at the sun.
  const SkyConditions c = fixed_sun("cie:12", 20.0);
  const Vec3 sun = direction_from_zenith_azimuth(c.sun_zenith_rad, c.sun_azimuth_rad);
  for (int p : {64, 256, 4096}) {
    DiscretizeOptions a = lights(p), b = lights(p);
    b.quadrature_sub_levels = moment_sub_levels(p) + 2;
    const Sky sa = make_sky(c, a), sb = make_sky(c, b);
    const std::vector<SphericalTriangle> faces = hemisphere_faces(p);
    ASSERT_EQ(sa.lights.size(), sb.lights.size());
    for (std::size_t k = 0; k < sa.lights.size(); ++k) {
      const double tol = contains(faces[k], sun) ? 5e-5 : 2e-6;
      EXPECT_NEAR(sa.lights[k].excitance, sb.lights[k].excitance, tol * sb.lights[k].excitance) << p << " " << k;
      EXPECT_NEAR(glm::dot(sa.lights[k].direction, sb.lights[k].direction), 1.0, 1e-10);
    }
    EXPECT_NEAR(sa.budget.lights_horizontal, sb.budget.lights_horizontal, 1e-7 * sb.budget.lights_horizontal);
  }
}

TEST(Discretize, SunLightsMergeKeepingTheirVectorSum) {
  std::vector<SkyInstant> instants;
  for (int i = 0; i < 100; ++i) {
    SkyInstant s;
    s.weight = 0.01;
    s.sun = direction_from_zenith_azimuth(deg_to_rad(30.0 + 0.01 * i), deg_to_rad(180.0 + 0.02 * i));
    s.sun_zenith_rad = zenith_of(s.sun);
    s.dni_w_m2 = 800.0 + i;
    instants.push_back(s);
  }
  Vec3 expected{0.0};
  for (const SkyInstant& s : instants) expected += s.weight * s.dni_w_m2 * s.sun;
  for (double merge : {0.0, 0.25, 5.0}) {
    const std::vector<Light> sun = sun_path_lights(instants, merge, 256);
    Vec3 sum{0.0};
    for (const Light& l : sun) sum += l.excitance * l.direction;
    EXPECT_NEAR(glm::length(sum - expected), 0.0, 1e-9 * glm::length(expected)) << merge;
    if (merge == 0.0) {
      EXPECT_EQ(sun.size(), 100u);
    }
    if (merge == 5.0) {
      EXPECT_EQ(sun.size(), 1u);
    }
    EXPECT_EQ(sun.front().id, 256);
  }
}

TEST(Discretize, GroundLightRules) {
  SkyConditions c = fixed_sun("cie:12", 30.0);
  c.relative = false;
  c.dhi_w_m2 = 100.0;
  c.dni_w_m2 = 800.0;
  DiscretizeOptions o = lights(256);
  o.ground = GroundRule::kPhysical;
  o.albedo = 0.25;
  const Sky phys = make_sky(c, o);
  const Light& g = phys.lights.back();
  ASSERT_EQ(g.kind, LightKind::kGround);
  EXPECT_EQ(g.direction, Vec3(0, 0, -1));
  EXPECT_NEAR(g.excitance, 0.25 * (100.0 + 800.0 * std::cos(deg_to_rad(30.0))), 1e-9);

  o.ground = GroundRule::kPaper;
  const Sky paper = make_sky(c, o);
  double sum = 0.0;
  for (const Light& l : paper.lights)
    if (l.kind == LightKind::kSky) sum += l.excitance;
  EXPECT_NEAR(paper.lights.back().excitance, 0.25 * sum, 1e-12 * sum);

  o.ground = GroundRule::kPhysical;
  o.albedo = 0.0;  // a ground that reflects nothing is not emitted
  EXPECT_NE(make_sky(c, o).lights.back().kind, LightKind::kGround);
  o.ground = GroundRule::kNone;
  o.albedo = 0.5;
  EXPECT_NE(make_sky(c, o).lights.back().kind, LightKind::kGround);
}

TEST(Discretize, AbsoluteSkyCarriesTheGivenDhiAndDni) {
  SkyConditions c = fixed_sun("cie:7", 50.0, 90.0);
  c.relative = false;
  c.dhi_w_m2 = 210.0;
  c.dni_w_m2 = 640.0;
  const Sky s = make_sky(c, lights(1024));
  EXPECT_NEAR(s.budget.exact_horizontal, 210.0, 1e-9);
  EXPECT_NEAR(s.budget.lights_horizontal, 210.0, 1e-4 * 210.0);
  EXPECT_NEAR(s.budget.sun_horizontal, 640.0 * std::cos(deg_to_rad(50.0)), 1e-9);
  ASSERT_EQ(s.budget.sun_lights, 1);
}

TEST(Discretize, BadOptionsNameTheNearestValidLightCounts) {
  DiscretizeOptions o = lights(100);
  try {
    validate(o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("64 256"), std::string::npos) << e.what();
  }
  o = lights(256);
  o.albedo = 1.5;
  EXPECT_THROW(validate(o), InputError);
  o.albedo = -0.1;
  EXPECT_THROW(validate(o), InputError);
}

}  // namespace
}  // namespace skyleaf
