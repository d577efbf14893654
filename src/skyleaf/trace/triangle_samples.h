#pragma once
/// Sample points on a triangle for the visibility pass (model.md §8: V_jk is the
/// fraction of a triangle's sample points from which a shadow ray escapes).
#include "skyleaf/core/math.h"

#include <vector>

namespace skyleaf {

/// Whether m is an accepted sample count: a square k² (1, 4, 9, 16, …) up to 1024,
/// so the samples stratify the triangle exactly.
bool is_valid_sample_count(int m);

/// Appends the m = k² sample points of triangle (a, b, c): the centroids of the k²
/// congruent sub-triangles of its k-fold edge subdivision (m = 1: the centroid).
/// Each stands for an equal share 1/m of the triangle's area.
void append_triangle_samples(const Vec3& a, const Vec3& b, const Vec3& c, int m, std::vector<Vec3>& out);

}  // namespace skyleaf
