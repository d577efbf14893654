#pragma once
/// Per-triangle flux with the sky refined only where a receiver needs it (issue 5,
/// "beyond a fixed p"). The same answer as compute_flux (leaf_flux.h) at the sky's
/// finest p, from far fewer rays: each receiver side walks the sky hierarchy
/// (sky_hierarchy.h) from a coarse level and descends into a face's four children only
/// where they could change that receiver's flux by more than the tolerance.
///
/// The rule, per receiver triangle t (area A) and side s (normal n_s) and traced face F
/// (a node of the hierarchy, traced as one parallel light toward its moment direction,
/// visible fraction v_F of the m sample points):
///
///     unshadowed     U_F = Σ_{k∈F} E_k max(0, n_s·d_k)   (exact, sky_hierarchy.h)
///     contribution   c_F = v_F · U_F · A
///     descend  iff   w_F · U_F · A > tolerance · Φ_t
///
/// so a face's only error is its visibility (v_F for all its fine lights), at most
/// U_F·A; an unshadowed receiver gets the finest sky's flux exactly (up to rounding)
/// from the top faces alone, clipping included. At the finest level c_F is computed as
/// compute_flux computes it.
///
/// Φ_t is the triangle's running estimate (both sides: its sun and ground, traced
/// first, plus the current contributions of its traced sky faces), but at least
/// shade_floor × its unshadowed sky flux (Σ U·A over the top faces), so that a triangle
/// in deep shade, which hardly moves its leaf's total, does not walk down to the finest
/// faces to resolve a flux near zero. w_F = 1, except for a *coherent* face,
/// w_F = coherent_weight: F lies at or below `coherent_from_faces` and F and all its
/// traced siblings saw what their parent saw (all m rays blocked, or all free). Faces
/// at the finest level are final. With tolerance 0 every face descends to the finest
/// level and the result equals compute_flux's with the same lights (up to summation
/// order, ~1e-15).
///
/// Sun and ground lights are traced exactly as compute_flux traces them (they are
/// traced by it). Rays are batched per chunk of Morton-ordered receivers, level by
/// level, one VisibilityQuery call per (chunk, face) with every origin of the chunk that
/// needs that face. Chunks run in parallel (TBB); each triangle's sums are formed in a
/// fixed order from its own rays, so the result does not depend on the thread count.
#include "skyleaf/trace/leaf_flux.h"
#include "skyleaf/sky/light.h"
#include "skyleaf/mesh/mesh.h"
#include "skyleaf/trace/visibility_query.h"

#include <cstdint>
#include <vector>

namespace skyleaf {

struct RefineOptions {
  /// Relative: a face descends while it could change its triangle's flux by more than
  /// this fraction (scaled by the weight above). ≥ 0; 0 = the finest sky everywhere.
  double tolerance = 0.01;
  /// The face count the walk starts at (4, 16, …; ≤ the sky's p).
  int top_faces = 16;
  /// Sibling agreement counts as coherence from this level on (faces of this count and
  /// finer); coarser levels are always walked by brightness alone.
  int coherent_from_faces = 1024;
  /// w for a coherent face, in (0, 1].
  double coherent_weight = 0.25;
  /// Floor of Φ_t as a fraction of the triangle's unshadowed sky flux, in [0, 1].
  double shade_floor = 0.01;
  /// Receiver triangles per task; each task holds its frontier (≤ triangles × faces of
  /// one level) in memory.
  int chunk_triangles = 256;
};

/// Throws InputError naming the first bad field (p: the sky's face count).
void validate(const RefineOptions& options, int p);

/// What the walk did, for studies and logs.
struct AdaptiveStats {
  std::vector<uint64_t> sky_rays_per_level;  ///< index = level (4^(level+1) faces)
  uint64_t sky_rays = 0;
  uint64_t sun_ground_rays = 0;
};

/// Flux of every receiver triangle (receiver[t] != 0; empty = all) under `lights`, a
/// sky of p faces (its kSky lights: Light::id = face index, dark faces may be left
/// out) plus sun and ground lights. Same result shape as compute_flux: per triangle
/// front/back/sun/sky/ground, rays cast, the ray offset. `pairs_skipped` counts the
/// sun and ground pairs facing away plus the (side, top face) pairs wholly behind a side.
/// Progress reports (receiver chunks done, chunks in all) after the sun and ground pass.
/// Throws InputError for bad options (sample count, RefineOptions, lights).
FluxResult compute_adaptive_flux(const Mesh& mesh, const std::vector<uint8_t>& receiver,
                                 const std::vector<Light>& lights, int p, const VisibilityQuery& visibility,
                                 const FluxOptions& options, const RefineOptions& refine,
                                 AdaptiveStats* stats = nullptr, const FluxProgress& progress = {});

}  // namespace skyleaf
