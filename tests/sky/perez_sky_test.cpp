// The Perez all-weather sky: its coefficients, its limits, and its diffuse irradiance
// on tilted planes against two references made by scripts/make_perez_reference.py
// from the Chicago TMY3 year: an independent numpy implementation of the same model
// (integrated on a 0.25° grid) and pvlib's Perez 1990 transposition model.
#include "skyleaf/core/csv_reader.h"
#include "skyleaf/core/error.h"
#include "skyleaf/sky/discretize.h"
#include "skyleaf/sky/perez_sky.h"
#include "skyleaf/sky/sky.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

using namespace skyleaf;

namespace {

Sky perez_fixed_sun(double zenith_deg, double azimuth_deg, double dhi, double dni, int p) {
  SkyConditions c;
  c.model = parse_sky_model("perez");
  c.timing = SunTiming::kFixed;
  c.sun_zenith_rad = deg_to_rad(zenith_deg);
  c.sun_azimuth_rad = deg_to_rad(azimuth_deg);
  c.dhi_w_m2 = dhi;
  c.dni_w_m2 = dni;
  DiscretizeOptions d;
  d.lights = p;
  d.ground = GroundRule::kNone;
  return make_sky(c, d);
}

// Σ_k E_k max(0, d_k·n) over the sky lights: the diffuse irradiance of an unshaded plane.
double sky_on_plane(const std::vector<Light>& lights, double tilt_deg, double azimuth_deg) {
  const Vec3 n = direction_from_zenith_azimuth(deg_to_rad(tilt_deg), deg_to_rad(azimuth_deg));
  double e = 0.0;
  for (const Light& l : lights)
    if (l.kind == LightKind::kSky) e += l.excitance * std::max(0.0, glm::dot(l.direction, n));
  return e;
}

}  // namespace

TEST(PerezSky, ClearnessBrightnessAndBins) {
  // ε = ((DHI + DNI)/DHI + κZ³)/(1 + κZ³), Δ = DHI·m/E0 (Perez et al. 1990, eqs. 1-2).
  const double z = deg_to_rad(30.0);
  const PerezSky s = perez_sky(100.0, 300.0, z, 1367.0);
  const double k = 1.041 * z * z * z;
  EXPECT_NEAR(s.clearness, (4.0 + k) / (1.0 + k), 1e-12);
  EXPECT_NEAR(s.brightness, 100.0 * kasten_air_mass(z) / 1367.0, 1e-12);
  EXPECT_EQ(s.bin, 6);  // 2.8 ≤ ε < 4.5
  // Bin edges are closed below: ε = 1.065 exactly falls in bin 2. DNI = 0 is bin 1.
  EXPECT_EQ(perez_sky(100.0, 0.0, z, 1367.0).bin, 1);
  EXPECT_EQ(perez_sky(100.0, 100.0 * (6.5 * (1.0 + k) - k - 1.0), z, 1367.0).bin, 8);
  // Kasten 1966, 1/(cos Z + 0.15 (93.885 − Z°)^−1.253), as Python evaluates it.
  EXPECT_NEAR(kasten_air_mass(0.0), 0.9994939325912029, 1e-12);
  EXPECT_NEAR(kasten_air_mass(deg_to_rad(60.0)), 1.9927643456208861, 1e-12);
  EXPECT_NEAR(kasten_air_mass(deg_to_rad(88.0)), 19.539868274799687, 1e-10);
}

TEST(PerezSky, LimitsAsRadianceGendaymtx) {
  // Z held in [3°, 90°]: a sun at the zenith gives the coefficients of Z = 3°.
  const PerezSky top = perez_sky(100.0, 800.0, 0.0, 1367.0);
  const PerezSky three = perez_sky(100.0, 800.0, deg_to_rad(3.0), 1367.0);
  EXPECT_DOUBLE_EQ(top.a, three.a);
  EXPECT_DOUBLE_EQ(top.d, three.d);
  // ε ≤ 11.9 and Δ ≥ 0.01; Δ ≥ 0.2 in the intermediate bins 2–4.
  EXPECT_DOUBLE_EQ(perez_sky(1.0, 1000.0, deg_to_rad(20.0), 1367.0).clearness, 11.9);
  EXPECT_DOUBLE_EQ(perez_sky(0.001, 0.0, deg_to_rad(20.0), 1367.0).brightness, 0.01);
  const PerezSky mid = perez_sky(10.0, 5.0, deg_to_rad(20.0), 1367.0);
  ASSERT_GE(mid.bin, 2);
  ASSERT_LE(mid.bin, 4);
  EXPECT_DOUBLE_EQ(mid.brightness, 0.2);
  EXPECT_THROW(perez_sky(0.0, 100.0, 0.5, 1367.0), InputError);
  EXPECT_THROW(perez_sky(100.0, -1.0, 0.5, 1367.0), InputError);
}

TEST(PerezSky, RadianceIsNeverNegativeAndHorizontalEqualsDhi) {
  // Across bins, suns and brightnesses: every light finite and ≥ 0, and the lights'
  // horizontal irradiance equal to DHI within the moment rule's quadrature (1e-4) for
  // suns up to 80°. Closer to the horizon a clear fit (ε large) puts much of its
  // diffuse light in a thin band along the horizon (b > 0), which the quadrature of
  // the faces resolves less well: see HorizonBandNearSunset.
  int cases = 0;
  for (double zenith : {5.0, 30.0, 60.0, 80.0})
    for (double dhi : {30.0, 120.0, 300.0})
      for (double dni : {0.0, 20.0, 150.0, 500.0, 900.0}) {
        const Sky s = perez_fixed_sun(zenith, 200.0, dhi, dni, 256);
        for (const Light& l : s.lights) {
          EXPECT_TRUE(std::isfinite(l.excitance));
          EXPECT_GE(l.excitance, 0.0);
        }
        EXPECT_NEAR(s.budget.exact_horizontal, dhi, 1e-9 * dhi);
        EXPECT_LT(std::abs(s.budget.relative_difference), 1e-4)
            << "zenith " << zenith << " DHI " << dhi << " DNI " << dni;
        ++cases;
      }
  EXPECT_EQ(cases, 60);
}

TEST(PerezSky, HorizonBandNearSunset) {
  // The sun 1° above the horizon: finite, non-negative, and the lights' horizontal
  // irradiance within 20 % of the exact integral in the worst (clear) case measured.
  double worst = 0.0;
  for (double dhi : {30.0, 120.0, 300.0})
    for (double dni : {0.0, 20.0, 150.0, 500.0, 900.0}) {
      const Sky s = perez_fixed_sun(89.0, 200.0, dhi, dni, 256);
      for (const Light& l : s.lights) EXPECT_TRUE(std::isfinite(l.excitance) && l.excitance >= 0.0);
      worst = std::max(worst, std::abs(s.budget.relative_difference));
    }
  std::printf("perez: sun at 89 degrees, worst horizontal difference %.4f\n", worst);
  EXPECT_LT(worst, 0.2);
}

TEST(PerezSky, AFitDarkEverywhereFallsBackToUniform) {
  // ε ≈ 3 at Δ = 0.018 (DHI 20, DNI 50, Z 34°) fits a < −1: dark at the zenith, but
  // not everywhere. Search the grid of the test above for any fully dark fit; each
  // one must come out as a uniform sky with horizontal irradiance DHI.
  int fallbacks = 0;
  for (double zenith : {5.0, 30.0, 60.0, 80.0, 89.0})
    for (double dhi : {1.0, 5.0, 20.0, 30.0})
      for (double dni : {0.0, 20.0, 150.0, 500.0, 900.0}) {
        const Sky s = perez_fixed_sun(zenith, 200.0, dhi, dni, 64);
        ASSERT_TRUE(s.instants[0].perez);
        if (!s.instants[0].perez->uniform_fallback) continue;
        ++fallbacks;
        EXPECT_NEAR(s.budget.lights_horizontal, dhi, 1e-9 * dhi);
        const double first = s.lights[0].excitance / s.lights[0].solid_angle_sr;
        for (const Light& l : s.lights)
          if (l.kind == LightKind::kSky) {
            EXPECT_NEAR(l.excitance / l.solid_angle_sr / std::max(l.direction.z, 1e-9), first / s.lights[0].direction.z,
                        0.2 * first);
          }
      }
  std::printf("perez: %d of 75 dim skies fell back to uniform\n", fallbacks);
}

TEST(PerezSky, SpanAndRelativeModeAreRefused) {
  SkyConditions c;
  c.model = parse_sky_model("perez");
  c.timing = SunTiming::kSpan;
  c.from = parse_utc_time("2026-06-21T00:00Z");
  c.to = parse_utc_time("2026-06-22T00:00Z");
  EXPECT_THROW(make_sky(c, DiscretizeOptions{}), InputError);
  c.timing = SunTiming::kFixed;
  c.relative = true;
  EXPECT_THROW(make_sky(c, DiscretizeOptions{}), InputError);
}

// The sampled Chicago hours: per plane, the sum over the hours of skyleaf's diffuse
// irradiance against the numpy all-weather reference (same model: agreement within
// the discretization) and against pvlib's Perez 1990 transposition (another model:
// agreement within what the two models differ by).
TEST(PerezSky, TiltedPlanesAgreeWithIndependentReferences) {
  const auto records = read_csv_file(test::test_data("perez_reference.csv"), false);
  ASSERT_GT(records.size(), 1000u);
  struct Hour {
    double zenith, azimuth, dhi, dni;
    std::vector<std::pair<std::pair<double, double>, std::pair<double, double>>> planes;
  };
  std::map<std::string, Hour> hours;  // by EPW line
  for (std::size_t i = 1; i < records.size(); ++i) {
    const auto& c = records[i].cells;
    ASSERT_EQ(c.size(), 9u);
    Hour& h = hours[c[0].text];
    h.zenith = std::stod(c[1].text), h.azimuth = std::stod(c[2].text);
    h.dhi = std::stod(c[3].text), h.dni = std::stod(c[4].text);
    h.planes.push_back({{std::stod(c[5].text), std::stod(c[6].text)}, {std::stod(c[7].text), std::stod(c[8].text)}});
  }
  ASSERT_GT(hours.size(), 400u);
  std::map<std::pair<double, double>, double> ours, allweather, pvlib;
  double worst_hour = 0.0;
  for (const auto& [line, h] : hours) {
    const Sky s = perez_fixed_sun(h.zenith, h.azimuth, h.dhi, h.dni, 1024);
    for (const auto& [plane, ref] : h.planes) {
      const double e = sky_on_plane(s.lights, plane.first, plane.second);
      ours[plane] += e;
      allweather[plane] += ref.first;
      pvlib[plane] += ref.second;
      if (ref.first > 20.0) worst_hour = std::max(worst_hour, std::abs(e / ref.first - 1.0));
    }
  }
  for (const auto& [plane, total] : ours) {
    if (plane.first == 180.0) {  // facing down: no sky at all
      EXPECT_EQ(total, 0.0);
      EXPECT_EQ(allweather[plane], 0.0);
      continue;
    }
    const std::string name = "tilt " + std::to_string(plane.first) + " azimuth " + std::to_string(plane.second);
    EXPECT_NEAR(total / allweather[plane], 1.0, 2e-3) << name;
    EXPECT_NEAR(total / pvlib[plane], 1.0, 0.06) << name;
    std::printf("perez %s: skyleaf/all-weather %.5f, skyleaf/pvlib-1990 %.4f\n", name.c_str(),
                total / allweather[plane], total / pvlib[plane]);
  }
  std::printf("perez worst hour (reference > 20 W/m2): %.4f\n", worst_hour);
  EXPECT_LT(worst_hour, 0.02);
}
