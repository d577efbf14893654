#pragma once
/// Quadrature over spherical triangles, for the moments ∫_F L(ω) ω dω of sky faces.
///
/// Each triangle is split `sub_levels` times (4^sub_levels pieces); on each piece a
/// 7-point degree-5 rule (Dunavant 1985) is applied to the flat triangle through its
/// corners and mapped onto the sphere by central projection with its exact Jacobian
/// dω = |a·(b×c)| / |P|³ dA. The rule is exact for a constant on the flat triangle, so
/// the node weights of a piece sum to its solid angle within ~h⁶.
#include "skyleaf/sky/hemisphere.h"

#include <vector>

namespace skyleaf {

struct QuadratureNode {
  Vec3 direction;    ///< unit vector
  double weight_sr;  ///< solid-angle weight
};

/// Appends the 7·4^sub_levels nodes of `t` to `out`.
void append_face_nodes(const SphericalTriangle& t, int sub_levels, std::vector<QuadratureNode>& out);

/// Nodes per face for a given number of sub-levels.
inline constexpr int nodes_per_face(int sub_levels) { return 7 << (2 * sub_levels); }

/// The sub-levels used for faces of a p-light subdivision: enough that the whole
/// hemisphere holds at least 4^7 pieces (tested: every face's moment within 2e-6 of
/// two more levels, 5e-5 where the indicatrix has its cusp at the sun); faces of
/// p = 16384 and more use the rule as it is.
int moment_sub_levels(int p);

}  // namespace skyleaf
