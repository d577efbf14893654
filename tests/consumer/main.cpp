// Scores a 1 m² horizontal square under a uniform sky and a fixed sun through the
// installed library, and checks the irradiance against the analytic DHI + DNI cos z
// (the moment rule is exact for an unshaded plane). Exit 0 when it agrees to 1e-9.
#include <skyleaf/core/version.h>
#include <skyleaf/score/score.h>
#include <skyleaf/sky/sky.h>
#include <skyleaf/sky/sky_model.h>
#include <skyleaf/sky/sky_source.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

int main(int argc, char** argv) {
  const std::string obj = argc > 1 ? argv[1] : "square.obj";
  std::ofstream(obj) << "o leaf\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";

  skyleaf::SkyConditions c;
  c.model = skyleaf::parse_sky_model("uniform");
  c.timing = skyleaf::SunTiming::kFixed;
  const double zenith = 30.0 * M_PI / 180.0;
  c.sun_zenith_rad = zenith;
  c.sun_azimuth_rad = 0.0;
  c.dhi_w_m2 = 100.0;
  c.dni_w_m2 = 500.0;
  skyleaf::DiscretizeOptions d;
  d.lights = 64;
  d.ground = skyleaf::GroundRule::kNone;

  const skyleaf::SkySource sky = skyleaf::sky_source(skyleaf::make_sky(c, d));
  const skyleaf::PlantScore score = skyleaf::score_plant(obj, sky, skyleaf::ScoreOptions{});
  if (score.leaves.size() != 1) {
    std::fprintf(stderr, "expected 1 leaf, got %zu\n", score.leaves.size());
    return 1;
  }
  const double expected = 100.0 + 500.0 * std::cos(zenith);
  const double got = score.leaves[0].irradiance_w_m2;
  std::printf("skyleaf %s: irradiance %.9f W m-2, expected %.9f\n", skyleaf::skyleaf_version(), got, expected);
  return std::abs(got - expected) <= 1e-9 * expected ? 0 : 1;
}
