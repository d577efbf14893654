#pragma once
/// A plant as skyleaf scores it: triangles in the ENU world frame (metres), each with
/// the leaf (organ) it belongs to and the face of the input file it came from.
#include "skyleaf/core/math.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace skyleaf {

/// One leaf (organ): a named set of triangles.
struct Leaf {
  std::string name;       ///< group/object name, "leaf_<id>", or "component_<n>"
  int64_t file_id = -1;   ///< the id the file gave it (PLY leaf_id), −1 if none
  bool receiver = true;   ///< scored; non-receivers still cast shadows
};

struct Mesh {
  std::vector<Vec3> positions;                    ///< metres, ENU (x east, y north, z up)
  std::vector<std::array<uint32_t, 3>> triangles;  ///< counter-clockwise = front face
  std::vector<uint32_t> triangle_leaf;             ///< index into `leaves`, per triangle
  std::vector<uint32_t> triangle_source_face;      ///< 0-based face index in the file
  std::vector<Leaf> leaves;

  std::size_t triangle_count() const { return triangles.size(); }
  /// Corner `c` (0..2) of triangle `t`.
  const Vec3& corner(std::size_t t, int c) const { return positions[triangles[t][static_cast<std::size_t>(c)]]; }
};

/// The id a leaf is reported under: the file's own (PLY leaf_id) when it has one,
/// else its index.
inline int64_t leaf_output_id(const Mesh& mesh, uint32_t leaf) {
  return mesh.leaves[leaf].file_id >= 0 ? mesh.leaves[leaf].file_id : static_cast<int64_t>(leaf);
}

/// Area of triangle t, m².
double triangle_area(const Mesh& mesh, std::size_t t);
/// Unit normal of triangle t (right-hand rule on its corner order); (0,0,0) if degenerate.
Vec3 triangle_normal(const Mesh& mesh, std::size_t t);

/// Axis-aligned bounds of the positions.
struct Bounds {
  Vec3 lo{0.0}, hi{0.0};
  Vec3 centre() const { return 0.5 * (lo + hi); }
  double radius() const { return 0.5 * glm::length(hi - lo); }
};
Bounds mesh_bounds(const Mesh& mesh);

}  // namespace skyleaf
