#include "skyleaf/sky/hemisphere.h"

#include <gtest/gtest.h>

#include <random>

namespace skyleaf {
namespace {

TEST(Hemisphere, FaceCountsArePowersOfFour) {
  int expected = 4;
  for (int p : {4, 16, 64, 256, 1024, 4096, 16384, 65536}) {
    EXPECT_EQ(p, expected);
    EXPECT_TRUE(is_valid_light_count(p));
    EXPECT_EQ(static_cast<int>(hemisphere_faces(p).size()), p);
    expected *= 4;
  }
  for (int p : {0, 1, 2, 8, 100, 255, 257, 262144, -4}) EXPECT_FALSE(is_valid_light_count(p)) << p;
  EXPECT_EQ(nearest_valid_light_counts(100), (std::vector<int>{64, 256}));
  EXPECT_EQ(nearest_valid_light_counts(1), (std::vector<int>{4}));
  EXPECT_EQ(nearest_valid_light_counts(1000000), (std::vector<int>{65536}));
}

TEST(Hemisphere, SolidAnglesSumToTwoPi) {
  for (int p : {4, 16, 64, 256, 1024, 4096, 16384, 65536}) {
    double sum = 0.0;
    double smallest = 1e9;
    for (const SphericalTriangle& f : hemisphere_faces(p)) {
      const double omega = solid_angle(f);
      sum += omega;
      smallest = std::min(smallest, omega);
    }
    EXPECT_NEAR(sum, 2.0 * kPi, 1e-12) << "p = " << p;
    EXPECT_GT(smallest, 0.0);
  }
  // An octant is exactly π/2.
  EXPECT_NEAR(solid_angle({{Vec3{0, 0, 1}, Vec3{0, 1, 0}, Vec3{-1, 0, 0}}}), kHalfPi, 1e-15);
}

TEST(Hemisphere, FacesAreNotEqualInSolidAngle) {
  // The reason the paper's eq. 7 is biased: the faces' solid angles differ.
  double lo = 1e9, hi = 0.0;
  for (const SphericalTriangle& f : hemisphere_faces(256)) {
    lo = std::min(lo, solid_angle(f));
    hi = std::max(hi, solid_angle(f));
  }
  EXPECT_GT(hi / lo, 1.3);
}

TEST(Hemisphere, HorizonMidpointsStayOnTheHorizon) {
  for (const SphericalTriangle& f : hemisphere_faces(4096))
    for (const Vec3& c : f.corner) {
      EXPECT_GE(c.z, 0.0);
      EXPECT_NEAR(glm::length(c), 1.0, 1e-15);
      if (std::abs(c.z) < 1e-9) {
        EXPECT_EQ(c.z, 0.0);
      }
    }
}

TEST(Hemisphere, FirstMomentsSumToThatOfTheHemisphere) {
  // ∫_hemisphere ω dω = (0, 0, π).
  for (int p : {4, 64, 4096}) {
    Vec3 m{0.0};
    for (const SphericalTriangle& f : hemisphere_faces(p)) {
      const Vec3 mf = first_moment(f);
      EXPECT_LE(glm::length(mf), solid_angle(f));
      EXPECT_GT(glm::dot(mf, centroid_direction(f)), 0.99 * glm::length(mf));
      m += mf;
    }
    EXPECT_NEAR(m.x, 0.0, 1e-12);
    EXPECT_NEAR(m.y, 0.0, 1e-12);
    EXPECT_NEAR(m.z, kPi, 1e-12) << "p = " << p;
  }
}

TEST(Hemisphere, ChildrenTileTheirParent) {
  for (const SphericalTriangle& f : hemisphere_faces(64)) {
    double sum = 0.0;
    for (const SphericalTriangle& c : subdivide(f)) sum += solid_angle(c);
    EXPECT_NEAR(sum, solid_angle(f), 1e-14);
  }
}

TEST(Hemisphere, FindFaceReturnsTheFaceHoldingTheDirection) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int p : {4, 256, 65536}) {
    const std::vector<SphericalTriangle> faces = hemisphere_faces(p);
    for (int i = 0; i < 2000; ++i) {
      const double z = u(rng), phi = kTwoPi * u(rng), r = std::sqrt(1.0 - z * z);
      const Vec3 d{r * std::cos(phi), r * std::sin(phi), z};
      const int k = find_face(p, d);
      ASSERT_GE(k, 0);
      ASSERT_LT(k, p);
      EXPECT_TRUE(contains(faces[static_cast<std::size_t>(k)], d)) << "p " << p << " face " << k;
    }
    // Zenith, horizon points and a direction below the horizon.
    EXPECT_GE(find_face(p, {0, 0, 1}), 0);
    EXPECT_GE(find_face(p, {1, 0, 0}), 0);
    EXPECT_GE(find_face(p, {0, -1, 0}), 0);
    EXPECT_EQ(find_face(p, {0, 0, -1}), -1);
  }
}

TEST(Hemisphere, HierarchyOrderPutsChildrenAtFourI) {
  const std::vector<SphericalTriangle> parents = hemisphere_faces(16);
  const std::vector<SphericalTriangle> children = hemisphere_faces(64);
  for (std::size_t i = 0; i < parents.size(); ++i) {
    const std::array<SphericalTriangle, 4> c = subdivide(parents[i]);
    for (std::size_t j = 0; j < 4; ++j)
      for (std::size_t v = 0; v < 3; ++v) EXPECT_EQ(children[4 * i + j].corner[v], c[j].corner[v]);
  }
}

}  // namespace
}  // namespace skyleaf
