// Greedy clusters of a run's suns: within the merge angle of their representative,
// nearest first, and nothing merged at 0.
#include "skyleaf/core/error.h"
#include "skyleaf/score/sun_clusters.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace skyleaf;

namespace {

Vec3 sun_at(double zenith_deg, double azimuth_deg) {
  return direction_from_zenith_azimuth(deg_to_rad(zenith_deg), deg_to_rad(azimuth_deg));
}

double angle_deg(const Vec3& a, const Vec3& b) { return rad_to_deg(safe_acos(glm::dot(a, b))); }

}  // namespace

TEST(SunClusters, ZeroMergesNothingNotEvenTheSameSun) {
  SunClusters c(0.0);
  EXPECT_EQ(c.assign(sun_at(30, 100)), 0u);
  EXPECT_EQ(c.assign(sun_at(30, 100)), 1u);
  EXPECT_EQ(c.assign(sun_at(30.001, 100)), 2u);
  EXPECT_EQ(c.size(), 3u);
}

TEST(SunClusters, EverySunLiesWithinTheAngleOfItsRepresentative) {
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> zenith(0.0, 89.9), azimuth(0.0, 360.0);
  for (double merge : {0.25, 1.0, 3.0}) {
    SunClusters c(merge);
    std::vector<Vec3> suns;
    std::vector<std::size_t> of;
    for (int i = 0; i < 20000; ++i) {
      suns.push_back(sun_at(zenith(gen), azimuth(gen)));
      of.push_back(c.assign(suns.back()));
    }
    std::size_t joined = 0;
    for (std::size_t i = 0; i < suns.size(); ++i) {
      EXPECT_LE(angle_deg(suns[i], c.representative(of[i])), merge + 1e-9);
      joined += c.representative(of[i]) != suns[i];
    }
    EXPECT_EQ(joined + c.size(), suns.size());
    // A new cluster is made only when no representative before it was within the
    // angle: representatives are pairwise farther apart than the angle.
    for (std::size_t a = 0; a < c.size(); a += 97)
      for (std::size_t b = a + 1; b < c.size(); ++b)
        ASSERT_GT(angle_deg(c.representative(a), c.representative(b)), merge - 1e-9) << a << " " << b;
  }
}

TEST(SunClusters, ASunJoinsTheNearestCluster) {
  SunClusters c(1.0);
  EXPECT_EQ(c.assign(sun_at(40.0, 180.0)), 0u);
  EXPECT_EQ(c.assign(sun_at(41.5, 180.0)), 1u);  // 1.5° from the first: its own
  EXPECT_EQ(c.assign(sun_at(40.9, 180.0)), 1u);  // 0.9° and 0.6°: the nearer
  EXPECT_EQ(c.assign(sun_at(40.6, 180.0)), 0u);  // 0.6° and 0.9°
  EXPECT_EQ(c.size(), 2u);
  EXPECT_THROW(SunClusters(-1.0), InputError);
  EXPECT_THROW(SunClusters(10.5), InputError);
}
