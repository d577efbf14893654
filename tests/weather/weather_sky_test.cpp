// Skies per weather step over a fixed basis, on the Chicago TMY3 year: unshaded planes
// against the isotropic transposition under the uniform model, the Perez year's
// horizontal exactness, and the treatment of hours whose mid-hour sun is down.
#include "skyleaf/core/error.h"
#include "skyleaf/weather/epw_reader.h"
#include "skyleaf/weather/weather_sky.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

using namespace skyleaf;

namespace {

const std::string kChicago = std::string(SKYLEAF_SHARED_DIR) + "/weather/USA_IL_Chicago-OHare.Intl.AP.725300_TMY3.epw";

double on_plane(const std::vector<Light>& lights, const Vec3& n, LightKind kind) {
  double e = 0.0;
  for (const Light& l : lights)
    if (l.kind == kind) e += l.excitance * std::max(0.0, glm::dot(l.direction, n));
  return e;
}

struct Plane {
  double tilt_deg, azimuth_deg;
};

const std::vector<Plane> kPlanes = {{0, 0},   {30, 0},   {30, 90},  {30, 180}, {30, 270}, {60, 0},  {60, 90},
                                    {60, 180}, {60, 270}, {90, 0}, {90, 90},  {90, 180}, {90, 270}, {180, 0}};

}  // namespace

TEST(WeatherSky, UniformYearOnUnshadedPlanesIsTheIsotropicTransposition) {
  const WeatherSeries w = read_epw(kChicago);
  const SkyBasis basis = sky_basis(4096);
  WeatherSkyOptions o;
  o.model = parse_sky_model("uniform");
  o.faces = 4096;
  o.albedo = 0.2;
  std::vector<double> ours(kPlanes.size()), iso(kPlanes.size()), ground_ours(kPlanes.size()), ground_ref(kPlanes.size());
  std::map<StepSun, int> states;
  double dhi_sum = 0.0, dropped = 0.0;
  for (std::size_t i = 0; i < w.steps.size(); ++i) {
    const StepSky s = weather_step_sky(w, i, basis, o);
    ++states[s.sun_state];
    dhi_sum += w.steps[i].dhi_w_m2;
    dropped += s.beam_dropped_w_m2;
    const std::vector<Light> lights = step_lights(s, basis);
    for (std::size_t k = 0; k < kPlanes.size(); ++k) {
      const double beta = deg_to_rad(kPlanes[k].tilt_deg);
      const Vec3 n = direction_from_zenith_azimuth(beta, deg_to_rad(kPlanes[k].azimuth_deg));
      ours[k] += on_plane(lights, n, LightKind::kSky) + on_plane(lights, n, LightKind::kSun);
      // beam·cos(incidence) + DHI (1 + cos β)/2: the isotropic (Liu & Jordan) sky.
      iso[k] += s.sun_excitance_w_m2 * std::max(0.0, glm::dot(s.sun, n)) +
                w.steps[i].dhi_w_m2 * (1.0 + std::cos(beta)) / 2.0;
      ground_ours[k] += on_plane(lights, n, LightKind::kGround);
      // + albedo·GHI·(1 − cos β)/2: a Lambertian lower hemisphere, GHI the modelled one.
      const double ghi = w.steps[i].dhi_w_m2 + s.sun_excitance_w_m2 * std::max(0.0, s.sun.z);
      ground_ref[k] += 0.2 * ghi * (1.0 - std::cos(beta)) / 2.0;
    }
  }
  // Horizontal: exact by construction (each step's faces scaled to its DHI).
  EXPECT_NEAR(ours[0] / iso[0], 1.0, 1e-12);
  for (std::size_t k = 1; k < kPlanes.size(); ++k) {
    const double rel = iso[k] > 0.0 ? ours[k] / iso[k] - 1.0 : ours[k];
    EXPECT_LT(std::abs(rel), 1e-3) << "tilt " << kPlanes[k].tilt_deg << " azimuth " << kPlanes[k].azimuth_deg;
    std::printf("uniform year, tilt %3.0f azimuth %3.0f: sky+sun %.6f of isotropic\n", kPlanes[k].tilt_deg,
                kPlanes[k].azimuth_deg, ours[k] / std::max(iso[k], 1e-300));
  }
  // The ground (default: a Lambertian lower hemisphere on the mirrored basis): exact on
  // the downward plane, nothing on the horizontal, the discretization error on walls.
  EXPECT_NEAR(ground_ours[kPlanes.size() - 1], ground_ref[kPlanes.size() - 1], 1e-9 * ground_ref.back());
  EXPECT_EQ(ground_ours[0], 0.0);
  for (std::size_t k = 1; k + 1 < kPlanes.size(); ++k) {
    // Relative to the whole ground (the downward plane's): a 30° plane sees 7 % of it.
    EXPECT_NEAR(ground_ours[k], ground_ref[k], 1e-3 * ground_ref.back()) << "tilt " << kPlanes[k].tilt_deg;
    const double total = (ours[k] + ground_ours[k]) / (iso[k] + ground_ref[k]);
    EXPECT_NEAR(total, 1.0, 1e-3) << "tilt " << kPlanes[k].tilt_deg << " azimuth " << kPlanes[k].azimuth_deg;
    std::printf("uniform year, tilt %3.0f azimuth %3.0f: ground %.6f, all %.6f of isotropic + albedo\n",
                kPlanes[k].tilt_deg, kPlanes[k].azimuth_deg, ground_ours[k] / ground_ref[k], total);
  }
  // Every step is accounted for; the beam of hours whose sun never rose is counted.
  int total = 0;
  for (const auto& [state, n] : states) total += n;
  EXPECT_EQ(total, 8760);
  std::printf("Chicago steps: up %d, moved %d, below %d, dark %d; beam dropped %.0f Wh/m2 of %.0f DHI\n",
              states[StepSun::kUp], states[StepSun::kMoved], states[StepSun::kBelow], states[StepSun::kDark], dropped,
              dhi_sum);
  // shared/weather/README.md counts 277 hours with DHI > 0 whose mid-hour sun is down
  // (geometric); with refraction (apparent zenith 90°) the sunlit part is found in more.
  EXPECT_GT(states[StepSun::kMoved], 250);
  EXPECT_LT(dropped, 1e-3 * dhi_sum);
}

TEST(WeatherSky, GroundRulesOnUnshadedPlanes) {
  // One step at noon on 1979-06-16: the single light toward −z gives a plane of tilt β
  // albedo·GHI·max(0, −cos β), the hemisphere albedo·GHI·(1 − cos β)/2, none nothing.
  const WeatherSeries w = read_epw(kChicago);
  const std::vector<std::size_t> noon = {std::size_t{24 * 166 + 12}};
  const SkyBasis basis = sky_basis(1024);
  for (GroundRule rule : {GroundRule::kHemisphere, GroundRule::kPhysical, GroundRule::kNone}) {
    WeatherSkyOptions o;
    o.faces = 1024;
    o.ground = rule;
    const StepSky s = weather_step_sky(w, noon[0], basis, o);
    const double g = 0.2 * (w.steps[noon[0]].dhi_w_m2 + s.sun_excitance_w_m2 * s.sun.z);
    ASSERT_GT(g, 10.0);
    const std::vector<Light> lights = step_lights(s, basis);
    for (double tilt_deg : {0.0, 45.0, 90.0, 135.0, 180.0}) {
      const double beta = deg_to_rad(tilt_deg);
      const Vec3 n = direction_from_zenith_azimuth(beta, deg_to_rad(180.0));
      const double got = on_plane(lights, n, LightKind::kGround);
      const double want = rule == GroundRule::kNone       ? 0.0
                          : rule == GroundRule::kPhysical ? g * std::max(0.0, -std::cos(beta))
                                                          : g * (1.0 - std::cos(beta)) / 2.0;
      EXPECT_NEAR(got, want, 2e-3 * g) << ground_rule_name(rule) << " tilt " << tilt_deg;
    }
  }
  WeatherSkyOptions paper;
  paper.ground = GroundRule::kPaper;
  EXPECT_THROW(weather_step_sky(w, noon[0], basis, paper), InputError);
}

TEST(WeatherSky, PerezStepsMatchDhiAndReportTheirError) {
  const WeatherSeries w = read_epw(kChicago);
  const SkyBasis basis = sky_basis(256);
  WeatherSkyOptions o;  // perez, p = 256, the default quadrature
  o.check_every = 1;
  double worst = 0.0;
  int lit = 0;
  for (std::size_t i = 0; i < w.steps.size(); i += 7) {
    const StepSky s = weather_step_sky(w, i, basis, o);
    if (s.face_moment_w_m2.empty()) continue;
    ++lit;
    double horizontal = 0.0;
    for (const Vec3& m : s.face_moment_w_m2) horizontal += m.z;
    EXPECT_NEAR(horizontal, w.steps[i].dhi_w_m2, 1e-9 * w.steps[i].dhi_w_m2) << "line " << w.steps[i].line;
    if (s.sun_state == StepSun::kUp) {
      EXPECT_TRUE(s.perez) << "line " << w.steps[i].line;
      EXPECT_TRUE(s.checked);
      if (s.sun_zenith_rad < deg_to_rad(80.0)) worst = std::max(worst, std::abs(s.horizontal_error));
    }
    for (const Light& l : step_lights(s, basis)) EXPECT_TRUE(std::isfinite(l.excitance) && l.excitance >= 0.0);
  }
  std::printf("Perez steps sampled: %d lit, worst horizontal error before scaling (sun below 80 deg) %.2e\n", lit, worst);
  EXPECT_GT(lit, 500);
  EXPECT_LT(worst, 1e-4);
}

TEST(WeatherSky, SunriseHourPlacesTheSunInItsSunlitPart) {
  const WeatherSeries w = read_epw(kChicago);
  const SkyBasis basis = sky_basis(16);
  WeatherSkyOptions o;
  o.faces = 16;
  int checked = 0;
  for (std::size_t i = 0; i < w.steps.size() && checked < 50; ++i) {
    if (w.steps[i].dhi_w_m2 <= 0.0 || solar_position(w.site, w.steps[i].sun_at()).zenith_rad < kHalfPi) continue;
    const StepSky s = weather_step_sky(w, i, basis, o);
    if (s.sun_state != StepSun::kMoved) continue;
    ++checked;
    const WeatherStep& step = w.steps[i];
    EXPECT_GT(s.sun_at.unix_seconds, step.start.unix_seconds);
    EXPECT_LT(s.sun_at.unix_seconds, step.end.unix_seconds);
    EXPECT_NE(s.sun_at.unix_seconds, step.sun_at().unix_seconds);
    EXPECT_LT(s.sun_zenith_rad, kHalfPi);
    EXPECT_EQ(s.beam_dropped_w_m2, 0.0);
  }
  EXPECT_EQ(checked, 50);
}
