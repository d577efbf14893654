#include "skyleaf/weather/face_nodes.h"

#include "skyleaf/core/error.h"
#include "skyleaf/sky/hemisphere.h"

#include <map>

namespace skyleaf {

FaceNodes face_nodes(int faces, int sub_levels) {
  SKYLEAF_CHECK(sub_levels >= 0);
  FaceNodes out;
  out.faces = faces;
  out.sub_levels = sub_levels;
  out.per_face = nodes_per_face(sub_levels);
  const std::vector<SphericalTriangle> triangles = hemisphere_faces(faces);
  SKYLEAF_CHECK(static_cast<int>(triangles.size()) == faces);
  out.nodes.reserve(triangles.size() * static_cast<std::size_t>(out.per_face));
  for (const SphericalTriangle& t : triangles) append_face_nodes(t, sub_levels, out.nodes);
  SKYLEAF_CHECK(out.nodes.size() == triangles.size() * static_cast<std::size_t>(out.per_face));
  std::map<double, uint32_t> ring;
  for (const QuadratureNode& n : out.nodes) ring.emplace(n.direction.z, 0);
  for (auto& [z, index] : ring) {
    index = static_cast<uint32_t>(out.ring_z.size());
    out.ring_z.push_back(z);
  }
  for (const QuadratureNode& n : out.nodes) out.ring_of_node.push_back(ring.at(n.direction.z));
  return out;
}

void face_moments(const FaceNodes& nodes, const SkyRadiance& radiance, std::vector<Vec3>& moments) {
  moments.assign(static_cast<std::size_t>(nodes.faces), Vec3{0.0});
  if (radiance.empty()) return;
  // radiance(d) is radiance_with_gradation(d, gradation(d.z)): the same numbers, with
  // one gradation per height instead of one per node.
  std::vector<double> gradation(nodes.ring_z.size());
  for (std::size_t r = 0; r < gradation.size(); ++r)
    gradation[r] = nodes.ring_z[r] < 0.0 ? 0.0 : radiance.model().gradation(nodes.ring_z[r]);
  const QuadratureNode* n = nodes.nodes.data();
  const uint32_t* ring = nodes.ring_of_node.data();
  for (Vec3& m : moments)
    for (int i = 0; i < nodes.per_face; ++i, ++n, ++ring) {
      const double l = n->direction.z < 0.0 ? 0.0 : radiance.radiance_with_gradation(n->direction, gradation[*ring]);
      m += (n->weight_sr * l) * n->direction;
    }
}

}  // namespace skyleaf
