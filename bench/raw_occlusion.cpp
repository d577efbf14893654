#include "raw_occlusion.h"

#include "skyleaf/trace/leaf_flux.h"
#include "skyleaf/score/leaf_table.h"
#include "skyleaf/mesh/plant_generator.h"

#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <xmmintrin.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <mutex>

namespace skyleaf::bench {
namespace {

constexpr std::size_t kChunk = 2048;  // triangles per task of the light-major and triangle-major loops
constexpr std::size_t kTile = 256;    // triangles per tile, as the scoring loop's default  // triangles per task, as the scoring loop's tiles
constexpr std::size_t kBlock = 256;   // rays per stream call, as EmbreeScene

// Shifted float origins lifted toward the front (+offset·n) and the back, per triangle:
// computed as EmbreeScene does ((sample ± offset·n) − shift in double, then rounded).
struct RawRays {
  std::vector<float> front, back;  // 3 per triangle
};

const RawRays& raw_rays(const BenchCanopy& c) {
  static std::mutex mutex;
  static std::map<const BenchCanopy*, RawRays> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(&c);
  if (it != cache.end()) return it->second;
  RawRays r;
  const Vec3 shift = c.scene->origin_shift();
  for (std::size_t t = 0; t < c.sample.size(); ++t) {
    for (int side = 0; side < 2; ++side) {
      const Vec3 p = (c.sample[t] + (side == 0 ? c.offset_m : -c.offset_m) * c.normal[t]) - shift;
      std::vector<float>& out = side == 0 ? r.front : r.back;
      out.push_back(static_cast<float>(p.x));
      out.push_back(static_cast<float>(p.y));
      out.push_back(static_cast<float>(p.z));
    }
  }
  return cache.emplace(&c, std::move(r)).first->second;
}

// FTZ/DAZ for the tracing thread, as Embree asks and EmbreeScene does.
struct DazScope {
  unsigned saved = _mm_getcsr();
  DazScope() { _mm_setcsr(saved | 0x8040u); }
  ~DazScope() { _mm_setcsr(saved); }
};

// The rays of one (batch of triangles, light): origin pointers and count; fills any layout.
struct Batch {
  const uint32_t* tri;  // triangle indices
  std::size_t count;
  const RawRays* rays;
  const Vec3* normal;
  float dir[3];
  Vec3 d;
  float tfar;
};

// Selected rays of a batch: for each triangle facing the light either way, its origin.
struct Selected {
  std::vector<const float*> origin;
};

void select(const Batch& b, Selected& s) {
  s.origin.clear();
  for (std::size_t k = 0; k < b.count; ++k) {
    const uint32_t t = b.tri[k];
    const double cosine = glm::dot(b.normal[t], b.d);
    if (cosine == 0.0) continue;
    s.origin.push_back(cosine > 0.0 ? &b.rays->front[3 * t] : &b.rays->back[3 * t]);
  }
}

void fill(RTCRay& ray, const float* o, const Batch& b) {
  ray.org_x = o[0];
  ray.org_y = o[1];
  ray.org_z = o[2];
  ray.tnear = 0.0f;
  ray.dir_x = b.dir[0];
  ray.dir_y = b.dir[1];
  ray.dir_z = b.dir[2];
  ray.time = 0.0f;
  ray.tfar = b.tfar;
  ray.mask = 0xFFFFFFFFu;
  ray.id = 0;
  ray.flags = 0;
}

uint64_t trace_single(RTCScene scene, const Batch& b, const Selected& s) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  uint64_t hits = 0;
  for (const float* o : s.origin) {
    RTCRay ray;
    fill(ray, o, b);
    rtcOccluded1(scene, &context, &ray);
    hits += ray.tfar < 0.0f;
  }
  return hits;
}

template <int N, typename RayN, void (*OccludedN)(const int*, RTCScene, RTCIntersectContext*, RayN*)>
uint64_t trace_packets(RTCScene scene, const Batch& b, const Selected& s) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  alignas(64) int valid[N];
  RayN p;
  uint64_t hits = 0;
  const std::size_t count = s.origin.size();
  for (std::size_t first = 0; first < count; first += N) {
    for (int k = 0; k < N; ++k) {
      const std::size_t i = std::min(first + static_cast<std::size_t>(k), count - 1);
      valid[k] = first + static_cast<std::size_t>(k) < count ? -1 : 0;
      const float* o = s.origin[i];
      p.org_x[k] = o[0];
      p.org_y[k] = o[1];
      p.org_z[k] = o[2];
      p.tnear[k] = 0.0f;
      p.dir_x[k] = b.dir[0];
      p.dir_y[k] = b.dir[1];
      p.dir_z[k] = b.dir[2];
      p.time[k] = 0.0f;
      p.tfar[k] = b.tfar;
      p.mask[k] = 0xFFFFFFFFu;
      p.id[k] = 0;
      p.flags[k] = 0;
    }
    OccludedN(valid, scene, &context, &p);
    for (int k = 0; k < N && first + static_cast<std::size_t>(k) < count; ++k) hits += p.tfar[k] < 0.0f;
  }
  return hits;
}

uint64_t trace_stream(RTCScene scene, const Batch& b, const Selected& s, bool coherent) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
  RTCRay rays[kBlock];
  uint64_t hits = 0;
  const std::size_t count = s.origin.size();
  for (std::size_t first = 0; first < count; first += kBlock) {
    const std::size_t m = std::min(kBlock, count - first);
    for (std::size_t k = 0; k < m; ++k) fill(rays[k], s.origin[first + k], b);
    rtcOccluded1M(scene, &context, rays, static_cast<unsigned>(m), sizeof(RTCRay));
    for (std::size_t k = 0; k < m; ++k) hits += rays[k].tfar < 0.0f;
  }
  return hits;
}

uint64_t trace_stream_np(RTCScene scene, const Batch& b, const Selected& s) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
  alignas(64) float ox[kBlock], oy[kBlock], oz[kBlock], tn[kBlock], dx[kBlock], dy[kBlock], dz[kBlock], tm[kBlock],
      tf[kBlock];
  alignas(64) unsigned mask[kBlock], id[kBlock], flags[kBlock];
  std::fill(tn, tn + kBlock, 0.0f);
  std::fill(dx, dx + kBlock, b.dir[0]);
  std::fill(dy, dy + kBlock, b.dir[1]);
  std::fill(dz, dz + kBlock, b.dir[2]);
  std::fill(tm, tm + kBlock, 0.0f);
  std::fill(mask, mask + kBlock, 0xFFFFFFFFu);
  std::fill(id, id + kBlock, 0u);
  std::fill(flags, flags + kBlock, 0u);
  RTCRayNp rays{ox, oy, oz, tn, dx, dy, dz, tm, tf, mask, id, flags};
  uint64_t hits = 0;
  const std::size_t count = s.origin.size();
  for (std::size_t first = 0; first < count; first += kBlock) {
    const std::size_t m = std::min(kBlock, count - first);
    for (std::size_t k = 0; k < m; ++k) {
      const float* o = s.origin[first + k];
      ox[k] = o[0];
      oy[k] = o[1];
      oz[k] = o[2];
      tf[k] = b.tfar;
    }
    rtcOccludedNp(scene, &context, &rays, static_cast<unsigned>(m));
    for (std::size_t k = 0; k < m; ++k) hits += tf[k] < 0.0f;
  }
  return hits;
}

uint64_t trace(RTCScene scene, RawMode mode, const Batch& b, const Selected& s) {
  switch (mode) {
    case RawMode::kSingle: return trace_single(scene, b, s);
    case RawMode::kPacket4: return trace_packets<4, RTCRay4, rtcOccluded4>(scene, b, s);
    case RawMode::kPacket8: return trace_packets<8, RTCRay8, rtcOccluded8>(scene, b, s);
    case RawMode::kPacket16: return trace_packets<16, RTCRay16, rtcOccluded16>(scene, b, s);
    case RawMode::kStream: return trace_stream(scene, b, s, false);
    case RawMode::kStreamCoherent: return trace_stream(scene, b, s, true);
    case RawMode::kStreamNp: return trace_stream_np(scene, b, s);
  }
  return 0;
}

Batch make_batch(const BenchCanopy& c, const RawRays& rays, const Light& l, const uint32_t* tri, std::size_t count) {
  const Vec3 d = l.direction;
  return Batch{tri, count, &rays, c.normal.data(),
               {static_cast<float>(d.x), static_cast<float>(d.y), static_cast<float>(d.z)}, d,
               static_cast<float>(c.t_far_m)};
}

}  // namespace

const char* raw_mode_name(RawMode mode) {
  switch (mode) {
    case RawMode::kSingle: return "single";
    case RawMode::kPacket4: return "packet4";
    case RawMode::kPacket8: return "packet8";
    case RawMode::kPacket16: return "packet16";
    case RawMode::kStream: return "stream";
    case RawMode::kStreamCoherent: return "stream_coherent";
    case RawMode::kStreamNp: return "stream_np";
  }
  return "?";
}

const char* loop_name(Loop loop) {
  switch (loop) {
    case Loop::kLightMajor: return "light_major";
    case Loop::kTiled: return "tiled";
    case Loop::kTriangleMajor: return "triangle_major";
  }
  return "?";
}

PassResult raw_pass(const BenchCanopy& c, const std::vector<Light>& lights, RawMode mode, Order order, Loop loop) {
  const RawRays& rays = raw_rays(c);
  const std::vector<uint32_t>& tri = order_of(c, order);
  const auto scene = static_cast<RTCScene>(c.scene->embree_scene());
  const std::size_t n = tri.size();
  static tbb::enumerable_thread_specific<Selected> scratch;
  std::atomic<uint64_t> ray_count{0}, hit_count{0};
  const auto t0 = std::chrono::steady_clock::now();
  // Counts are summed per task and added once: no shared atomics per ray.
  struct Counts {
    uint64_t rays = 0, hits = 0;
  };
  auto batch = [&](const Light& l, std::size_t first, std::size_t last, Counts& k) {
    Selected& s = scratch.local();
    const Batch b = make_batch(c, rays, l, tri.data() + first, last - first);
    select(b, s);
    k.rays += s.origin.size();
    k.hits += trace(scene, mode, b, s);
  };
  auto add = [&](const Counts& k) {
    ray_count.fetch_add(k.rays, std::memory_order_relaxed);
    hit_count.fetch_add(k.hits, std::memory_order_relaxed);
  };
  const tbb::blocked_range<std::size_t> chunks(0, n, kChunk);
  switch (loop) {
    case Loop::kLightMajor:
      for (const Light& l : lights) {
        tbb::parallel_for(chunks, [&](const tbb::blocked_range<std::size_t>& r) {
          const DazScope daz;
          Counts k;
          batch(l, r.begin(), r.end(), k);
          add(k);
        }, tbb::simple_partitioner());
      }
      break;
    case Loop::kTiled:
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, kTile), [&](const tbb::blocked_range<std::size_t>& r) {
        const DazScope daz;
        Counts k;
        for (const Light& l : lights) batch(l, r.begin(), r.end(), k);
        add(k);
      }, tbb::simple_partitioner());
      break;
    case Loop::kTriangleMajor:
      tbb::parallel_for(chunks, [&](const tbb::blocked_range<std::size_t>& r) {
        const DazScope daz;
        Counts k;
        // One rtcOccluded1 per ray straight from the precomputed origins (any `mode`).
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        for (std::size_t i = r.begin(); i < r.end(); ++i) {
          const uint32_t t = tri[i];
          for (const Light& l : lights) {
            const Batch b = make_batch(c, rays, l, &tri[i], 1);
            const double cosine = glm::dot(c.normal[t], b.d);
            if (cosine == 0.0) continue;
            RTCRay ray;
            fill(ray, cosine > 0.0 ? &rays.front[3 * t] : &rays.back[3 * t], b);
            rtcOccluded1(scene, &context, &ray);
            ++k.rays;
            k.hits += ray.tfar < 0.0f;
          }
        }
        add(k);
      }, tbb::simple_partitioner());
      break;
  }
  PassResult out;
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.rays = ray_count.load();
  out.occluded = hit_count.load();
  return out;
}

PassResult scoring_pass(const BenchCanopy& c, const std::vector<Light>& lights) {
  const auto t0 = std::chrono::steady_clock::now();
  const FluxResult r = compute_flux(c.mesh, {}, lights, *c.scene, FluxOptions{});
  PassResult out;
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.rays = r.rays;
  return out;
}

EndToEnd end_to_end(std::size_t n, const std::vector<Light>& lights) {
  using clock = std::chrono::steady_clock;
  auto since = [](clock::time_point t) { return std::chrono::duration<double>(clock::now() - t).count(); };
  EndToEnd e;
  auto t = clock::now();
  CanopyParams params;
  params.target_triangles = n;
  const Mesh mesh = make_canopy(params);
  e.generate_s = since(t);
  t = clock::now();
  const EmbreeScene scene(mesh);
  e.bvh_s = since(t);
  t = clock::now();
  const FluxResult flux = compute_flux(mesh, {}, lights, scene, FluxOptions{});
  e.trace_s = since(t);
  t = clock::now();
  const std::vector<LeafFlux> leaves = leaf_fluxes(mesh, flux, {});
  e.aggregate_s = since(t);
  e.rays = flux.rays;
  return e;
}

}  // namespace skyleaf::bench
