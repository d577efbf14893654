#pragma once
// A small plant for the study tests: cheap to score and to reference, with leaves
// that shade each other.
#include "skyleaf/mesh/mesh.h"
#include "skyleaf/mesh/mesh_io.h"
#include "test_util.h"

#include <random>
#include <string>

namespace skyleaf::test {

// A dozen tilted square leaves (2 × 2 quads each) in a 0.6 m box, written as OBJ groups.
inline std::string write_tiny_plant(const TempDir& dir) {
  Mesh mesh;
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (uint32_t leaf = 0; leaf < 12; ++leaf) {
    mesh.leaves.push_back({"leaf_" + std::to_string(leaf), -1, true});
    const Vec3 c{0.6 * u(gen) - 0.3, 0.6 * u(gen) - 0.3, 0.1 + 0.5 * u(gen)};
    const Vec3 n = direction_from_zenith_azimuth(deg_to_rad(70.0) * u(gen), kTwoPi * u(gen));
    const Vec3 e1 = 0.1 * glm::normalize(glm::cross(Vec3{0, 0, 1}, n) + Vec3{1e-9, 0, 0});
    const Vec3 e2 = glm::cross(n, e1);
    const uint32_t base = static_cast<uint32_t>(mesh.positions.size());
    for (int j = 0; j <= 2; ++j)
      for (int i = 0; i <= 2; ++i) mesh.positions.push_back(c + (0.5 * i - 0.5) * e1 + (0.5 * j - 0.5) * e2);
    for (uint32_t j = 0; j < 2; ++j)
      for (uint32_t i = 0; i < 2; ++i) {
        const uint32_t v = base + 3 * j + i;
        for (const std::array<uint32_t, 3>& t : {std::array<uint32_t, 3>{v, v + 1, v + 4}, std::array<uint32_t, 3>{v, v + 4, v + 3}}) {
          mesh.triangles.push_back(t);
          mesh.triangle_leaf.push_back(leaf);
          mesh.triangle_source_face.push_back(static_cast<uint32_t>(mesh.triangle_source_face.size()));
        }
      }
  }
  const std::string path = dir / "tiny.obj";
  write_obj(path, mesh);
  return path;
}

}  // namespace skyleaf::test
