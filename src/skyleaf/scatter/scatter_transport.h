#pragma once
/// Multiple Lambertian scattering over a stored ray set (scatter_rays.h) with exact
/// energy bookkeeping (docs/scattering.md): the direct light every face and ground cell
/// receives is absorbed, reflected or transmitted; what leaves a node is split in equal
/// parts among its rays' destinations, bounce after bounce, until no leaf changes by
/// more than the tolerance. Every watt shot lands somewhere, so incident = absorbed +
/// escaped + still in flight, to rounding.
#include "skyleaf/mesh/mesh.h"
#include "skyleaf/scatter/scatter_rays.h"
#include "skyleaf/scatter/triangle_optics.h"
#include "skyleaf/trace/ground_map.h"
#include "skyleaf/trace/leaf_flux.h"

#include <cstdint>
#include <string>
#include <vector>

namespace skyleaf {

struct FacePower {
  double front_w = 0.0, back_w = 0.0;
};

/// One band's direct light, W: per mesh triangle face, and per ground cell of the ray
/// set's grid (empty: none; the ground then only receives what the plant scatters).
struct DirectLight {
  std::vector<FacePower> triangles;
  std::vector<double> ground_cells_w;
};

/// compute_flux's faces (and, given, a ground map's cells × cell area) times `share`,
/// the band's share of the lights' power.
DirectLight direct_light(const FluxResult& flux, double share, const GroundMap* ground = nullptr);

struct ScatterOptions {
  /// Stop once a bounce raised no leaf's incident power (direct + scattered so far) by
  /// more than this share (`--scatter-tol`).
  double tolerance = 1e-3;
  int max_bounces = 100;  ///< `--bounces`; 0: the direct light is absorbed, nothing moves
  /// Interleaved groups of each node's rays (ray k in group k mod G), each run through
  /// the same bounces on its own: the spread of their per-leaf scattered power gives the
  /// statistical error. 0 or K < 2G: no estimate (error_w 0, error_estimated false).
  int error_groups = 4;
};

/// What one face (or ground cell) received and absorbed, W.
struct FaceTransport {
  double direct_w = 0.0;
  double scattered_w = 0.0;
  double absorbed_w = 0.0;
  double incident_w() const { return direct_w + scattered_w; }
};

struct TriangleTransport {
  FaceTransport front, back;
};

/// One bounce n ≥ 1: the power shot (left the nodes after bounce n − 1) and where it went.
struct BounceShare {
  double shot_w = 0.0;
  double to_triangles_w = 0.0;
  double to_ground_w = 0.0;           ///< ground cells, outside the grid, and down without a grid
  double to_other_w = 0.0;            ///< instanced copies (absorbing)
  double escaped_w = 0.0;             ///< to the sky
  double share_of_incident = 0.0;     ///< shot_w / incident
  double max_leaf_change = 0.0;       ///< largest leaf incident-power rise of this bounce, relative
};

struct EnergyBalance {
  double incident_w = 0.0;          ///< direct on every face and ground cell
  double absorbed_leaves_w = 0.0;   ///< triangles of receiver leaves
  double absorbed_other_w = 0.0;    ///< triangles of non-receiver leaves, and instanced copies
  /// Ground cells, the ground outside the grid, and (no grid) what went down and met
  /// nothing: a black ground below the scene takes it.
  double absorbed_ground_w = 0.0;
  double ground_unmodelled_w = 0.0;  ///< the last part alone, already in absorbed_ground_w
  double escaped_sky_w = 0.0;
  double in_flight_w = 0.0;         ///< left the nodes after the last bounce, not shot
  /// |incident − (absorbed + escaped + in flight)| / incident (0 without light).
  double balance_error() const;
};

struct LeafScatter {
  double direct_w = 0.0, scattered_w = 0.0, absorbed_w = 0.0;  ///< both faces of all its triangles
  double error_w = 0.0;  ///< standard error of scattered_w (group spread / √G)
  /// scattered_w split by face: the front faces of its triangles, and the back faces
  /// (their sum is scattered_w to rounding).
  double scattered_front_w = 0.0, scattered_back_w = 0.0;
};

struct BandTransport {
  std::string band;
  std::vector<TriangleTransport> triangles;  ///< per mesh triangle
  std::vector<FaceTransport> ground_cells;   ///< per cell of the ray set's grid
  std::vector<LeafScatter> leaves;           ///< per Mesh leaf
  std::vector<BounceShare> bounces;          ///< bounces 1, 2, … done
  EnergyBalance energy;
  bool converged = false;     ///< the tolerance was met (else stopped at max_bounces)
  double residual_rel = 0.0;  ///< in_flight_w / incident_w
  bool error_estimated = false;
  uint64_t rays = 0;          ///< of the ray set (traced once for all bands)
  double seconds = 0.0;       ///< the bounces (and groups), not the rays
};

/// Runs one band through `rays`. Throws InputError if `optics` or `direct` do not fit
/// the mesh or the ray set (a face that would let light out has no rays: build the set
/// with emitting_nodes over every band), or hold a negative or non-finite power.
/// Parallel over destination nodes, each summing its sources in a fixed order: the
/// same bits for any thread count.
BandTransport scatter_band(const Mesh& mesh, const ScatterRays& rays, const BandOptics& optics,
                           const DirectLight& direct, const ScatterOptions& options);

}  // namespace skyleaf
