// The scoring loop against raw Embree on the same rays (issue targets: the loop at
// ≥ 85 % of the best raw mode, ≥ 2× naive rtcOccluded1 in triangle order), measured
// side by side in one run. Canopy triangle count: SKYLEAF_BENCH_TRIANGLES (default 200k).
#include "skyleaf/leaf_flux.h"
#include "skyleaf/morton_order.h"
#include "skyleaf/plant_generator.h"
#include "skyleaf/sky.h"
#include "skyleaf/visibility.h"

#include <benchmark/benchmark.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cstdlib>
#include <memory>

namespace skyleaf {
namespace {

struct Setup {
  Mesh mesh;
  std::unique_ptr<EmbreeScene> scene;
  std::vector<Light> lights;      // 256 sky lights + ground, as a canopy run uses
  std::vector<Vec3> centroids;    // triangle order
  std::vector<Vec3> normals;
  std::vector<uint32_t> morton;   // permutation of triangles
  double offset = 0.0, t_far = 0.0;
};

const Setup& setup() {
  static const Setup s = [] {
    Setup out;
    CanopyParams p;
    const char* env = std::getenv("SKYLEAF_BENCH_TRIANGLES");
    p.target_triangles = env ? static_cast<std::size_t>(std::atol(env)) : 200000;
    out.mesh = make_canopy(p);
    out.scene = std::make_unique<EmbreeScene>(out.mesh);
    SkyConditions c;
    c.model = parse_sky_model("cie:12");
    c.timing = SunTiming::kFixed;
    c.sun_zenith_rad = 0.6;
    c.dhi_w_m2 = 100.0;
    c.dni_w_m2 = 0.0;
    DiscretizeOptions o;
    o.lights = 256;
    out.lights = make_sky(c, o).lights;
    for (std::size_t t = 0; t < out.mesh.triangle_count(); ++t) {
      out.centroids.push_back((out.mesh.corner(t, 0) + out.mesh.corner(t, 1) + out.mesh.corner(t, 2)) / 3.0);
      out.normals.push_back(triangle_normal(out.mesh, t));
    }
    out.morton = morton_order(out.centroids);
    const double radius = mesh_bounds(out.mesh).radius();
    out.offset = 1e-6 * radius;
    out.t_far = 2.0 * radius + 4.0 * out.offset;
    return out;
  }();
  return s;
}

// Raw Embree on the integrator's rays: per light, every triangle's centroid lifted to
// the side facing the light, in `order`, in batches of `batch` through one mode.
void raw(benchmark::State& state, OcclusionMode mode, bool sorted) {
  const Setup& s = setup();
  s.scene->set_mode(mode);
  const std::size_t n = s.centroids.size();
  uint64_t rays = 0;
  for (auto _ : state) {
    for (const Light& l : s.lights) {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 2048), [&](const tbb::blocked_range<std::size_t>& r) {
        std::vector<Vec3> origins;
        origins.reserve(r.size());
        for (std::size_t i = r.begin(); i < r.end(); ++i) {
          const std::size_t t = sorted ? s.morton[i] : i;
          const double c = glm::dot(s.normals[t], l.direction);
          if (c == 0.0) continue;
          origins.push_back(s.centroids[t] + (c > 0 ? s.offset : -s.offset) * s.normals[t]);
        }
        std::vector<uint8_t> hit(origins.size());
        s.scene->occluded(origins.data(), origins.size(), l.direction, s.t_far, hit.data());
        benchmark::DoNotOptimize(hit.data());
      });
      rays += n;
    }
  }
  state.SetItemsProcessed(static_cast<int64_t>(rays));
  s.scene->set_mode(OcclusionMode::kStream);
}

void BM_RawSingleTriangleOrder(benchmark::State& st) { raw(st, OcclusionMode::kSingle, false); }
void BM_RawSingleMorton(benchmark::State& st) { raw(st, OcclusionMode::kSingle, true); }
void BM_RawPacket8Morton(benchmark::State& st) { raw(st, OcclusionMode::kPacket8, true); }
void BM_RawPacket16Morton(benchmark::State& st) { raw(st, OcclusionMode::kPacket16, true); }
void BM_RawStreamMorton(benchmark::State& st) { raw(st, OcclusionMode::kStream, true); }
void BM_RawStreamCoherentMorton(benchmark::State& st) { raw(st, OcclusionMode::kStreamCoherent, true); }

// The full scoring loop (compute_flux, m = 1, two sides) on the same scene and lights.
void BM_ScoringLoop(benchmark::State& state) {
  const Setup& s = setup();
  uint64_t rays = 0;
  for (auto _ : state) {
    const FluxResult r = compute_flux(s.mesh, {}, s.lights, *s.scene, FluxOptions{});
    rays += r.rays;
    benchmark::DoNotOptimize(r.triangles.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(rays));
}

BENCHMARK(BM_RawSingleTriangleOrder)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();
BENCHMARK(BM_RawSingleMorton)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();
BENCHMARK(BM_RawPacket8Morton)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();
BENCHMARK(BM_RawPacket16Morton)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();
BENCHMARK(BM_RawStreamMorton)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();
BENCHMARK(BM_RawStreamCoherentMorton)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();
BENCHMARK(BM_ScoringLoop)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();

}  // namespace
}  // namespace skyleaf
