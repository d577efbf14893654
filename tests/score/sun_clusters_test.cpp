// Suns merged into the cells of a fixed sky grid: every sun within the merge angle of
// the direction it is traced along, a sun's cell its own business (the order of the
// steps, hence how a run is cut into parts, changes nothing), and nothing merged at 0
// or below the finest cell's radius.
#include "skyleaf/core/error.h"
#include "skyleaf/score/sun_clusters.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <vector>

using namespace skyleaf;

namespace {

Vec3 sun_at(double zenith_deg, double azimuth_deg) {
  return direction_from_zenith_azimuth(deg_to_rad(zenith_deg), deg_to_rad(azimuth_deg));
}

double angle_deg(const Vec3& a, const Vec3& b) { return rad_to_deg(safe_acos(glm::dot(a, b))); }

}  // namespace

TEST(SunClusters, ZeroOrBelowTheFinestCellMergesNothing) {
  for (double merge : {0.0, 0.5}) {
    SunClusters c(merge);
    EXPECT_EQ(c.grid_faces(), 0);
    EXPECT_EQ(c.assign(sun_at(30, 100)), 0u);
    EXPECT_EQ(c.assign(sun_at(30, 100)), 1u);
    EXPECT_EQ(c.representative(1), sun_at(30, 100));
    EXPECT_EQ(c.size(), 2u);
  }
}

TEST(SunClusters, EverySunLiesWithinTheAngleOfItsCellCentre) {
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> zenith(0.0, 89.9), azimuth(0.0, 360.0);
  for (double merge : {1.0, 1.5, 3.0, 10.0}) {
    SunClusters c(merge);
    ASSERT_GT(c.grid_faces(), 0);
    EXPECT_LE(c.cell_radius_deg(), merge);
    double worst = 0.0;
    for (int i = 0; i < 20000; ++i) {
      const Vec3 s = sun_at(zenith(gen), azimuth(gen));
      worst = std::max(worst, angle_deg(s, c.representative(c.assign(s))));
    }
    EXPECT_LE(worst, c.cell_radius_deg() + 1e-9) << merge;
    EXPECT_LE(c.size(), static_cast<std::size_t>(c.grid_faces()));
  }
  EXPECT_EQ(SunClusters(1.5).grid_faces(), 16384);
  EXPECT_NEAR(SunClusters(1.5).cell_radius_deg(), 1.27, 0.01);
}

TEST(SunClusters, ACellDoesNotDependOnTheSunsBeforeIt) {
  // The same suns in another order (a run cut into parts, or read backwards) are
  // traced along the same directions.
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> zenith(0.0, 89.0), azimuth(0.0, 360.0);
  std::vector<Vec3> suns;
  for (int i = 0; i < 3000; ++i) suns.push_back(sun_at(zenith(gen), azimuth(gen)));
  SunClusters forward(1.5), backward(1.5);
  std::vector<Vec3> a, b;
  for (const Vec3& s : suns) a.push_back(forward.representative(forward.assign(s)));
  for (auto it = suns.rbegin(); it != suns.rend(); ++it) b.push_back(backward.representative(backward.assign(*it)));
  std::reverse(b.begin(), b.end());
  for (std::size_t i = 0; i < suns.size(); ++i) ASSERT_EQ(a[i], b[i]) << i;
  EXPECT_EQ(forward.size(), backward.size());
  EXPECT_THROW(SunClusters(-1.0), InputError);
  EXPECT_THROW(SunClusters(10.5), InputError);
}
