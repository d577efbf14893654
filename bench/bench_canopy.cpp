#include "bench_canopy.h"

#include "skyleaf/core/morton_order.h"
#include "skyleaf/mesh/plant_generator.h"
#include "skyleaf/sky/sky.h"
#include "skyleaf/trace/triangle_samples.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <map>
#include <mutex>
#include <numeric>
#include <random>

namespace skyleaf::bench {

const BenchCanopy& bench_canopy(std::size_t n) {
  static std::mutex mutex;
  static std::map<std::size_t, std::unique_ptr<BenchCanopy>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[n];
  if (slot) return *slot;
  slot = std::make_unique<BenchCanopy>();
  BenchCanopy& c = *slot;
  const auto t0 = std::chrono::steady_clock::now();
  CanopyParams params;
  params.target_triangles = n;
  c.mesh = make_canopy(params);
  c.generate_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  c.scene = std::make_unique<EmbreeScene>(c.mesh);
  const std::size_t count = c.mesh.triangle_count();
  std::vector<Vec3> centroid(count);
  for (std::size_t t = 0; t < count; ++t) {
    centroid[t] = (c.mesh.corner(t, 0) + c.mesh.corner(t, 1) + c.mesh.corner(t, 2)) / 3.0;  // as compute_flux sorts
    std::vector<Vec3> one;
    append_triangle_samples(c.mesh.corner(t, 0), c.mesh.corner(t, 1), c.mesh.corner(t, 2), 1, one);
    c.sample.push_back(one[0]);
    c.normal.push_back(triangle_normal(c.mesh, t));
  }
  c.morton = morton_order(centroid);
  c.file.resize(count);
  std::iota(c.file.begin(), c.file.end(), 0u);
  c.shuffled = c.file;
  std::shuffle(c.shuffled.begin(), c.shuffled.end(), std::mt19937_64(99));
  const double radius = std::max(mesh_bounds(c.mesh).radius(), 1e-9);
  c.offset_m = 1e-6 * radius;  // FluxOptions' default
  c.t_far_m = 2.0 * radius + 4.0 * c.offset_m;
  return c;
}

const std::vector<Light>& bench_lights(int p) {
  static std::mutex mutex;
  static std::map<int, std::vector<Light>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(p);
  if (it != cache.end()) return it->second;
  SkyConditions c;
  c.model = parse_sky_model("cie:12");
  c.timing = SunTiming::kFixed;
  c.sun_zenith_rad = 0.6;
  c.dhi_w_m2 = 100.0;
  c.dni_w_m2 = 0.0;
  DiscretizeOptions o;
  o.lights = p;
  std::vector<Light> kept;
  for (const Light& l : make_sky(c, o).lights)
    if (l.excitance > 0.0) kept.push_back(l);
  return cache.emplace(p, std::move(kept)).first->second;
}

const std::vector<uint32_t>& order_of(const BenchCanopy& c, Order order) {
  switch (order) {
    case Order::kFile: return c.file;
    case Order::kMorton: return c.morton;
    case Order::kShuffled: return c.shuffled;
  }
  return c.file;
}

const char* order_name(Order order) {
  switch (order) {
    case Order::kFile: return "file";
    case Order::kMorton: return "morton";
    case Order::kShuffled: return "shuffled";
  }
  return "?";
}

double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace skyleaf::bench
