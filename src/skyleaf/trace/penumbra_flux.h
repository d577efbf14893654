#pragma once
/// Adaptive penumbra sampling (docs/penumbra.md, issue #15): most (triangle, light)
/// pairs are wholly lit or wholly shadowed, and only those on a shadow edge need more
/// than a few rays to get V_jk, the share of the triangle that sees the light.
///
/// Each (triangle side, light) pair first traces the 4 points of the triangle's 2×2
/// stratification (append_triangle_samples, m = 4). If they agree (all escape or all
/// are blocked), V is 1 or 0 and the pair is done; if they disagree, the pair traces
/// the M = FluxOptions::penumbra_max points of the k×k stratification and V is the
/// share of those that escape (exactly what compute_flux gives at m = M for that pair).
/// Triangles flagged in FluxOptions::penumbra_centroid trace their centroid alone, as
/// m = 1 (a leaf of so many triangles that their sampling errors average out).
///
/// Triangles with FluxOptions::sky_thinning_log4 = v > 0 trace each sky light only if
/// (rank + light id) mod 4^v = 0 (rank: the triangle's place among its leaf's receivers
/// in Morton order), weighted 4^v. Sky face ids are hierarchical (children of face i are
/// 4i … 4i+3), so a triangle sees one descendant of every face of the sky at p / 4^v
/// and neighbouring triangles see the others: the leaf's sum keeps every face, and is an
/// unbiased estimate of the full pass; a single triangle's sky flux is noisier (as a sky
/// of p / 4^v faces). The sun and ground lights are always traced.
///
/// A pair's decision depends only on its own rays, the sample sets are fixed and each
/// triangle sees the lights in their order, so the result is the same bit for bit for
/// any thread count and tile size, as compute_flux's. Missed: a shadow edge that
/// crosses the triangle between the 4 start points without separating any of them
/// (a thin occluder, or a small lit or shadowed patch); its V stays 0 or 1.
#include "skyleaf/trace/leaf_flux.h"

namespace skyleaf {

/// Whether M is an accepted penumbra_max: a square in [4, 1024].
bool is_valid_penumbra_max(int max_samples);

/// compute_flux with adaptive penumbra sampling (options.penumbra_max > 0; `samples`
/// is not used). Throws InputError for a bad penumbra_max or a penumbra_centroid of
/// the wrong size.
FluxResult compute_penumbra_flux(const Mesh& mesh, const std::vector<uint8_t>& receiver, const std::vector<Light>& lights,
                                 const VisibilityQuery& visibility, const FluxOptions& options,
                                 const FluxProgress& progress = {});

}  // namespace skyleaf
