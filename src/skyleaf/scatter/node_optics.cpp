#include "skyleaf/scatter/node_optics.h"

#include "skyleaf/core/error.h"

#include <string>

namespace skyleaf {

NodeOptics node_optics(const ScatterRays& r, const BandOptics& optics) {
  NodeOptics o;
  const std::size_t nodes = r.node_count();
  o.absorptance.assign(nodes, 1.0 - optics.ground_albedo);
  o.reflectance.assign(nodes, optics.ground_albedo);
  o.transmittance.assign(nodes, 0.0);
  for (std::size_t t = 0; t < r.triangle_count; ++t)
    for (std::size_t s = 0; s < 2; ++s) {
      const SideOptics& side = s == 0 ? optics.triangles[t].front : optics.triangles[t].back;
      o.absorptance[2 * t + s] = side.absorptance();
      o.reflectance[2 * t + s] = side.reflectance;
      o.transmittance[2 * t + s] = side.transmittance;
    }
  return o;
}

void check_rays_cover(const Mesh& mesh, const ScatterRays& rays, const BandOptics& optics) {
  const std::vector<uint8_t> needed = emitting_nodes(mesh, {optics}, rays.ground);
  std::vector<uint8_t> has_rays(rays.node_count(), 0);
  for (uint32_t e : rays.emitters) has_rays[e] = 1;
  for (std::size_t n = 0; n < needed.size(); ++n)
    if (needed[n] && !has_rays[n])
      throw InputError("optics band '" + optics.band + "': node " + std::to_string(n) +
                       " lets light out but the ray set has no rays from it (build it with every band's optics)");
}

}  // namespace skyleaf
