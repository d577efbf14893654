#pragma once
// Invariants of a successfully loaded mesh: the OBJ and PLY harnesses abort on a
// violation, tests/mesh/fuzz_regressions_test.cpp expects none.
#include "skyleaf/mesh/mesh_io.h"

#include <cmath>
#include <cstdint>
#include <string>

namespace skyleaf::fuzz {

/// The first invariant `mesh` and `r` (from one load_mesh) break, or "" when none.
inline std::string mesh_inconsistency(const Mesh& mesh, const MeshLoadReport& r) {
  if (r.faces_in_file != r.faces_scored + r.skipped_degenerate) return "a face neither scored nor skipped";
  if (r.skipped_degenerate != r.skipped_zero_area + r.skipped_repeated_index + r.skipped_too_few_corners)
    return "skip reasons do not add up";
  if (r.triangles != mesh.triangles.size() || mesh.triangles.empty()) return "triangle count";
  if (mesh.positions.size() != r.vertices) return "vertex count";
  if (mesh.triangle_leaf.size() != mesh.triangles.size()) return "not one leaf per triangle";
  if (mesh.triangle_source_face.size() != mesh.triangles.size()) return "not one source face per triangle";
  if (r.leaves != mesh.leaves.size() || mesh.leaves.empty()) return "leaf count";
  for (const Vec3& p : mesh.positions)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return "a non-finite position";
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (uint32_t v : mesh.triangles[t])
      if (v >= mesh.positions.size()) return "triangle corner out of range";
    if (mesh.triangle_leaf[t] >= mesh.leaves.size()) return "leaf index out of range";
    if (mesh.triangle_source_face[t] >= r.faces_in_file) return "source face out of range";
  }
  return "";
}

}  // namespace skyleaf::fuzz
