#pragma once
/// The geodesic subdivision of the upper hemisphere (model.md §5, the paper's §4.2):
/// the upper half of an octahedron (zenith and four horizon points: 4 spherical
/// triangles), each triangle split into four at its normalised edge midpoints.
/// After s splits there are p = 4^(s+1) faces.
///
/// Faces are stored level by level in hierarchy order: the children of face i of one
/// level are faces 4i … 4i+3 of the next, so a light id names a face of the tree.
#include "skyleaf/core/math.h"

#include <array>
#include <cstdint>
#include <vector>

namespace skyleaf {

/// One spherical triangle; corners are unit vectors, counter-clockwise seen from
/// outside the sphere.
struct SphericalTriangle {
  std::array<Vec3, 3> corner;
};

/// Exact solid angle of a spherical triangle (Van Oosterom & Strackee 1983):
/// tan(Ω/2) = |a·(b×c)| / (1 + a·b + b·c + c·a). Steradians.
double solid_angle(const SphericalTriangle& t);

/// Exact first moment ∫_T ω dω of a spherical triangle (Arvo 1995: half the sum of
/// the edge normals weighted by the edge arc lengths).
Vec3 first_moment(const SphericalTriangle& t);

/// The normalised mean of the corners.
Vec3 centroid_direction(const SphericalTriangle& t);

/// The four children of a triangle, in the order the hierarchy uses.
std::array<SphericalTriangle, 4> subdivide(const SphericalTriangle& t);

/// Whether a unit direction lies in the triangle (edges inclusive, with a tolerance
/// of 1e-12 so that a direction on a shared edge belongs to both neighbours).
bool contains(const SphericalTriangle& t, const Vec3& d);

/// p valid for the subdivision: 4^(s+1) for s = 0..7 (4 … 65536).
bool is_valid_light_count(int p);
/// The largest light count skyleaf supports.
inline constexpr int kMaxLightCount = 65536;
/// s with p = 4^(s+1). Requires is_valid_light_count(p).
int subdivision_level(int p);
/// The valid light counts nearest to p (one or two values), for error messages.
std::vector<int> nearest_valid_light_counts(int p);

/// The p faces of the subdivision at the level of p, in hierarchy order.
std::vector<SphericalTriangle> hemisphere_faces(int p);

/// The face of the level-p subdivision that contains a direction with z ≥ 0, by
/// descending the hierarchy (O(log p)); −1 below the horizon.
int find_face(int p, const Vec3& d);

}  // namespace skyleaf
