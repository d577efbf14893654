#pragma once
/// Reference occlusion back end: every ray against every triangle, in double precision.
/// Slow (O(rays × triangles)) and simple enough to trust; the tests check Embree
/// against it and it serves as an independent answer for small scenes.
#include "skyleaf/mesh/mesh.h"
#include "skyleaf/trace/visibility_query.h"

#include <vector>

namespace skyleaf {

/// Möller–Trumbore in double precision over all triangles of a mesh, with the
/// VisibilityQuery contract: hit iff t ∈ (0, t_far] and the barycentrics satisfy
/// u ≥ 0, v ≥ 0, u + v ≤ 1 (edges and corners count as hits). Rays parallel to a
/// triangle's plane (determinant exactly 0) and zero-area triangles never hit.
class BruteForceOccluder final : public VisibilityQuery {
 public:
  /// Copies the triangles of `mesh` (world frame, metres). Throws InputError if a
  /// triangle indexes a position that does not exist.
  explicit BruteForceOccluder(const Mesh& mesh);

  void occluded(const Vec3* origins, std::size_t count, const Vec3& direction, double t_far,
                uint8_t* out_occluded) const override;
  const char* name() const override { return "brute_force"; }

  std::size_t triangle_count() const { return triangles_.size(); }

 private:
  /// One corner and the two edges from it: what Möller–Trumbore needs per triangle.
  struct Triangle {
    Vec3 v0, e1, e2;
  };
  bool hits_any(const Vec3& origin, const Vec3& direction, double t_far) const;

  std::vector<Triangle> triangles_;
};

}  // namespace skyleaf
