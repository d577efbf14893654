#include "skyleaf/sky/hemisphere.h"

#include "skyleaf/core/error.h"

#include <cmath>
#include <cstdlib>

namespace skyleaf {
namespace {

const std::array<SphericalTriangle, 4>& top_faces() {
  static const std::array<SphericalTriangle, 4> faces = [] {
    const Vec3 z{0, 0, 1}, n{0, 1, 0}, e{1, 0, 0}, s{0, -1, 0}, w{-1, 0, 0};
    // Counter-clockwise seen from outside: zenith, then the horizon points westward.
    return std::array<SphericalTriangle, 4>{{{{z, n, w}}, {{z, w, s}}, {{z, s, e}}, {{z, e, n}}}};
  }();
  return faces;
}

Vec3 midpoint(const Vec3& a, const Vec3& b) { return glm::normalize(a + b); }

}  // namespace

double solid_angle(const SphericalTriangle& t) {
  const Vec3& a = t.corner[0];
  const Vec3& b = t.corner[1];
  const Vec3& c = t.corner[2];
  const double numerator = std::abs(glm::dot(a, glm::cross(b, c)));
  const double denominator = 1.0 + glm::dot(a, b) + glm::dot(b, c) + glm::dot(c, a);
  // atan2 keeps Ω correct past π/2, where the tangent's denominator turns negative.
  return 2.0 * std::atan2(numerator, denominator);
}

Vec3 first_moment(const SphericalTriangle& t) {
  Vec3 m{0.0};
  for (int i = 0; i < 3; ++i) {
    const Vec3& a = t.corner[static_cast<std::size_t>(i)];
    const Vec3& b = t.corner[static_cast<std::size_t>((i + 1) % 3)];
    const Vec3 c = glm::cross(a, b);
    const double len = glm::length(c);
    if (len == 0.0) continue;
    const double arc = std::atan2(len, glm::dot(a, b));
    m += (arc / len) * c;
  }
  // For counter-clockwise corners the edge normals point into the triangle's side.
  return 0.5 * m;
}

Vec3 centroid_direction(const SphericalTriangle& t) {
  return glm::normalize(t.corner[0] + t.corner[1] + t.corner[2]);
}

std::array<SphericalTriangle, 4> subdivide(const SphericalTriangle& t) {
  const Vec3& a = t.corner[0];
  const Vec3& b = t.corner[1];
  const Vec3& c = t.corner[2];
  const Vec3 ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
  return {{{{a, ab, ca}}, {{ab, b, bc}}, {{ca, bc, c}}, {{ab, bc, ca}}}};
}

bool contains(const SphericalTriangle& t, const Vec3& d) {
  constexpr double kEps = 1e-12;
  for (int i = 0; i < 3; ++i) {
    const Vec3& a = t.corner[static_cast<std::size_t>(i)];
    const Vec3& b = t.corner[static_cast<std::size_t>((i + 1) % 3)];
    if (glm::dot(glm::cross(a, b), d) < -kEps) return false;
  }
  return true;
}

bool is_valid_light_count(int p) {
  for (int q = 4; q <= kMaxLightCount; q *= 4)
    if (p == q) return true;
  return false;
}

int subdivision_level(int p) {
  SKYLEAF_CHECK_MSG(is_valid_light_count(p), "p = " << p);
  int s = 0;
  for (int q = 4; q < p; q *= 4) ++s;
  return s;
}

std::vector<int> nearest_valid_light_counts(int p) {
  int below = 0;
  int above = 0;
  for (int q = 4; q <= kMaxLightCount; q *= 4) {
    if (q <= p) below = q;
    if (q >= p && above == 0) above = q;
  }
  std::vector<int> out;
  if (below) out.push_back(below);
  if (above && above != below) out.push_back(above);
  return out;
}

std::vector<SphericalTriangle> hemisphere_faces(int p) {
  const int levels = subdivision_level(p);
  std::vector<SphericalTriangle> faces(top_faces().begin(), top_faces().end());
  for (int s = 0; s < levels; ++s) {
    std::vector<SphericalTriangle> next;
    next.reserve(faces.size() * 4);
    for (const SphericalTriangle& f : faces)
      for (const SphericalTriangle& child : subdivide(f)) next.push_back(child);
    faces.swap(next);
  }
  return faces;
}

int find_face(int p, const Vec3& d) {
  if (d.z < 0.0) return -1;
  const int levels = subdivision_level(p);
  int index = 0;
  SphericalTriangle face = top_faces()[0];
  for (int i = 0; i < 4; ++i) {
    if (contains(top_faces()[static_cast<std::size_t>(i)], d)) {
      index = i;
      face = top_faces()[static_cast<std::size_t>(i)];
      break;
    }
  }
  for (int s = 0; s < levels; ++s) {
    const std::array<SphericalTriangle, 4> children = subdivide(face);
    int chosen = 3;  // the middle child is what remains when rounding rejects the corners
    for (int c = 0; c < 3; ++c) {
      if (contains(children[static_cast<std::size_t>(c)], d)) {
        chosen = c;
        break;
      }
    }
    index = index * 4 + chosen;
    face = children[static_cast<std::size_t>(chosen)];
  }
  return index;
}

}  // namespace skyleaf
