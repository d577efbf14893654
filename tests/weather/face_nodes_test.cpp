// The basis' fixed face nodes against sky_face_lights, which subdivides each face anew.
#include "skyleaf/sky/discretize.h"
#include "skyleaf/sky/perez_sky.h"
#include "skyleaf/weather/face_nodes.h"
#include "skyleaf/weather/weather_sky.h"

#include <gtest/gtest.h>

#include <vector>

using namespace skyleaf;

TEST(FaceNodes, MomentsEqualSkyFaceLightsMomentRule) {
  SkyModel perez{SkyKind::kPerez, 0};
  perez.perez = perez_sky(150.0, 600.0, deg_to_rad(35.0), 1390.0);
  const Vec3 sun = direction_from_zenith_azimuth(deg_to_rad(35.0), deg_to_rad(160.0));
  for (const SkyModel& model : {perez, SkyModel{SkyKind::kCie, 12}, parse_sky_model("paper-overcast")}) {
    const SkyRadiance radiance(model, {SkyRadiance::term(model, sun, 1.0)});
    for (const auto& [p, levels] : std::vector<std::pair<int, int>>{{256, 0}, {64, 1}, {16, 2}}) {
      const FaceNodes nodes = face_nodes(p, levels);
      ASSERT_EQ(nodes.nodes.size(), static_cast<std::size_t>(p * nodes_per_face(levels)));
      std::vector<Vec3> moments;
      face_moments(nodes, radiance, moments);
      ASSERT_EQ(moments.size(), static_cast<std::size_t>(p));
      std::vector<Vec3> expected(static_cast<std::size_t>(p), Vec3{0.0});
      for (const Light& l : sky_face_lights(radiance, p, ExcitanceRule::kMoment, levels))
        expected[static_cast<std::size_t>(l.id)] = l.excitance * l.direction;
      double worst = 0.0;
      for (int k = 0; k < p; ++k) {
        const Vec3& m = moments[static_cast<std::size_t>(k)];
        const Vec3& e = expected[static_cast<std::size_t>(k)];
        ASSERT_GT(glm::length(e), 0.0) << model.name() << " p " << p << " face " << k;
        worst = std::max(worst, glm::length(m - e) / glm::length(e));
      }
      EXPECT_LT(worst, 1e-12) << model.name() << " p " << p << " levels " << levels;
    }
  }
}

TEST(FaceNodes, TheBasisCarriesTheStepSkiesLevels) {
  // p = 256: a single sky splits each face three times, a step sky once (weather_sky.h).
  EXPECT_EQ(step_quadrature_sub_levels(256, -1), 1);
  EXPECT_EQ(step_quadrature_sub_levels(16, -1), 3);
  EXPECT_EQ(step_quadrature_sub_levels(256, 3), 3);
  const SkyBasis basis = sky_basis(256);
  EXPECT_EQ(basis.nodes.sub_levels, 1);
  EXPECT_EQ(basis.nodes.nodes.size(), 256u * 28u);
  EXPECT_EQ(basis.nodes.ring_z.size(), 1085u);
  EXPECT_EQ(sky_basis(64, 2).nodes.nodes.size(), 64u * 7u * 16u);
  // The nodes of a face weigh its solid angle (the rule is exact for a constant on the
  // flat triangle; see face_quadrature.h).
  double total = 0.0;
  for (const QuadratureNode& n : basis.nodes.nodes) total += n.weight_sr;
  EXPECT_NEAR(total, 2.0 * kPi, 2.0 * kPi * 1e-4);
}
