#include "skyleaf/score/leaf_table.h"

#include <algorithm>
#include <cstring>
#include <unordered_map>

namespace skyleaf {
namespace {

struct PositionHash {
  std::size_t operator()(const Vec3& p) const {
    uint64_t h = 1469598103934665603ull;
    for (int i = 0; i < 3; ++i) {
      uint64_t bits;
      const double v = p[i] == 0.0 ? 0.0 : p[i];  // +0 and −0 weld
      std::memcpy(&bits, &v, sizeof bits);
      h = (h ^ bits) * 1099511628211ull;
    }
    return static_cast<std::size_t>(h);
  }
};

}  // namespace

std::vector<uint8_t> closed_shell_leaves(const Mesh& mesh) {
  // Weld coincident vertices: real plant files duplicate them along seams.
  std::unordered_map<Vec3, uint32_t, PositionHash> weld;
  std::vector<uint32_t> welded(mesh.positions.size());
  for (std::size_t v = 0; v < mesh.positions.size(); ++v)
    welded[v] = weld.emplace(mesh.positions[v], static_cast<uint32_t>(weld.size())).first->second;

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
  std::vector<uint32_t> leaf_triangles(mesh.leaves.size(), 0);
  std::vector<EdgeUse> uses;
  uses.reserve(3 * mesh.triangle_count());
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const uint32_t leaf = mesh.triangle_leaf[t];
    ++leaf_triangles[leaf];
    for (int e = 0; e < 3; ++e) {
      uint64_t a = welded[mesh.triangles[t][static_cast<std::size_t>(e)]];
      uint64_t b = welded[mesh.triangles[t][static_cast<std::size_t>((e + 1) % 3)]];
      if (a == b) continue;
      if (a > b) std::swap(a, b);
      uses.push_back({leaf, (a << 32) | b});
    }
  }
  std::sort(uses.begin(), uses.end());
  std::vector<uint8_t> open(mesh.leaves.size(), 0);
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i + 1;
    while (j < uses.size() && uses[j] == uses[i]) ++j;
    if (j - i != 2) open[uses[i].leaf] = 1;
    i = j;
  }
  std::vector<uint8_t> closed(mesh.leaves.size(), 0);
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
