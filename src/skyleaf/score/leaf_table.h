#pragma once
/// Per-leaf sums of the per-triangle flux (a leaf's flux is the sum over its
/// triangles, model.md §8), with the leaf's one-sided area.
#include "skyleaf/trace/leaf_flux.h"
#include "skyleaf/mesh/mesh.h"

#include <string>
#include <vector>

namespace skyleaf {

struct LeafFlux {
  uint32_t leaf = 0;          ///< index into Mesh::leaves
  std::string name;
  std::size_t triangles = 0;
  double triangle_area_m2 = 0.0;  ///< Σ of its triangles' areas
  /// Whether the leaf is a closed thin shell (both faces modelled as triangles: every
  /// edge, with coincident vertices welded, shared by exactly two triangles).
  bool closed_shell = false;
  /// One-sided leaf area: the triangle area, or half of it for a closed shell.
  double leaf_area_m2 = 0.0;
  double flux_w = 0.0, flux_sun_w = 0.0, flux_sky_w = 0.0, flux_ground_w = 0.0;
  double flux_front_w = 0.0, flux_back_w = 0.0;
  double irradiance_w_m2 = 0.0;  ///< flux / one-sided leaf area (0 for zero area)
  /// Share of the direct beam reaching the leaf unshadowed, area-weighted over its
  /// one-sided area, in [0, 1]; 0 without sun lights.
  double sunlit_fraction = 0.0;
};

/// One row per receiving leaf (leaves with at least one receiver triangle), in leaf order.
std::vector<LeafFlux> leaf_fluxes(const Mesh& mesh, const FluxResult& flux, const std::vector<uint8_t>& receiver);

/// Per-leaf closed-shell flags (see LeafFlux::closed_shell), by leaf index.
std::vector<uint8_t> closed_shell_leaves(const Mesh& mesh);

}  // namespace skyleaf
