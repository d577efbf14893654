#pragma once
// OBJ files that hold a mesh's positions exactly (%.17g, where write_obj rounds to
// %.9g), one group per leaf in triangle order: the "copies written out explicitly" that
// scene tests score against the scene itself.
#include "skyleaf/mesh/mesh.h"

#include <cstdio>
#include <functional>
#include <string>

namespace skyleaf::test {

/// Appends `mesh`'s triangles that `keep` accepts (all when empty) to OBJ text `obj`:
/// every position, then a `g <prefix><leaf name>` line whenever the leaf changes.
/// `vertex_base` counts the positions written before (updated).
inline void append_exact_obj(std::string& obj, std::size_t& vertex_base, const Mesh& mesh, const std::string& prefix,
                             const std::function<bool(std::size_t)>& keep = {}) {
  char line[160];
  for (const Vec3& p : mesh.positions) {
    std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", p.x, p.y, p.z);
    obj += line;
  }
  uint32_t leaf = UINT32_MAX;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    if (keep && !keep(t)) continue;
    if (mesh.triangle_leaf[t] != leaf) {
      leaf = mesh.triangle_leaf[t];
      obj += "g " + prefix + mesh.leaves[leaf].name + "\n";
    }
    const auto& tri = mesh.triangles[t];
    std::snprintf(line, sizeof line, "f %zu %zu %zu\n", vertex_base + tri[0] + 1, vertex_base + tri[1] + 1,
                  vertex_base + tri[2] + 1);
    obj += line;
  }
  vertex_base += mesh.positions.size();
}

}  // namespace skyleaf::test
