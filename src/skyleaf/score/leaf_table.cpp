#include "skyleaf/score/leaf_table.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <cstring>

namespace skyleaf {
namespace {

// A position's coordinates as integers that are equal exactly when the doubles are
// (+0 and −0 weld; the mesh holds no NaN), in an order that groups equal positions.
struct WeldKey {
  uint64_t bits[3];
  uint32_t vertex;
  bool operator<(const WeldKey& o) const {
    for (int i = 0; i < 3; ++i)
      if (bits[i] != o.bits[i]) return bits[i] < o.bits[i];
    return vertex < o.vertex;
  }
  bool same_position(const WeldKey& o) const {
    return bits[0] == o.bits[0] && bits[1] == o.bits[1] && bits[2] == o.bits[2];
  }
};

// Each vertex's representative: the lowest-numbered vertex at the same position (real
// plant files duplicate vertices along seams). A parallel sort rather than a hash map:
// 10^6 vertices hash in a third of a second on one core.
std::vector<uint32_t> weld_vertices(const Mesh& mesh) {
  std::vector<WeldKey> keys(mesh.positions.size());
  tbb::parallel_for(std::size_t{0}, keys.size(), [&](std::size_t v) {
    for (int i = 0; i < 3; ++i) {
      const double x = mesh.positions[v][i] == 0.0 ? 0.0 : mesh.positions[v][i];
      std::memcpy(&keys[v].bits[i], &x, sizeof x);
    }
    keys[v].vertex = static_cast<uint32_t>(v);
  });
  tbb::parallel_sort(keys.begin(), keys.end());  // a total order: the same for any thread count
  std::vector<uint32_t> welded(keys.size());
  for (std::size_t i = 0, first = 0; i < keys.size(); ++i) {
    if (!keys[i].same_position(keys[first])) first = i;
    welded[keys[i].vertex] = keys[first].vertex;
  }
  return welded;
}

}  // namespace

std::vector<uint8_t> closed_shell_leaves(const Mesh& mesh) {
  std::vector<uint32_t> leaf_triangles(mesh.leaves.size(), 0);
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) ++leaf_triangles[mesh.triangle_leaf[t]];
  // Fewer than 4 triangles never close a shell: such leaves (a canopy of single
  // triangles) need no edges at all.
  std::vector<uint8_t> closed(mesh.leaves.size(), 0);
  if (std::none_of(leaf_triangles.begin(), leaf_triangles.end(), [](uint32_t n) { return n >= 4; })) return closed;
  const std::vector<uint32_t> welded = weld_vertices(mesh);

  // A leaf is a closed shell when every edge of it is used by exactly two of its
  // triangles. One sorted list of (leaf, edge) uses instead of a hash map per leaf:
  // a canopy of 10^6 triangles has 10^5 leaves, and that many maps cost more to
  // allocate than the whole sort.
  struct EdgeUse {
    uint32_t leaf;
    uint64_t edge;
    bool operator<(const EdgeUse& o) const { return leaf != o.leaf ? leaf < o.leaf : edge < o.edge; }
    bool operator==(const EdgeUse& o) const { return leaf == o.leaf && edge == o.edge; }
  };
  std::vector<EdgeUse> uses;
  uses.reserve(3 * mesh.triangle_count());
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const uint32_t leaf = mesh.triangle_leaf[t];
    if (leaf_triangles[leaf] < 4) continue;
    for (int e = 0; e < 3; ++e) {
      uint64_t a = welded[mesh.triangles[t][static_cast<std::size_t>(e)]];
      uint64_t b = welded[mesh.triangles[t][static_cast<std::size_t>((e + 1) % 3)]];
      if (a == b) continue;
      if (a > b) std::swap(a, b);
      uses.push_back({leaf, (a << 32) | b});
    }
  }
  tbb::parallel_sort(uses.begin(), uses.end());  // equal uses are identical: any order of them is the same list
  std::vector<uint8_t> open(mesh.leaves.size(), 0);
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i + 1;
    while (j < uses.size() && uses[j] == uses[i]) ++j;
    if (j - i != 2) open[uses[i].leaf] = 1;
    i = j;
  }
  for (std::size_t l = 0; l < mesh.leaves.size(); ++l) closed[l] = leaf_triangles[l] >= 4 && !open[l];
  return closed;
}

std::vector<LeafFlux> leaf_fluxes(const Mesh& mesh, const FluxResult& flux, const std::vector<uint8_t>& receiver) {
  const std::vector<uint8_t> closed = closed_shell_leaves(mesh);
  std::vector<LeafFlux> by_leaf(mesh.leaves.size());
  std::vector<double> seen(mesh.leaves.size(), 0.0);
  std::vector<uint8_t> receives(mesh.leaves.size(), 0);
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    if (!receiver.empty() && !receiver[t]) continue;
    const uint32_t l = mesh.triangle_leaf[t];
    receives[l] = 1;
    LeafFlux& row = by_leaf[l];
    const TriangleFlux& f = flux.triangles[t];
    const double area = triangle_area(mesh, t);
    ++row.triangles;
    row.triangle_area_m2 += area;
    row.flux_front_w += f.front_w;
    row.flux_back_w += f.back_w;
    row.flux_sun_w += f.sun_w;
    row.flux_sky_w += f.sky_w;
    row.flux_ground_w += f.ground_w;
    seen[l] += area * f.sun_seen_w_m2;
  }
  std::vector<LeafFlux> out;
  for (std::size_t l = 0; l < by_leaf.size(); ++l) {
    if (!receives[l]) continue;
    LeafFlux row = by_leaf[l];
    row.leaf = static_cast<uint32_t>(l);
    row.name = mesh.leaves[l].name;
    row.closed_shell = closed[l];
    row.leaf_area_m2 = row.closed_shell ? 0.5 * row.triangle_area_m2 : row.triangle_area_m2;
    row.flux_w = row.flux_front_w + row.flux_back_w;
    row.irradiance_w_m2 = row.leaf_area_m2 > 0.0 ? row.flux_w / row.leaf_area_m2 : 0.0;
    if (flux.sun_excitance_w_m2 > 0.0 && row.leaf_area_m2 > 0.0)
      row.sunlit_fraction = std::min(1.0, seen[l] / (row.leaf_area_m2 * flux.sun_excitance_w_m2));
    out.push_back(row);
  }
  return out;
}

}  // namespace skyleaf
