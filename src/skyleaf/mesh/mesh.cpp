#include "skyleaf/mesh/mesh.h"

#include <limits>

namespace skyleaf {

double triangle_area(const Mesh& mesh, std::size_t t) {
  const Vec3 e1 = mesh.corner(t, 1) - mesh.corner(t, 0);
  const Vec3 e2 = mesh.corner(t, 2) - mesh.corner(t, 0);
  return 0.5 * glm::length(glm::cross(e1, e2));
}

Vec3 triangle_normal(const Mesh& mesh, std::size_t t) {
  const Vec3 n = glm::cross(mesh.corner(t, 1) - mesh.corner(t, 0), mesh.corner(t, 2) - mesh.corner(t, 0));
  const double len = glm::length(n);
  return len > 0.0 ? n / len : Vec3{0.0};
}

Bounds mesh_bounds(const Mesh& mesh) {
  Bounds b;
  if (mesh.positions.empty()) return b;
  b.lo = Vec3{std::numeric_limits<double>::infinity()};
  b.hi = -b.lo;
  for (const Vec3& p : mesh.positions) {
    b.lo = glm::min(b.lo, p);
    b.hi = glm::max(b.hi, p);
  }
  return b;
}

}  // namespace skyleaf
