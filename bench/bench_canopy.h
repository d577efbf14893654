#pragma once
// The benchmark scenes: a make_canopy plot of flat leaves (the `skyleaf generate canopy`
// default) with N triangles, its BVHs, and the rays the scoring loop casts at m = 1
// (one per triangle and light, from the centroid sample lifted 1e-6 × the bounding
// radius toward the side facing the light), so every benchmark traces the same rays.
#include "skyleaf/sky/light.h"
#include "skyleaf/mesh/mesh.h"
#include "skyleaf/trace/visibility.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace skyleaf::bench {

/// A canopy of about n triangles, cached per n for the life of the process.
struct BenchCanopy {
  Mesh mesh;
  std::unique_ptr<EmbreeScene> scene;  ///< the scoring loop's back end (default options)
  std::vector<Vec3> sample;            ///< per triangle (file order): the m = 1 sample
  std::vector<Vec3> normal;            ///< per triangle: unit front normal
  std::vector<uint32_t> morton;        ///< triangles along the Morton curve of their centroids
  std::vector<uint32_t> shuffled;      ///< triangles in a seeded random order
  std::vector<uint32_t> file;          ///< 0 .. n−1
  double offset_m = 0.0, t_far_m = 0.0;
  double generate_seconds = 0.0;
};
const BenchCanopy& bench_canopy(std::size_t n);

/// p sky lights of a CIE overcast-type sky (cie:12, no direct beam) plus the ground
/// light: what `skyleaf score` traces for a diffuse sky (p + 1 lights), those with
/// excitance > 0 only, as the scoring loop keeps them. Cached per p.
const std::vector<Light>& bench_lights(int p);

/// Which loop order a pass uses.
enum class Order { kFile, kMorton, kShuffled };
const std::vector<uint32_t>& order_of(const BenchCanopy& c, Order order);
const char* order_name(Order order);  // "file", "morton", "shuffled"

/// Process CPU seconds (all threads) and peak resident bytes, for counters.
double process_cpu_seconds();

}  // namespace skyleaf::bench
