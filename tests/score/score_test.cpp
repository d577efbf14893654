// score_plant and its parts: one prepared plant traced under several skies and receiver
// sets gives what score_plant gives for each alone.
#include "skyleaf/score/score.h"

#include "skyleaf/core/error.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <fstream>

namespace skyleaf {
namespace {

SkySource fixed_sun_sky(double zenith_deg, int lights) {
  SkyConditions c;
  c.timing = SunTiming::kFixed;
  c.sun_zenith_rad = deg_to_rad(zenith_deg);
  c.sun_azimuth_rad = deg_to_rad(180.0);
  c.dhi_w_m2 = 100.0;
  c.dni_w_m2 = 800.0;
  DiscretizeOptions o;
  o.lights = lights;
  return sky_source(make_sky(c, o));
}

TEST(Score, APreparedPlantTracesLikeScorePlant) {
  test::TempDir dir;
  std::ofstream(dir / "p.obj") << "v -0.5 -0.5 0\nv 0.5 -0.5 0\nv 0.5 0.5 0\nv -0.5 0.5 0\n"
                                  "v -0.3 -0.3 0.3\nv 0.3 -0.3 0.3\nv 0.3 0.3 0.3\nv -0.3 0.3 0.3\n"
                                  "g lower\nf 1 2 3 4\ng upper\nf 5 6 7 8\n";
  PreparedPlant plant = load_plant(dir / "p.obj", {});
  build_scene(plant);
  ASSERT_TRUE(plant.scene);
  for (const SkySource& sky : {fixed_sun_sky(20.0, 16), fixed_sun_sky(60.0, 64)})
    for (const std::string receivers : {"", "upper"}) {
      ScoreOptions o;
      o.receivers = receivers;
      o.flux.samples = 4;
      const PlantScore alone = score_plant(dir / "p.obj", sky, o);
      const PlantScore shared = trace_plant(plant, select_receivers(plant.mesh, receivers), sky, o);
      ASSERT_EQ(alone.leaves.size(), shared.leaves.size());
      EXPECT_EQ(alone.leaves.size(), receivers.empty() ? 2u : 1u);
      for (std::size_t l = 0; l < alone.leaves.size(); ++l) {
        EXPECT_EQ(alone.leaves[l].flux_w, shared.leaves[l].flux_w) << "leaf " << l << " must be bit-identical";
        EXPECT_EQ(alone.leaves[l].flux_sun_w, shared.leaves[l].flux_sun_w);
      }
      EXPECT_EQ(alone.flux.rays, shared.flux.rays);
      EXPECT_EQ(alone.mesh.triangle_count(), shared.mesh.triangle_count());
      EXPECT_GT(alone.flux.rays, 0u);
    }
  // The upper leaf is unshaded: its front receives (DHI + DNI)·A under the sun at the
  // zenith (its back gets the ground light, not checked here).
  const PlantScore s = trace_plant(plant, select_receivers(plant.mesh, "upper"), fixed_sun_sky(0.0, 64), {});
  EXPECT_NEAR(s.leaves[0].flux_front_w, 900.0 * 0.36, 1e-6 * 900.0 * 0.36);
}

TEST(Score, ReceiversPatternsAreBoundedLikeOpticsPatterns) {
  Mesh mesh;
  mesh.leaves.resize(1);
  mesh.leaves[0].name = "leaf";
  try {
    select_receivers(mesh, "((a{99}){99}){99}");
    ADD_FAILURE() << "a pattern of a million states was compiled";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--receivers: pattern '((a{99}){99}){99}': its repetition counts multiply to more than 1000");
  }
}

TEST(Score, TracingNeedsTheScene) {
  test::TempDir dir;
  std::ofstream(dir / "t.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  const PreparedPlant plant = load_plant(dir / "t.obj", {});
  EXPECT_THROW(trace_plant(plant, {1}, fixed_sun_sky(0.0, 4), {}), std::logic_error);
}

}  // namespace
}  // namespace skyleaf
