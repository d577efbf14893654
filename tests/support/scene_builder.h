#pragma once
// Small meshes built in code for the tests: each add_* call appends one receiving leaf.
#include "skyleaf/mesh/mesh.h"

#include <array>
#include <cmath>
#include <string>

namespace skyleaf::test {

struct SceneBuilder {
  Mesh mesh;
  // A parallelogram leaf corner + u·e1 + v·e2, (u, v) ∈ [0, 1]², split into k × k
  // quads of two triangles each, front face along e1 × e2.
  uint32_t add_patch(const Vec3& corner, const Vec3& e1, const Vec3& e2, int k, const std::string& name) {
    const uint32_t leaf = static_cast<uint32_t>(mesh.leaves.size());
    mesh.leaves.push_back({name, -1, true});
    const uint32_t base = static_cast<uint32_t>(mesh.positions.size());
    const uint32_t row = static_cast<uint32_t>(k + 1);
    for (int j = 0; j <= k; ++j)
      for (int i = 0; i <= k; ++i) mesh.positions.push_back(corner + (double(i) / k) * e1 + (double(j) / k) * e2);
    for (uint32_t j = 0; j < static_cast<uint32_t>(k); ++j)
      for (uint32_t i = 0; i < static_cast<uint32_t>(k); ++i) {
        const uint32_t v = base + j * row + i;
        for (const std::array<uint32_t, 3>& t :
             {std::array<uint32_t, 3>{v, v + 1, v + row + 1}, std::array<uint32_t, 3>{v, v + row + 1, v + row}}) {
          mesh.triangles.push_back(t);
          mesh.triangle_leaf.push_back(leaf);
          mesh.triangle_source_face.push_back(static_cast<uint32_t>(mesh.triangle_source_face.size()));
        }
      }
    return leaf;
  }
  // A horizontal square of side s centred at c, front face up, two triangles.
  uint32_t add_square(const Vec3& c, double s, const std::string& name) {
    return add_patch(c - Vec3{0.5 * s, 0.5 * s, 0.0}, {s, 0, 0}, {0, s, 0}, 1, name);
  }
  // A square of side s centred at c, tilted by beta about the y axis (its normal leans east).
  uint32_t add_tilted(const Vec3& c, double s, double beta, const std::string& name) {
    const Vec3 e1{std::cos(beta) * s, 0.0, -std::sin(beta) * s}, e2{0.0, s, 0.0};
    return add_patch(c - 0.5 * e1 - 0.5 * e2, e1, e2, 1, name);
  }
};

// Three leaves shading one another, laid out so that under a sun at the zenith every
// triangle is wholly sunlit or wholly shaded (the shadows' edges fall on triangle
// edges), as it is from below for the upward ground light: the sun's and the ground's
// flux are then exact for any sample points, and only the sky's is approximated.
// At scale 1 (metres): "low", a 0.2 m horizontal square at z = 0 split in 2 × 2 quads;
// "tilted", a 0.2 m square tilted 60° (normal east and up) over low's east half;
// "top", a leaf tilted 30° (normal south and up) whose plan is low's north-west quad.
// 24 triangles. Seen from the zenith: low is lit on its south-west quad only.
inline Mesh shading_scene(double scale) {
  SceneBuilder s;
  const double k = scale;
  s.add_patch(k * Vec3{-0.1, -0.1, 0.0}, k * Vec3{0.2, 0.0, 0.0}, k * Vec3{0.0, 0.2, 0.0}, 2, "low");
  const double beta = deg_to_rad(60.0);
  const Vec3 e1 = k * Vec3{0.2 * std::cos(beta), 0.0, -0.2 * std::sin(beta)}, e2 = k * Vec3{0.0, 0.2, 0.0};
  s.add_patch(k * Vec3{0.05, 0.0, 0.12} - 0.5 * e1 - 0.5 * e2, e1, e2, 2, "tilted");
  s.add_patch(k * Vec3{-0.1, 0.0, 0.25}, k * Vec3{0.1, 0.0, 0.0}, k * Vec3{0.0, 0.1, 0.1 * std::tan(deg_to_rad(30.0))},
              2, "top");
  return s.mesh;
}

}  // namespace skyleaf::test
