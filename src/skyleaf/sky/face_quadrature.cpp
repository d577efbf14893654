#include "skyleaf/sky/face_quadrature.h"

#include <cmath>

namespace skyleaf {
namespace {

// Dunavant degree-5 rule: barycentric coordinates and weights (summing to 1).
struct Node { double l0, l1, l2, w; };
constexpr double kA1 = 0.059715871789770, kB1 = 0.470142064105115, kW1 = 0.132394152788506;
constexpr double kA2 = 0.797426985353087, kB2 = 0.101286507323456, kW2 = 0.125939180544827;
constexpr Node kRule[7] = {
    {1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0, 0.225},
    {kA1, kB1, kB1, kW1}, {kB1, kA1, kB1, kW1}, {kB1, kB1, kA1, kW1},
    {kA2, kB2, kB2, kW2}, {kB2, kA2, kB2, kW2}, {kB2, kB2, kA2, kW2},
};

void append_piece(const SphericalTriangle& t, std::vector<QuadratureNode>& out) {
  const Vec3& a = t.corner[0];
  const Vec3& b = t.corner[1];
  const Vec3& c = t.corner[2];
  // |a·(b×c)| is twice the flat area times the plane's distance from the origin.
  const double triple = std::abs(glm::dot(a, glm::cross(b, c)));
  for (const Node& n : kRule) {
    const Vec3 p = n.l0 * a + n.l1 * b + n.l2 * c;
    const double r = glm::length(p);
    out.push_back({p / r, 0.5 * n.w * triple / (r * r * r)});
  }
}

void append_recursive(const SphericalTriangle& t, int levels, std::vector<QuadratureNode>& out) {
  if (levels == 0) {
    append_piece(t, out);
    return;
  }
  for (const SphericalTriangle& child : subdivide(t)) append_recursive(child, levels - 1, out);
}

}  // namespace

void append_face_nodes(const SphericalTriangle& t, int sub_levels, std::vector<QuadratureNode>& out) {
  append_recursive(t, sub_levels, out);
}

int moment_sub_levels(int p) {
  const int s = subdivision_level(p);
  return std::max(0, 6 - s);
}

}  // namespace skyleaf
