#pragma once
/// The sky lights of one fine subdivision (p faces) aggregated into every coarser level
/// of the hemisphere's hierarchy (hemisphere.h: the children of face i at one level are
/// faces 4i … 4i+3 of the next), so that an integrator can use a coarse face as one light
/// where that is good enough and descend where it is not (adaptive_flux.h).
///
/// A node stands for the fine lights below it. Its light is their first moment:
///
///     M = Σ_k E_k d_k,   E = |M|,   d = M / |M|   (d: the excitance-weighted mean
///                                                   direction, normalised)
///
/// which is the `moment` rule of discretize.h applied to the union of the faces, so
/// E·d = M is conserved level by level: a plane with normal n that faces every fine light
/// of a node gets E (n·d) = Σ_k E_k (n·d_k) from the node, exactly what the fine lights
/// give it. Only the clipping max(0, n·d_k) of a node straddling the plane's horizon
/// differs. (A node's E is |Σ E_k d_k| ≤ Σ E_k: summing excitances instead would
/// brighten every coarse node by the cosine spread of its children; `excitance_sum`
/// keeps that sum, as the bound it is.)
///
/// Invariants (tests/sky_hierarchy_test.cpp): per level, Σ M, Σ excitance_sum and
/// Σ solid_angle_sr equal those of the fine lights; every fine direction lies within
/// its ancestors' cones; the finest level holds the input lights unchanged.
#include "skyleaf/sky/light.h"

#include <cstdint>
#include <string>
#include <vector>

namespace skyleaf {

/// One face of one level, aggregated from the fine sky lights below it.
struct SkyNode {
  Vec3 moment{0.0};            ///< M = Σ E_k d_k (W m⁻², or Lz·sr relative)
  double excitance = 0.0;      ///< |M|: the node as one parallel light; 0 if no fine light is lit
  Vec3 direction{0, 0, 1};     ///< M/|M|, unit, ENU toward the light; (0, 0, 1) for a dark node
  double excitance_sum = 0.0;  ///< Σ E_k ≥ excitance
  double solid_angle_sr = 0.0; ///< Σ Ω_k over the lit fine lights below
  /// Half-angle (radians) of a cone about `direction` holding every fine light direction
  /// below; 0 at the finest level. Conservative (built bottom-up).
  double cone_rad = 0.0;
  /// cos and sin of cone_rad + 1e-9 (slack for the rounding of each level's acos), so
  /// cosine_range needs no trigonometry.
  double cone_cos = 1.0, cone_sin = 0.0;
  int lights = 0;              ///< lit fine lights below
};

/// Levels 0 … s of p = 4^(s+1): level l has 4^(l+1) nodes in face order.
struct SkyHierarchy {
  std::vector<std::vector<SkyNode>> levels;  ///< levels.back() is the fine sky
  /// For the finest level: the index into the input light vector of node k, or −1 (dark).
  std::vector<int32_t> fine_light_index;
  int fine_faces() const { return levels.empty() ? 0 : static_cast<int>(levels.back().size()); }
  /// Level of a face count q (4, 16, …); requires a valid q ≤ fine_faces().
  int level_of(int faces) const;
};

/// The hierarchy of the kSky lights of `lights` (others are ignored) for a subdivision
/// of p faces (a valid light count). Light::id is the face index. Throws InputError for
/// an invalid p, a sky light id outside [0, p), an id given twice, or an excitance that
/// is negative or not finite.
SkyHierarchy build_sky_hierarchy(const std::vector<Light>& lights, int p);

/// Bounds of n·ω over a node's fine light directions, from its cone.
struct CosineRange {
  double min = -1.0, max = 1.0;
};
CosineRange cosine_range(const SkyNode& node, const Vec3& n);

/// U = Σ_k E_k max(0, n·d_k) over the fine lights below node `node` of `level`: the
/// irradiance they give an unshadowed plane of unit normal n, with the clipping of
/// each fine light. Exact up to rounding, without visiting every fine light: a node
/// wholly in front of the plane contributes M·n, one wholly behind it nothing; only
/// nodes cut by the plane's horizon are opened. (W m⁻², or Lz·sr relative.)
double unshadowed_irradiance(const SkyHierarchy& h, int level, uint32_t node, const Vec3& n);

/// The face count p of a sky: declared_p when the sky declared one (> 0), else the
/// smallest valid count above every sky light id. Throws InputError if a sky light id
/// is ≥ that p or declared_p is not a valid light count.
int sky_face_count(const std::vector<Light>& lights, int declared_p);

}  // namespace skyleaf
