#pragma once
/// The scattering's response to a unit of direct light on each face, for a fixed set of
/// linear functionals (docs/scattering.md, "Over a season"): the adjoint of the
/// transport of scatter_transport.h. The transport is linear in the direct light d
/// (per node, W): a leaf's scattered power after N bounces is w·Σ_{b=1..N} (PR)^b d,
/// P the ray set's splitting and R the nodes' reflection and transmission. Iterating
/// the transpose instead, g = Σ_b (RᵀPᵀ)^b w, gives per node the scattered power the
/// leaf receives per watt landing there: a weather run then needs one dot product per
/// step and functional, not a transport per step, and the bounces run once whatever the
/// number of steps. Exact: the same N bounces as the forward transport agree with it to
/// rounding.
#include "skyleaf/mesh/mesh.h"
#include "skyleaf/scatter/scatter_rays.h"
#include "skyleaf/scatter/scatter_transport.h"
#include "skyleaf/scatter/triangle_optics.h"

#include <cstdint>
#include <string>
#include <vector>

namespace skyleaf {

/// The functionals' order: per reported leaf i (ResponseColumns::leaf_scattered(i),
/// leaf_absorbed(i)), then the scene's energy terms.
struct ResponseColumns {
  std::size_t leaves = 0;
  static std::size_t leaf_scattered(std::size_t i) { return 2 * i; }      ///< scattered incident, both faces
  static std::size_t leaf_absorbed(std::size_t i) { return 2 * i + 1; }   ///< absorbed, direct and scattered
  std::size_t incident() const { return 2 * leaves; }          ///< direct on every face (1 on every node)
  std::size_t absorbed_other() const { return 2 * leaves + 1; }  ///< faces of unreported leaves, instanced copies
  std::size_t absorbed_ground() const { return 2 * leaves + 2; } ///< the black ground below (no grid)
  std::size_t escaped() const { return 2 * leaves + 3; }
  std::size_t in_flight() const { return 2 * leaves + 4; }
  std::size_t count() const { return 2 * leaves + 5; }
};

struct ScatterResponse {
  std::string band;
  ResponseColumns columns;
  /// Node-major, triangle nodes only: [node × columns.count() + f], W of functional f
  /// per W of direct light landing on node (2t + s).
  std::vector<double> weights;
  int bounces = 0;
  bool converged = false;
  /// The statistical error's groups (ScatterOptions::error_groups G; 0: no estimate, as
  /// the forward transport: G < 2 or an emitter with fewer than 2G rays). Ray k of each
  /// emitter is in group k mod G; each group's scattered response runs the same bounces
  /// on its rays alone. Node-major: [node × G·L + g·L + i], leaf i's scattered response
  /// in group g.
  int groups = 0;
  std::vector<double> group_scattered;
  double seconds = 0.0;
};

/// The response of `leaves` (mesh leaf indices, reported in this order) in one band.
/// Stops after bounce n when, for every reported leaf and every node, what bounce n
/// added to the leaf's response is at most `options.tolerance` of the leaf's incident
/// response there (1 on its own faces + scattered so far): then for any direct light
/// whatever, no leaf's incident power rose by more than the tolerance in bounce n —
/// the forward transport's rule, held for every sky at once; else at max_bounces.
/// Leaves other than `leaves` count as other organs. The ray set must have no ground
/// grid (a weather run's ground is the black ground below; InputError otherwise), and
/// the optics must fit it as for scatter_band. Parallel over emitters, each summing its
/// rays in order: the same bits for any thread count.
ScatterResponse scatter_response(const Mesh& mesh, const ScatterRays& rays, const BandOptics& optics,
                                 const std::vector<std::size_t>& leaves, const ScatterOptions& options);

}  // namespace skyleaf
