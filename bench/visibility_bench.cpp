// Shadow-ray throughput of the Embree back end on a synthetic canopy, and BVH build time.
//
// The canopy: N single-triangle leaves, equilateral with 4–6 cm sides, random centres in
// a 10 m × 10 m × 2 m slab and random orientations (N = 100 k is a leaf area index of
// about 1). Each benchmark iteration casts one shadow ray per leaf for each of 256
// directions of the upper hemisphere, from the leaf centroid offset by a scene-scaled
// epsilon (1e-6 × the canopy's bounding radius) along the normal, flipped to the side
// facing the light, as the integrator does. Rays are cut into chunks of 4096 that TBB
// spreads over its default thread count; each chunk is one VisibilityQuery::occluded
// call, with t_far = 2 × radius + 4 × offset as the integrator uses. items/s is rays per
// second of wall time; "Mrays_per_cpu_s" divides by the process CPU time instead, which
// stays meaningful when other jobs share the cores; "occluded" is the fraction of rays
// that hit a leaf.
//
// Names: occlusion/<mode>/<order>/<N>, with order "morton" (origins sorted along a
// Z curve) or "random" (triangle order, which for this generator is spatially random).
// The default run (N = 10 k) takes well under 2 minutes. Runs with N ≥ 100 k are named
// large/... and only run when a --benchmark_filter selects them, e.g.
//   skyleaf_bench --benchmark_filter='large/occlusion/.*/1000000'
// (1 M leaves on 2 idle cores: 40 s for stream/morton, 1–3 min for the other modes and
// for random order, over 15 min for stream_coherent; a few hundred MB of memory).
//
// This file also provides main() for the whole skyleaf_bench suite.
#include "skyleaf/mesh.h"
#include "skyleaf/morton_order.h"
#include "skyleaf/visibility.h"

#include <benchmark/benchmark.h>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>

#include <array>
#include <atomic>
#include <ctime>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace skyleaf {
namespace {

constexpr std::size_t kChunk = 4096;
constexpr int kDirections = 256;
/// Origin offset as a fraction of the canopy's bounding radius. Float rounding of a
/// 7 m scene is ~5e-7 m; 1e-8 × radius still lets a few per cent of rays hit their own
/// leaf, 1e-7 × radius none (measured on the tilted-leaf scene of visibility_test).
constexpr double kOffsetFraction = 1e-6;

/// N random leaves in the slab [0,10] × [0,10] × [0,2] m.
Mesh random_canopy(std::size_t n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  Mesh mesh;
  mesh.positions.reserve(3 * n);
  mesh.triangles.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 centre{10.0 * u01(rng), 10.0 * u01(rng), 2.0 * u01(rng)};
    Vec3 normal{gauss(rng), gauss(rng), gauss(rng)};
    normal = glm::normalize(normal);
    const Vec3 helper = std::abs(normal.z) < 0.9 ? Vec3{0, 0, 1} : Vec3{1, 0, 0};
    const Vec3 t1 = glm::normalize(glm::cross(normal, helper));
    const Vec3 t2 = glm::cross(normal, t1);
    const double side = 0.04 + 0.02 * u01(rng);
    const double circumradius = side / std::sqrt(3.0);
    const double spin = kTwoPi * u01(rng);
    const auto base = static_cast<uint32_t>(mesh.positions.size());
    for (int c = 0; c < 3; ++c) {
      const double a = spin + kTwoPi * c / 3.0;
      mesh.positions.push_back(centre + circumradius * (std::cos(a) * t1 + std::sin(a) * t2));
    }
    mesh.triangles.push_back({base, base + 1, base + 2});
  }
  mesh.triangle_leaf.assign(n, 0);
  mesh.triangle_source_face.resize(n);
  for (std::size_t i = 0; i < n; ++i) mesh.triangle_source_face[i] = static_cast<uint32_t>(i);
  mesh.leaves = {Leaf{"canopy", -1, true}};
  return mesh;
}

/// 256 directions spread evenly over the upper hemisphere (a Fibonacci spiral).
std::vector<Vec3> hemisphere_directions(int count) {
  const double golden_angle = kPi * (3.0 - std::sqrt(5.0));
  std::vector<Vec3> dirs;
  for (int k = 0; k < count; ++k) {
    const double z = (k + 0.5) / count;
    const double r = std::sqrt(1.0 - z * z);
    const double phi = golden_angle * k;
    dirs.push_back({r * std::cos(phi), r * std::sin(phi), z});
  }
  return dirs;
}

/// CPU time of the whole process (all threads), seconds.
double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// A canopy with its ray sample points in both orders and a scene, built once per N.
struct Canopy {
  Mesh mesh;
  std::vector<Vec3> centroid_random, normal_random;  // triangle order
  std::vector<Vec3> centroid_morton, normal_morton;  // Morton order of the centroids
  double offset = 0.0;
  double t_far = 0.0;
  std::unique_ptr<EmbreeScene> scene;
};

Canopy& canopy(std::size_t n) {
  static std::map<std::size_t, std::unique_ptr<Canopy>> cache;
  auto& slot = cache[n];
  if (!slot) {
    slot = std::make_unique<Canopy>();
    Canopy& c = *slot;
    c.mesh = random_canopy(n, 12345 + n);
    for (std::size_t t = 0; t < n; ++t) {
      c.centroid_random.push_back((c.mesh.corner(t, 0) + c.mesh.corner(t, 1) + c.mesh.corner(t, 2)) / 3.0);
      c.normal_random.push_back(triangle_normal(c.mesh, t));
    }
    for (uint32_t i : morton_order(c.centroid_random)) {
      c.centroid_morton.push_back(c.centroid_random[i]);
      c.normal_morton.push_back(c.normal_random[i]);
    }
    const double radius = mesh_bounds(c.mesh).radius();
    c.offset = kOffsetFraction * radius;
    c.t_far = 2.0 * radius + 4.0 * c.offset;  // as the integrator: the whole bounding sphere
    c.scene = std::make_unique<EmbreeScene>(c.mesh);
  }
  return *slot;
}

/// One pass: every leaf, every direction. Returns the number of occluded rays.
std::size_t cast_all(const EmbreeScene& scene, const std::vector<Vec3>& centroids, const std::vector<Vec3>& normals,
                     const std::vector<Vec3>& directions, double offset, double t_far) {
  struct Scratch {
    std::vector<Vec3> origins = std::vector<Vec3>(kChunk);
    std::vector<uint8_t> occluded = std::vector<uint8_t>(kChunk);
  };
  static tbb::enumerable_thread_specific<Scratch> scratch;
  std::atomic<std::size_t> total{0};
  const std::size_t n = centroids.size();
  for (const Vec3& dir : directions) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, kChunk), [&](const tbb::blocked_range<std::size_t>& r) {
      Scratch& s = scratch.local();
      const std::size_t m = r.size();
      for (std::size_t k = 0; k < m; ++k) {
        const Vec3& nrm = normals[r.begin() + k];
        const double side = glm::dot(nrm, dir) >= 0.0 ? offset : -offset;  // lit side of the leaf
        s.origins[k] = centroids[r.begin() + k] + side * nrm;
      }
      scene.occluded(s.origins.data(), m, dir, t_far, s.occluded.data());
      std::size_t hits = 0;
      for (std::size_t k = 0; k < m; ++k) hits += s.occluded[k];
      total.fetch_add(hits, std::memory_order_relaxed);
    }, tbb::simple_partitioner());
  }
  return total.load();
}

void occlusion_benchmark(benchmark::State& state, std::size_t n, OcclusionMode mode, bool morton, double offset_scale) {
  Canopy& c = canopy(n);
  c.scene->set_mode(mode);
  const std::vector<Vec3> dirs = hemisphere_directions(kDirections);
  const auto& centroids = morton ? c.centroid_morton : c.centroid_random;
  const auto& normals = morton ? c.normal_morton : c.normal_random;
  std::size_t occluded = 0;
  const double cpu_start = process_cpu_seconds();
  for (auto _ : state) {
    occluded = cast_all(*c.scene, centroids, normals, dirs, offset_scale * c.offset, c.t_far);
    benchmark::DoNotOptimize(occluded);
  }
  const double cpu = process_cpu_seconds() - cpu_start;
  const double rays_per_pass = static_cast<double>(n) * kDirections;
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * n * kDirections));
  state.counters["Mrays_per_cpu_s"] = rays_per_pass * static_cast<double>(state.iterations()) / cpu / 1e6;
  state.counters["occluded"] = static_cast<double>(occluded) / rays_per_pass;
  state.counters["threads"] = tbb::info::default_concurrency();
}

void build_benchmark(benchmark::State& state, std::size_t n, BvhQuality quality, bool robust) {
  const Mesh mesh = random_canopy(n, 12345 + n);
  EmbreeSceneOptions options;
  options.quality = quality;
  options.robust = robust;
  double commit = 0.0;
  std::size_t bytes = 0, peak = 0;
  for (auto _ : state) {
    EmbreeScene scene(mesh, options);
    commit = scene.build_seconds();
    bytes = scene.memory_bytes();
    peak = scene.peak_memory_bytes();
    benchmark::DoNotOptimize(scene);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * n));  // triangles/s
  state.counters["commit_s"] = commit;
  state.counters["MB"] = static_cast<double>(bytes) / 1e6;
  state.counters["peak_MB"] = static_cast<double>(peak) / 1e6;
}

void morton_benchmark(benchmark::State& state, std::size_t n) {
  const std::vector<Vec3>& points = canopy(n).centroid_random;
  for (auto _ : state) benchmark::DoNotOptimize(morton_order(points));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * n));
}

/// Ray throughput in a second scene built with other options (robust flag, quality).
void options_benchmark(benchmark::State& state, std::size_t n, EmbreeSceneOptions options) {
  Canopy& c = canopy(n);
  const EmbreeScene scene(c.mesh, options);
  const std::vector<Vec3> dirs = hemisphere_directions(kDirections);
  const double cpu_start = process_cpu_seconds();
  for (auto _ : state) {
    benchmark::DoNotOptimize(cast_all(scene, c.centroid_morton, c.normal_morton, dirs, c.offset, c.t_far));
  }
  const double cpu = process_cpu_seconds() - cpu_start;
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * n * kDirections));
  state.counters["Mrays_per_cpu_s"] =
      static_cast<double>(n) * kDirections * static_cast<double>(state.iterations()) / cpu / 1e6;
}

const char* quality_name(BvhQuality q) {
  switch (q) {
    case BvhQuality::kLow: return "low";
    case BvhQuality::kMedium: return "medium";
    case BvhQuality::kHigh: return "high";
  }
  return "?";
}

void register_all() {
  const std::array<OcclusionMode, 6> modes = {OcclusionMode::kSingle,  OcclusionMode::kPacket4,
                                              OcclusionMode::kPacket8, OcclusionMode::kPacket16,
                                              OcclusionMode::kStream,  OcclusionMode::kStreamCoherent};
  for (std::size_t n : {std::size_t{10000}, std::size_t{100000}, std::size_t{1000000}}) {
    const std::string prefix = n >= 100000 ? "large/" : "";
    const std::string suffix = "/" + std::to_string(n);
    for (bool robust : {false, true}) {
      for (BvhQuality q : {BvhQuality::kLow, BvhQuality::kMedium, BvhQuality::kHigh}) {
        const std::string name = prefix + "build/" + quality_name(q) + (robust ? "_robust" : "") + suffix;
        benchmark::RegisterBenchmark(name.c_str(), build_benchmark, n, q, robust)->Unit(benchmark::kMillisecond);
      }
    }
    benchmark::RegisterBenchmark((prefix + "morton_order" + suffix).c_str(), morton_benchmark, n)
        ->Unit(benchmark::kMillisecond);
    for (bool morton : {true, false}) {
      for (OcclusionMode mode : modes) {
        const std::string name =
            prefix + "occlusion/" + occlusion_mode_name(mode) + (morton ? "/morton" : "/random") + suffix;
        benchmark::RegisterBenchmark(name.c_str(), occlusion_benchmark, n, mode, morton, 1.0)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
      }
    }
    // Origins exactly at the centroids: how many rays then hit their own leaf.
    const EmbreeSceneOptions defaults;
    benchmark::RegisterBenchmark((prefix + "occlusion/offset0/" + occlusion_mode_name(defaults.mode) + "/morton" + suffix).c_str(),
                                 occlusion_benchmark, n, defaults.mode, true, 0.0)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    for (bool robust : {false, true}) {
      for (BvhQuality q : {BvhQuality::kMedium, BvhQuality::kHigh}) {
        EmbreeSceneOptions options;
        options.robust = robust;
        options.quality = q;
        const std::string name = prefix + "scene_options/" + occlusion_mode_name(options.mode) + "/" + quality_name(q) +
                                 (robust ? "_robust" : "") + "/morton" + suffix;
        benchmark::RegisterBenchmark(name.c_str(), options_benchmark, n, options)->Unit(benchmark::kMillisecond)->UseRealTime();
      }
    }
  }
}

}  // namespace
}  // namespace skyleaf

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  skyleaf::register_all();
  // Without an explicit filter, leave out the 100 k and 1 M canopies (tens of minutes).
  const std::string filter = benchmark::GetBenchmarkFilter();
  if (filter.empty() || filter == "." || filter == "all") benchmark::SetBenchmarkFilter("-^large/");
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
