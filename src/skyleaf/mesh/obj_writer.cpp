// OBJ output: one group per leaf, so load_mesh reads the same leaves back.
#include "skyleaf/core/atomic_file.h"
#include "skyleaf/core/error.h"
#include "skyleaf/mesh/mesh_io.h"
#include "skyleaf/mesh/mesh_io_internal.h"

namespace skyleaf {

void write_obj(const std::string& path, const Mesh& mesh) {
  const std::size_t nt = mesh.triangles.size();
  SKYLEAF_CHECK_MSG(mesh.triangle_leaf.size() == nt, "triangle_leaf has " << mesh.triangle_leaf.size()
                                                                          << " entries for " << nt << " triangles");
  std::vector<std::vector<uint32_t>> members(mesh.leaves.size());
  for (uint32_t t = 0; t < nt; ++t) {
    SKYLEAF_CHECK(mesh.triangle_leaf[t] < mesh.leaves.size());
    members[mesh.triangle_leaf[t]].push_back(t);
  }

  std::string out = "# skyleaf mesh: ENU metres (x east, y north, z up)\n";
  out.reserve(out.size() + 32 * mesh.positions.size() + 24 * nt);
  for (const Vec3& p : mesh.positions) {
    out += 'v';
    for (int k = 0; k < 3; ++k) {
      out += ' ';
      mesh_io::append_number(out, p[k], 9);
    }
    out += '\n';
  }
  for (std::size_t leaf = 0; leaf < members.size(); ++leaf) {
    if (members[leaf].empty()) continue;
    std::string name = mesh.leaves[leaf].name;
    for (char& c : name)
      if (c == '\n' || c == '\r') c = ' ';
    out += "g " + (name.empty() ? "leaf_" + std::to_string(leaf) : name) + "\n";
    for (uint32_t t : members[leaf]) {
      out += 'f';
      for (uint32_t v : mesh.triangles[t]) {
        out += ' ';
        mesh_io::append_int(out, int64_t{v} + 1);
      }
      out += '\n';
    }
  }
  write_text_atomically(path, out);
}

}  // namespace skyleaf
