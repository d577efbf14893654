#pragma once
/// Per node of a ray set (scatter_rays.h), the shares of what it receives that it
/// absorbs, reflects (leaves the same node) and transmits (leaves the other face of the
/// triangle): shared by the forward transport and its adjoint (scatter_response.h).
#include "skyleaf/scatter/scatter_rays.h"
#include "skyleaf/scatter/triangle_optics.h"

#include <vector>

namespace skyleaf {

struct NodeOptics {
  std::vector<double> absorptance, reflectance, transmittance;
};

NodeOptics node_optics(const ScatterRays& rays, const BandOptics& optics);

/// InputError when a node that lets light out in `optics` has no rays in the set (it
/// was built without this band's optics); and as emitting_nodes for bad optics.
void check_rays_cover(const Mesh& mesh, const ScatterRays& rays, const BandOptics& optics);

}  // namespace skyleaf
