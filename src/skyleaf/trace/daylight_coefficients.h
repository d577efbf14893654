#pragma once
/// Daylight coefficients: the geometry's part of every leaf's flux from a fixed set of
/// directions, traced once and reused for any number of skies (a season of weather
/// steps). For leaf l and direction d_k,
///   C_lk = Σ_{triangles j of l} Σ_{sides s facing d_k} A_j V_jk n_s,
/// a vector (n_s the side's unit normal, V_jk the share of its sample points whose
/// shadow ray toward d_k escapes). A light of moment M along d_k (M = E d_k for a
/// parallel light, M = ∫_F L ω dω for a sky face) then gives the leaf M·C_lk: for a
/// parallel light along d_k this is exactly compute_flux's A E V max(0, n·d); for a
/// sky face it is the moment rule with the face's visibility taken along d_k.
#include "skyleaf/mesh/mesh.h"
#include "skyleaf/trace/leaf_flux.h"
#include "skyleaf/trace/visibility_query.h"

#include <cstdint>
#include <vector>

namespace skyleaf {

struct DaylightCoefficients {
  std::size_t leaves = 0;      ///< mesh.leaves.size(); leaves without receivers stay zero
  std::size_t directions = 0;
  std::vector<Vec3> front, back;  ///< leaves × directions, leaf-major: the front and back sides
  uint64_t rays = 0;

  Vec3 at(std::size_t leaf, std::size_t k) const { return front[leaf * directions + k] + back[leaf * directions + k]; }
};

/// The coefficients of every leaf with receiver triangles (receiver[t] != 0; empty =
/// all) for unit `directions`, with options.samples points per triangle and
/// options.sides. Deterministic: each direction's sums run in receiver order, whatever
/// the thread count. Memory O(leaves × directions).
DaylightCoefficients daylight_coefficients(const Mesh& mesh, const std::vector<uint8_t>& receiver,
                                           const std::vector<Vec3>& directions, const VisibilityQuery& visibility,
                                           const FluxOptions& options);

/// Coefficients of linear functionals of the per-face direct light (the scattering's
/// response per unit direct power, scatter/scatter_response.h): for functional f with
/// weight w_f(2t + s) on face s of triangle t, and direction d_k,
///   C_fk = Σ_{triangles t} Σ_{sides s facing d_k} A_t V_tk n_s w_f(2t + s),
/// so a light of moment M along d_k gives the functional M·C_fk, the same per-face
/// direct light daylight_coefficients sums per leaf (every triangle taking part).
struct WeightedCoefficients {
  std::size_t functionals = 0, directions = 0;
  std::vector<Vec3> values;  ///< directions × functionals, direction-major
  uint64_t rays = 0;
  Vec3 at(std::size_t k, std::size_t f) const { return values[k * functionals + f]; }
};

/// `node_weights` node-major: [(2t + s) × functionals + f]. Deterministic as
/// daylight_coefficients.
WeightedCoefficients weighted_daylight_coefficients(const Mesh& mesh, const std::vector<double>& node_weights,
                                                    std::size_t functionals, const std::vector<Vec3>& directions,
                                                    const VisibilityQuery& visibility, const FluxOptions& options);

}  // namespace skyleaf
