#pragma once
// Raw Embree occlusion on the scoring loop's rays, with nothing of skyleaf in the timed
// path but the loop: origins are precomputed floats (shifted to the scene's frame and
// lifted toward either side), so a pass costs ray filling plus the Embree call. This is
// the "best the hardware allows" the scoring loop is measured against, and the naive
// baseline (rtcOccluded1 per ray, triangles in file order) it must beat by 2×.
#include "bench_canopy.h"

#include <cstdint>
#include <vector>

namespace skyleaf::bench {

enum class RawMode {
  kSingle,          ///< rtcOccluded1 per ray
  kPacket4,         ///< rtcOccluded4, SoA packets of 4 (tail lanes masked)
  kPacket8,         ///< rtcOccluded8
  kPacket16,        ///< rtcOccluded16 (emulated with AVX2)
  kStream,          ///< rtcOccluded1M, AOS blocks of 256, RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT
  kStreamCoherent,  ///< the same with RTC_INTERSECT_CONTEXT_FLAG_COHERENT
  kStreamNp,        ///< rtcOccludedNp, SoA blocks of 256, incoherent
};
const char* raw_mode_name(RawMode mode);

/// How a pass walks (triangle, light) pairs. All three cast the same rays.
enum class Loop {
  kLightMajor,     ///< per light, all triangles in chunks of 2048 (TBB over chunks)
  kTiled,          ///< per tile of 256 consecutive triangles, all lights (TBB over tiles)
  kTriangleMajor,  ///< per triangle, all lights, rtcOccluded1 whatever the mode (TBB over chunks of 2048)
};
const char* loop_name(Loop loop);

struct PassResult {
  uint64_t rays = 0;
  uint64_t occluded = 0;
  double wall_s = 0.0;
  double mrays_per_s() const { return wall_s > 0.0 ? static_cast<double>(rays) / wall_s / 1e6 : 0.0; }
};

/// One pass over every (triangle, light) pair of `lights` on canopy `c`, triangles in
/// `order`, on TBB's default thread count. Pairs whose cosine is exactly 0 cast nothing,
/// as in the scoring loop.
PassResult raw_pass(const BenchCanopy& c, const std::vector<Light>& lights, RawMode mode, Order order, Loop loop);

/// The scoring loop (compute_flux, m = 1, two sides, Embree stream back end) on the same
/// canopy and lights.
PassResult scoring_pass(const BenchCanopy& c, const std::vector<Light>& lights);

/// `skyleaf score`'s library path end to end on a fresh canopy of about n triangles:
/// generate, BVH build, compute_flux, leaf_fluxes; seconds of each, rays cast.
struct EndToEnd {
  double generate_s = 0.0, bvh_s = 0.0, trace_s = 0.0, aggregate_s = 0.0;
  uint64_t rays = 0;
  double total_s() const { return generate_s + bvh_s + trace_s + aggregate_s; }
};
EndToEnd end_to_end(std::size_t n, const std::vector<Light>& lights);

}  // namespace skyleaf::bench
