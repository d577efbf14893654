#pragma once
/// Z-order (Morton) sorting of points, which is what makes shadow-ray batches
/// spatially coherent: consecutive origins of a Morton-sorted list are near each other,
/// so a chunk of a few thousand rays sharing one direction walks the same few BVH nodes
/// and triangles, and stays in cache. Leaf triangles in file order are usually not
/// ordered that way (an L-system or a scanner writes leaves in its own order).
#include "skyleaf/core/math.h"

#include <cstdint>
#include <vector>

namespace skyleaf {

/// 63-bit Morton code of `p` inside the box [lo, hi]: each coordinate is quantised to
/// 21 bits over its axis of the box (an axis of zero extent quantises to 0; points
/// outside the box are clamped onto it) and the bits are interleaved with x in the
/// lowest bit of each triple, then y, then z. A non-finite coordinate quantises to the
/// top of its axis.
uint64_t morton_code(const Vec3& p, const Vec3& lo, const Vec3& hi);

/// The permutation that sorts `points` along the Morton curve of their bounding box:
/// result[k] is the index (into `points`) of the k-th point along the curve. Points with
/// equal codes keep their input order, so the result is deterministic.
/// Size: points.size(), which must be < 2³²; a permutation of 0 .. points.size()−1.
std::vector<uint32_t> morton_order(const std::vector<Vec3>& points);

}  // namespace skyleaf
