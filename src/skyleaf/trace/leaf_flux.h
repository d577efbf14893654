#pragma once
/// Per-triangle flux from parallel lights and a visibility query (model.md §8, the
/// paper's eq. 6): Φ_j = A_j Σ_k E_k V_jk max(0, n_j·d_k), V_jk the fraction of the
/// triangle's sample points whose shadow ray toward d_k escapes the scene.
///
/// The integrator never sees Embree: it takes any VisibilityQuery, so tests can run
/// it on a brute-force occluder.
#include "skyleaf/sky/light.h"
#include "skyleaf/mesh/mesh.h"
#include "skyleaf/trace/visibility_query.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace skyleaf {

enum class Sides {
  kTwo,    ///< both faces of a leaf receive (the back face with −n), reported apart
  kFront,  ///< only the front face (counter-clockwise corners) receives
};

struct FluxOptions {
  int samples = 1;           ///< m sample points per triangle, a square (1, 4, 9, 16, …)
  Sides sides = Sides::kTwo;
  /// Shadow-ray origins sit this far off the surface along the side's normal (m);
  /// < 0: 1e-6 × the scene's bounding radius (float precision of a centred scene
  /// is ~1e-7 of it), so a flat leaf never shadows itself at any scale or distance.
  double ray_offset_m = -1.0;
  /// Receiver triangles per tile at most: a task traces one tile of Morton-adjacent
  /// receivers through every light (fewer per tile when a thread would get < 8 tiles;
  /// never fewer than 64, or chunk_triangles if smaller). Results do not depend on it.
  /// 256 measured fastest (64–256 alike; 2048 about 9 % slower on 100 k triangles:
  /// bench/run.sh, docs/speed.md).
  int chunk_triangles = 256;
  /// > 0: adaptive penumbra sampling (penumbra_flux.h, docs/penumbra.md) up to this many
  /// points per (triangle side, light), a square ≥ 4; `samples` is then not used.
  /// 0: every pair traces the `samples` points (the fixed pass).
  int penumbra_max = 0;
  /// With penumbra_max: per mesh triangle, non-zero = the triangle traces its centroid
  /// alone, never refined (a leaf of so many triangles that their sampling errors
  /// average out: the per-leaf budget of error_model.h); empty = none.
  std::vector<uint8_t> penumbra_centroid;
  /// With penumbra_max: per mesh triangle, v > 0 thins the sky lights by s = 4^v: the
  /// triangle of rank r among its leaf's receivers (Morton order) traces sky light id k
  /// only when (r + k) mod s = 0, with weight s, so each triangle sees one face in s of the
  /// sky and its leaf all of them (a leaf of many triangles: rays follow the leaf, not
  /// its triangle count; penumbra_flux.h). Sun and ground lights are never thinned. Empty: none.
  std::vector<uint8_t> sky_thinning_log4;
};

/// What one triangle receives, W (or Lz·sr·m² in relative mode).
struct TriangleFlux {
  double front_w = 0.0, back_w = 0.0;
  double sun_w = 0.0, sky_w = 0.0, ground_w = 0.0;
  /// Σ over sun lights of E_s·V_js (the side facing the sun): with Σ_s E_s, the
  /// share of the direct beam that reaches the triangle unshadowed.
  double sun_seen_w_m2 = 0.0;
  double total_w() const { return front_w + back_w; }
};

struct FluxResult {
  std::vector<TriangleFlux> triangles;  ///< one per mesh triangle; zero for non-receivers
  double sun_excitance_w_m2 = 0.0;      ///< Σ_s E_s over the sun lights
  uint64_t rays = 0;                    ///< shadow rays cast
  uint64_t pairs_skipped = 0;           ///< (triangle side, light) pairs facing away: no ray
  uint64_t pairs_refined = 0;           ///< penumbra pass: pairs whose start points disagreed
  double ray_offset_m = 0.0;            ///< the offset used
};

/// Called with (lights done, lights in all) as the work advances, in light units (the
/// share of the work done × lights), last with (lights, lights); may be empty. Called
/// from worker threads, never two calls at once.
using FluxProgress = std::function<void(std::size_t, std::size_t)>;

/// Flux of every receiver triangle (receiver[t] != 0; empty = all) under `lights`.
/// Degenerate (zero-area) triangles receive nothing. Parallel over tiles of receivers,
/// spatially ordered (Morton) so each batch of rays is coherent; each tile goes through
/// all lights in their order, so every triangle's sums run in light order (the result
/// is the same bit for bit for any tile size and thread count). Memory: O(triangles × m)
/// for the samples plus one tile's batch per thread, never O(triangles × lights).
/// Throws InputError for a bad sample count.
FluxResult compute_flux(const Mesh& mesh, const std::vector<uint8_t>& receiver, const std::vector<Light>& lights,
                        const VisibilityQuery& visibility, const FluxOptions& options, const FluxProgress& progress = {});

}  // namespace skyleaf
