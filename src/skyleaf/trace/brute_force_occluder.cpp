#include "skyleaf/trace/brute_force_occluder.h"

#include "skyleaf/core/error.h"

#include <cmath>
#include <string>

namespace skyleaf {

BruteForceOccluder::BruteForceOccluder(const Mesh& mesh) {
  triangles_.reserve(mesh.triangle_count());
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    for (uint32_t index : mesh.triangles[t]) {
      if (index >= mesh.positions.size()) {
        throw InputError("triangle " + std::to_string(t) + " uses vertex " + std::to_string(index) +
                         " but the mesh has " + std::to_string(mesh.positions.size()) + " vertices");
      }
    }
    const Vec3& v0 = mesh.corner(t, 0);
    triangles_.push_back({v0, mesh.corner(t, 1) - v0, mesh.corner(t, 2) - v0});
  }
}

bool BruteForceOccluder::hits_any(const Vec3& origin, const Vec3& direction, double t_far) const {
  for (const Triangle& tri : triangles_) {
    const Vec3 p = glm::cross(direction, tri.e2);
    const double det = glm::dot(tri.e1, p);
    // Exactly parallel or degenerate: no single crossing point. Near-parallel rays
    // are not culled with an epsilon, so the reference stays as exact as double allows.
    if (det == 0.0) continue;
    const double inv_det = 1.0 / det;
    const Vec3 s = origin - tri.v0;
    const double u = glm::dot(s, p) * inv_det;
    if (u < 0.0 || u > 1.0) continue;
    const Vec3 q = glm::cross(s, tri.e1);
    const double v = glm::dot(direction, q) * inv_det;
    if (v < 0.0 || u + v > 1.0) continue;
    const double t = glm::dot(tri.e2, q) * inv_det;
    if (t > 0.0 && t <= t_far) return true;
  }
  return false;
}

void BruteForceOccluder::occluded(const Vec3* origins, std::size_t count, const Vec3& direction,
                                  double t_far, uint8_t* out_occluded) const {
  if (count == 0) return;
  SKYLEAF_CHECK(origins != nullptr && out_occluded != nullptr);
  SKYLEAF_CHECK_MSG(t_far > 0.0, "t_far = " << t_far);
  for (std::size_t i = 0; i < count; ++i) {
    out_occluded[i] = hits_any(origins[i], direction, t_far) ? 1 : 0;
  }
}

}  // namespace skyleaf
