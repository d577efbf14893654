#pragma once
/// The Monte Carlo reference a sky discretization is judged against (model.md §9).
///
/// For each receiver triangle and each receiving side (normal n, or −n for the back),
/// N samples, each a point x uniform over the triangle and a direction ω drawn with
/// density cos θ/π about the side's normal, give the irradiance estimate
///
///     E = (π/N) Σ_i L(ω_i) V(x_i, ω_i)  +  (1/N) Σ_i Σ_δ E_δ max(0, n·d_δ) V(x_i, d_δ),
///
/// with L the time-averaged diffuse sky `Sky::radiance` evaluated at ω itself (no
/// faces, no excitance rule) above the horizon and the ground below it, and δ the
/// parallel lights that are deltas (the sun lights of the Sky, and the ground light if
/// asked for), which get exact shadow tests from the same random points instead of
/// directional sampling. The flux is A·E per side; its standard error comes from the
/// per-sample variance. Nothing of the sky's p faces enters, so the estimate is
/// independent of every discretization choice of model.md §5–§6.
///
/// Units: W (irradiance W m⁻²), or Lz·sr·m² in relative mode, as FluxResult.
#include "skyleaf/trace/leaf_flux.h"
#include "skyleaf/mesh/mesh.h"
#include "skyleaf/sky/sky.h"
#include "skyleaf/trace/visibility_query.h"

#include <cstdint>
#include <string>
#include <vector>

namespace skyleaf {

/// What a direction below the horizon sees.
enum class ReferenceGround {
  /// A Lambertian ground of albedo b = sky.options.albedo under the global horizontal
  /// irradiance E_h = sky.budget.global_horizontal: radiance b·E_h/π toward every
  /// downward direction that escapes the plant (the physical answer; default).
  kIsotropic,
  /// The Sky's own ground light (one parallel light straight up, E = its excitance, or
  /// nothing if the Sky has none), as the discretization uses it: isolates the sky error.
  kSingleLight,
  /// Nothing below the horizon.
  kNone,
};

/// "isotropic", "single-light", "none".
const char* reference_ground_name(ReferenceGround g);
/// Inverse of reference_ground_name; throws InputError for anything else.
ReferenceGround parse_reference_ground(const std::string& s);

struct ReferenceOptions {
  /// N: samples per triangle side in the first round, in [1, max_samples_per_side].
  /// Each sample casts at most one ray for the diffuse direction, one toward a sun
  /// light and one toward the ground light (only the rays that can carry light).
  int samples_per_side = 1024;
  Sides sides = Sides::kTwo;
  ReferenceGround ground = ReferenceGround::kIsotropic;
  /// As FluxOptions::ray_offset_m, the same rule: origins sit this far off the surface
  /// along the side's normal; < 0: 1e-6 × the scene's bounding radius.
  double ray_offset_m = -1.0;
  /// Seed of every triangle's random stream (stream = hash(seed, triangle index)).
  uint64_t seed = 1;
  /// > 0: adaptive doubling. After each round, every leaf whose relative standard
  /// error is ≥ this (and whose flux is at least `adaptive_floor` × the median leaf
  /// flux) doubles the samples of all its triangles, until none is left or the cap
  /// max_samples_per_side is reached. 0: one round of N samples.
  double target_relative_se = 0.0;
  /// Leaves below this fraction of the median leaf flux do not drive the doubling
  /// (a leaf in deep shade would otherwise demand unbounded samples for a flux that
  /// does not matter). In [0, 1].
  double adaptive_floor = 1e-3;
  /// Cap on the samples of one triangle side, in [1, 2^24].
  int max_samples_per_side = 1 << 16;
};

/// Throws InputError naming the first bad field.
void validate(const ReferenceOptions& options);

/// One triangle's estimate. Standard errors (se) are one standard deviation of the
/// estimate, from the sample variance of each side (sides are independent streams).
struct TriangleReference {
  double front_w = 0.0, back_w = 0.0;
  double front_se_w = 0.0, back_se_w = 0.0;
  double sky_w = 0.0, sun_w = 0.0, ground_w = 0.0;  ///< components of front + back
  double sky_se_w = 0.0, sun_se_w = 0.0, ground_se_w = 0.0;
  int samples_per_side = 0;  ///< 0 for non-receivers and zero-area triangles
  double total_w() const { return front_w + back_w; }
  double se_w() const;  ///< of total_w
};

/// One receiving leaf: sums over its triangles (independent, so variances add).
struct LeafReference {
  uint32_t leaf = 0;  ///< index into Mesh::leaves
  std::string name;
  std::size_t triangles = 0;
  double triangle_area_m2 = 0.0;
  double flux_w = 0.0, se_w = 0.0;
  double front_w = 0.0, back_w = 0.0;
  double sky_w = 0.0, sun_w = 0.0, ground_w = 0.0;
  double sky_se_w = 0.0, sun_se_w = 0.0, ground_se_w = 0.0;
  /// se / flux; 0 when both are 0 (nothing reaches the leaf: known exactly).
  double relative_se() const;
};

struct ReferenceResult {
  std::vector<TriangleReference> triangles;  ///< one per mesh triangle
  std::vector<LeafReference> leaves;         ///< one per receiving leaf, in leaf order (as leaf_fluxes)
  uint64_t rays = 0;                         ///< shadow rays cast
  uint64_t samples = 0;                      ///< (point, direction) samples over all triangle sides
  int rounds = 0;                            ///< sampling rounds (1 without adaptive doubling)
  /// Every leaf that drives the doubling reached the target (always true without it).
  bool converged = true;
  /// Largest relative_se over leaves with flux ≥ adaptive_floor × the median leaf flux.
  double max_relative_se = 0.0;
  double ray_offset_m = 0.0;
  ReferenceGround ground = ReferenceGround::kIsotropic;  ///< the rule used
  double ground_radiance = 0.0;   ///< b·E_h/π used below the horizon (kIsotropic), else 0
  double ground_excitance = 0.0;  ///< the ground light used (kSingleLight), else 0
};

/// The reference flux of every receiver triangle (receiver[t] != 0; empty = all) and
/// every receiving leaf under `sky` (its radiance, its kSun lights, its kGround light
/// for kSingleLight; its kSky lights are ignored). Zero-area triangles receive nothing.
///
/// Deterministic: each triangle draws from its own stream seeded by hash(seed, t) and
/// leaves are summed in triangle order, so the bits do not depend on the thread count
/// or the scheduling. Parallel over triangles (TBB); one ray per VisibilityQuery call,
/// since every sample has its own direction. Sun lights facing a side are chosen one
/// per sample with probability ∝ E_s·cos (exact for one sun light; a span's many sun
/// lights cost one ray per sample, unbiased). Throws InputError for bad options.
ReferenceResult compute_reference_flux(const Mesh& mesh, const std::vector<uint8_t>& receiver, const Sky& sky,
                                       const VisibilityQuery& visibility, const ReferenceOptions& options);

}  // namespace skyleaf
