#include "skyleaf/sky/sky_hierarchy.h"

#include "skyleaf/study/adaptive_study.h"
#include "skyleaf/core/error.h"
#include "skyleaf/sky/hemisphere.h"
#include "skyleaf/sky/sky.h"

#include <gtest/gtest.h>

#include <random>

namespace skyleaf {
namespace {

// The skies of the accuracy study (accuracy_study.h): a clear summer morning with
// the sun, and an overcast sky without one.
Sky clear_sky(int p) { return make_accuracy_sky(default_accuracy_skies().at(0), p); }

Vec3 random_unit(std::mt19937& gen) {
  std::normal_distribution<double> g;
  return glm::normalize(Vec3{g(gen), g(gen), g(gen)});
}

TEST(SkyHierarchy, ChildrenOfFaceIAreFaces4iTo4iPlus3) {
  // The hierarchy order the aggregation relies on, checked through find_face: the
  // face of p holding a direction is the parent (index / 4) of the face of 4p.
  std::mt19937 gen(5);
  for (int p : {4, 16, 64, 256, 1024}) {
    const std::vector<SphericalTriangle> coarse = hemisphere_faces(p), fine = hemisphere_faces(4 * p);
    for (int trial = 0; trial < 300; ++trial) {
      Vec3 d = random_unit(gen);
      d.z = std::abs(d.z);
      const int f = find_face(4 * p, d);
      ASSERT_GE(f, 0);
      EXPECT_EQ(find_face(p, d), f / 4) << "p = " << p;
      EXPECT_TRUE(contains(coarse[static_cast<std::size_t>(f / 4)], d));
    }
    for (std::size_t i = 0; i < coarse.size(); ++i) {
      double children = 0.0;
      for (std::size_t c = 4 * i; c < 4 * i + 4; ++c) children += solid_angle(fine[c]);
      EXPECT_NEAR(children, solid_angle(coarse[i]), 1e-13) << "p = " << p << " face " << i;
    }
  }
}

TEST(SkyHierarchy, MomentExcitanceAndSolidAngleAreConservedPerLevel) {
  const Sky sky = clear_sky(4096);
  const SkyHierarchy h = build_sky_hierarchy(sky.lights, 4096);
  ASSERT_EQ(h.levels.size(), 6u);
  Vec3 moment{0.0};
  double sum = 0.0, omega = 0.0, horizontal = 0.0;
  for (const Light& l : sky.lights)
    if (l.kind == LightKind::kSky) {
      moment += l.excitance * l.direction;
      sum += l.excitance;
      omega += l.solid_angle_sr;
      horizontal += l.excitance * std::max(0.0, l.direction.z);
    }
  EXPECT_NEAR(omega, 2.0 * kPi, 1e-9);  // every face of a clear sky is lit
  for (std::size_t level = 0; level < h.levels.size(); ++level) {
    Vec3 m{0.0};
    double s = 0.0, o = 0.0, hz = 0.0;
    int lights = 0;
    for (const SkyNode& n : h.levels[level]) {
      m += n.moment;
      s += n.excitance_sum;
      o += n.solid_angle_sr;
      lights += n.lights;
      // Each node's light is its moment: E·d = M.
      EXPECT_NEAR(glm::length(n.excitance * n.direction - n.moment), 0.0, 1e-12 * n.excitance);
      EXPECT_LE(n.excitance, n.excitance_sum * (1 + 1e-15));
      hz += n.excitance * std::max(0.0, n.direction.z);
    }
    EXPECT_EQ(h.levels[level].size(), std::size_t{4} << (2 * level));
    EXPECT_EQ(lights, 4096);
    EXPECT_NEAR(glm::length(m - moment), 0.0, 1e-12 * glm::length(moment)) << "level " << level;
    EXPECT_NEAR(s, sum, 1e-12 * sum) << "level " << level;
    EXPECT_NEAR(o, omega, 1e-12) << "level " << level;
    // The horizontal plane faces every sky light: no clipping, so its unshadowed
    // irradiance is the same at every level.
    EXPECT_NEAR(hz, horizontal, 1e-12 * horizontal) << "level " << level;
  }
}

TEST(SkyHierarchy, TiltedPlaneLosesOnlyTheClippingOfStraddlingNodes) {
  const Sky sky = clear_sky(4096);
  const SkyHierarchy h = build_sky_hierarchy(sky.lights, 4096);
  const Vec3 n = direction_from_zenith_azimuth(deg_to_rad(60.0), deg_to_rad(200.0));
  double fine = 0.0;
  for (const SkyNode& k : h.levels.back()) fine += k.excitance * std::max(0.0, glm::dot(n, k.direction));
  double previous = 1e300;
  for (std::size_t level = 0; level + 1 < h.levels.size(); ++level) {
    double coarse = 0.0, straddle_bound = 0.0;
    for (const SkyNode& k : h.levels[level]) {
      coarse += k.excitance * std::max(0.0, glm::dot(n, k.direction));
      const CosineRange cr = cosine_range(k, n);
      if (cr.min < 0.0 && cr.max > 0.0) straddle_bound += k.excitance_sum * std::max(-cr.min, cr.max);
    }
    const double error = std::abs(coarse - fine);
    EXPECT_LE(error, straddle_bound) << "level " << level;
    if (level <= 2) {
      EXPECT_GT(error, 1e-6 * fine) << "level " << level << ": the clipping must show on coarse levels";
    }
    EXPECT_LT(straddle_bound, previous);  // finer levels straddle less
    previous = straddle_bound;
  }
}

TEST(SkyHierarchy, UnshadowedIrradianceIsTheClippedSumOfTheFineLights) {
  const Sky sky = clear_sky(1024);
  const SkyHierarchy h = build_sky_hierarchy(sky.lights, 1024);
  std::mt19937 gen(3);
  for (int trial = 0; trial < 20; ++trial) {
    const Vec3 n = random_unit(gen);
    for (int level = 0; level < static_cast<int>(h.levels.size()); ++level) {
      const std::size_t shift = 2 * (h.levels.size() - 1 - static_cast<std::size_t>(level));
      double total = 0.0, fine_total = 0.0;
      for (uint32_t k = 0; k < h.levels[static_cast<std::size_t>(level)].size(); ++k) {
        double fine = 0.0;
        for (std::size_t f = std::size_t{k} << shift; f < std::size_t{k + 1} << shift; ++f)
          fine += h.levels.back()[f].excitance * std::max(0.0, glm::dot(n, h.levels.back()[f].direction));
        const double u = unshadowed_irradiance(h, level, k, n);
        EXPECT_NEAR(u, fine, 1e-12 * std::max(fine, 1.0)) << "level " << level << " node " << k;
        total += u;
        fine_total += fine;
      }
      EXPECT_NEAR(total, fine_total, 1e-12 * fine_total);
    }
  }
}

TEST(SkyHierarchy, FinestLevelIsTheInputAndConesHoldEveryFineDirection) {
  const Sky sky = clear_sky(1024);
  const SkyHierarchy h = build_sky_hierarchy(sky.lights, 1024);
  const std::vector<SkyNode>& fine = h.levels.back();
  for (std::size_t i = 0; i < sky.lights.size(); ++i) {
    const Light& l = sky.lights[i];
    if (l.kind != LightKind::kSky) continue;
    const SkyNode& n = fine[static_cast<std::size_t>(l.id)];
    EXPECT_EQ(n.excitance, l.excitance);
    EXPECT_EQ(n.direction, l.direction);
    EXPECT_EQ(n.cone_rad, 0.0);
    EXPECT_EQ(h.fine_light_index[static_cast<std::size_t>(l.id)], static_cast<int32_t>(i));
    for (std::size_t level = 0; level + 1 < h.levels.size(); ++level) {
      const std::size_t shift = 2 * (h.levels.size() - 1 - level);
      const SkyNode& a = h.levels[level][static_cast<std::size_t>(l.id) >> shift];
      EXPECT_LE(safe_acos(glm::dot(a.direction, l.direction)), a.cone_rad + 1e-12) << "face " << l.id;
    }
  }
  // cosine_range brackets n·d of every fine light below a node.
  std::mt19937 gen(11);
  for (int trial = 0; trial < 50; ++trial) {
    const Vec3 n = random_unit(gen);
    for (std::size_t k = 0; k < h.levels[1].size(); ++k) {
      const CosineRange cr = cosine_range(h.levels[1][k], n);
      for (std::size_t f = 64 * k; f < 64 * k + 64; ++f) {
        const double c = glm::dot(n, fine[f].direction);
        EXPECT_GE(c, cr.min - 1e-12);
        EXPECT_LE(c, cr.max + 1e-12);
      }
    }
  }
}

TEST(SkyHierarchy, CoarseNodesMatchTheMomentRuleOfTheCoarseSky) {
  // Aggregating 4096 faces is the moment rule over their union, which is what the sky
  // computes directly at p = 64 (with its own quadrature): an independent check.
  const SkyHierarchy h = build_sky_hierarchy(clear_sky(4096).lights, 4096);
  const Sky coarse = clear_sky(64);
  const std::vector<SkyNode>& level = h.levels[static_cast<std::size_t>(h.level_of(64))];
  for (const Light& l : coarse.lights) {
    if (l.kind != LightKind::kSky) continue;
    const SkyNode& n = level[static_cast<std::size_t>(l.id)];
    EXPECT_NEAR(n.excitance, l.excitance, 2e-4 * l.excitance) << "face " << l.id;
    EXPECT_GT(glm::dot(n.direction, l.direction), std::cos(1e-3)) << "face " << l.id;
    EXPECT_NEAR(n.solid_angle_sr, l.solid_angle_sr, 1e-12);
  }
}

TEST(SkyHierarchy, DarkFacesAreLeftOutAndBadLightsRejected) {
  std::vector<Light> lights;
  for (int id : {0, 5, 17, 63}) {
    Light l;
    l.id = id;
    l.excitance = 1.0 + id;
    l.direction = glm::normalize(Vec3{0.1 * id, 0.2, 1.0});
    l.solid_angle_sr = 0.1;
    lights.push_back(l);
  }
  Light sun;
  sun.kind = LightKind::kSun;
  sun.id = 64;
  sun.excitance = 500;
  lights.push_back(sun);
  const SkyHierarchy h = build_sky_hierarchy(lights, 64);
  // Top face i holds faces 16i … 16i+15 of p = 64: 0 and 5 below face 0, 17 below 1, 63 below 3.
  EXPECT_EQ(h.levels[0][0].lights, 2);
  EXPECT_EQ(h.levels[0][1].lights, 1);
  EXPECT_EQ(h.levels[0][3].lights, 1);
  EXPECT_EQ(h.levels[0][2].lights, 0);
  EXPECT_EQ(h.levels[0][2].excitance, 0.0);
  EXPECT_EQ(h.levels[1][4].lights, 1);  // face 17's parent is face 4 of p = 16
  EXPECT_EQ(h.levels[1][2].lights, 0);  // faces 8 … 11 are dark
  EXPECT_EQ(h.levels[1][2].excitance, 0.0);
  EXPECT_EQ(h.fine_light_index[1], -1);
  EXPECT_NEAR(h.levels[0][0].excitance_sum, 1 + 6, 1e-15);
  EXPECT_NEAR(h.levels[0][1].excitance, 18, 1e-14);

  std::vector<Light> bad = lights;
  bad[1].id = 64;
  EXPECT_THROW(build_sky_hierarchy(bad, 64), InputError);
  bad = lights;
  bad[1].id = 0;
  EXPECT_THROW(build_sky_hierarchy(bad, 64), InputError);
  bad = lights;
  bad[2].excitance = -1;
  EXPECT_THROW(build_sky_hierarchy(bad, 64), InputError);
  EXPECT_THROW(build_sky_hierarchy(lights, 100), InputError);
}

TEST(SkyHierarchy, FaceCountDeclaredOrFromTheIds) {
  std::vector<Light> lights(1);
  lights[0].id = 17;
  EXPECT_EQ(sky_face_count(lights, 0), 64);
  EXPECT_EQ(sky_face_count(lights, 4096), 4096);
  EXPECT_THROW(sky_face_count(lights, 16), InputError);   // id 17 is not a face of 16
  EXPECT_THROW(sky_face_count(lights, 100), InputError);  // not a light count
  lights[0].id = 3;
  EXPECT_EQ(sky_face_count(lights, 0), 4);
}

}  // namespace
}  // namespace skyleaf
