#pragma once
/// The error model behind `skyleaf score --tolerance` (docs/speed_accuracy.md, "Error
/// model"): the per-leaf relative error of the discretization as a function of the
/// sky lights p, the sample points m and the time steps n, fitted to the studies of
/// scripts/speed_accuracy.sh (three plants, a clear day and an overcast sky), and its
/// inverse: the cheapest (p, m, n) whose estimated error meets a tolerance.
///
/// Form, for q the median or the 95th percentile over leaves:
///   e_q(p, m, n) = f_d · a_q · (p / 16)^(−α_q)      (diffuse sky: faces)
///                + f_s · b_q · (n / 100)^(−β_q)     (sun path, a span only)
///                + g_q · (m · T / 100)^(−γ_q)       (sample points per leaf)
/// with f_d the diffuse share of the global horizontal irradiance, f_s = 1 − f_d, and
/// T the plant's mean receiver triangles per receiving leaf: m·T is the number of
/// points at which a leaf's shadows are sampled, which decides the last term (a wheat
/// leaf of 20 triangles needs m = 16 where a maize leaf of 1 190 needs m = 1).
/// The coefficients are the upper envelope of the measured errors, so the estimate is
/// conservative on the plants it was fitted to; a plant much coarser (large triangles
/// against the shadows that cross them) can exceed it, which the docs say.
///
/// The error is the discretization's alone: the single upward ground light (model.md
/// §6) costs more than that on leaves lit from below (docs/score_accuracy.md) and is
/// not part of the estimate.
#include "skyleaf/mesh/mesh.h"
#include "skyleaf/sky/sky.h"

#include <cstdint>
#include <string>
#include <vector>

namespace skyleaf {

struct ErrorModelTerm {
  double amplitude = 0.0;  ///< a or b: the error at p = 16 (or n = 100)
  double exponent = 0.0;   ///< α or β
};

struct ErrorModel {
  ErrorModelTerm diffuse_median, diffuse_p95;  ///< in p (amplitude at p = 16)
  ErrorModelTerm sun_median, sun_p95;          ///< in n (amplitude at n = 100)
  ErrorModelTerm samples_median, samples_p95;  ///< in m·T (amplitude at m·T = 100)
};

/// The fitted model (coefficients and where they come from: docs/speed_accuracy.md).
const ErrorModel& fitted_error_model();

struct ErrorEstimate {
  double median = 0.0, p95 = 0.0;  ///< fractions (0.01 = 1 %)
};

/// What the estimate needs to know about the sky.
struct SkyShare {
  double diffuse_fraction = 1.0;  ///< f_d in [0, 1]
  bool span = false;              ///< n matters (a span with a sun)
  double lit_fraction = 1.0;      ///< share of the span's steps with the sun up: sun lights ≈ lit · n
  double triangles_per_leaf = 1000.0;  ///< T: mean receiver triangles per receiving leaf (> 0)
  /// T_L of each receiving leaf: with it, choose_discretization may pick adaptive
  /// penumbra sampling with a per-leaf budget (choose_penumbra); empty: it does not.
  std::vector<double> leaf_triangles;
  int penumbra_cap = 256;  ///< the largest M choose_penumbra may pick (--penumbra MAX)
};

/// What is known to break the model's promise (docs/speed_accuracy.md, "The error model
/// on plants it was not fitted on"): it was fitted on day-long spans, and at one instant
/// with a sun the measured p95 exceeded the target on three plants of five; its sampling
/// term assumes open leaf surfaces, and leaves modelled as closed thin shells missed it
/// two- to fivefold (shells as LeafFlux::closed_shell, among the receiving leaves).
std::vector<std::string> tolerance_caveats(const SkyShare& share, const Mesh& mesh, const std::vector<uint8_t>& receiver);

/// T of a plant: receiver triangles / receiving leaves (1 if there are none).
double triangles_per_leaf(const Mesh& mesh, const std::vector<uint8_t>& receiver);

/// T_L of every receiving leaf (receiver triangles of the leaf), in leaf order.
std::vector<double> leaf_triangle_counts(const Mesh& mesh, const std::vector<uint8_t>& receiver);

/// e_q(p, m, n); n is ignored unless share.span.
ErrorEstimate estimate_error(const ErrorModel& model, const SkyShare& share, int lights, int samples, int steps);

/// A choice of (p, m, n) for a tolerance.
struct DiscretizationChoice {
  double tolerance = 0.0;  ///< the p95 per-leaf error asked for (fraction)
  int lights = 0, samples = 0, steps = 0;  ///< steps 0: not a span
  ErrorEstimate estimate;
  double rays_per_triangle = 0.0;  ///< m · (p + sun lights + 1): the cost model
  SkyShare share;
  bool met = true;  ///< false: even the finest choice misses the tolerance (it is used anyway)
  /// > 0: adaptive penumbra sampling (penumbra_flux.h) up to this many points on the
  /// leaves that need it; `samples` is then 1.
  int penumbra_max = 0;
  /// With penumbra_max: a leaf of at least this many receiver triangles traces centroids
  /// only (its m = 1 sampling term already meets the budget); +inf: no leaf does.
  double centroid_from_triangles = 0.0;
  /// Where the fitted model is known not to keep its promise for this run
  /// (tolerance_caveats); each a sentence for the user; empty: none known.
  std::vector<std::string> caveats;
};

/// The cheapest (p ∈ 16…65536 powers of 4, m ∈ the squares 1…256, n ∈ a ladder from
/// 10 to 3000 for a span) whose estimated p95 is ≤ tolerance, by rays per receiver
/// triangle (the sky's own time is paid once per sky and left out). Throws
/// InputError for a tolerance outside (0, 1].
DiscretizationChoice choose_discretization(const ErrorModel& model, const SkyShare& share, double tolerance);

/// Assumed share of a plant's (triangle, light) pairs whose 4 start points disagree when
/// costing adaptive penumbra sampling (measured 0.2 % on the random-leaf canopy and 12 %
/// on the wheat at p = 64: docs/penumbra.md); it only ranks choices, the rays cast are counted.
constexpr double kAssumedPenumbraShare = 0.15;

/// Sky thinning of a leaf (FluxOptions::sky_thinning_log4): the largest v with at least
/// kThinTrianglesPerFace of the leaf's triangles tracing each face and each triangle
/// tracing at least kThinFacesPerTriangle faces of the p-light sky (docs/penumbra.md).
constexpr double kThinTrianglesPerFace = 64.0;
constexpr double kThinFacesPerTriangle = 4.0;
int sky_thinning_log4(double leaf_triangles, int lights);

/// The per-leaf budget of adaptive penumbra sampling for a choice whose sky terms (p =
/// choice.lights, and n) leave `sample_budget` (fraction) for the sampling term: a leaf
/// of T_L triangles traces centroids if its m = 1 term g·(T_L/100)^−γ is within the
/// budget; the other leaves sample penumbrae adaptively with the smallest M ∈ {16, 64,
/// 256} (≤ cap) whose m = M term meets it for all of them (an adaptive pass is taken to
/// be as accurate as the fixed m = M one, and sky thinning as costing no per-leaf
/// accuracy: docs/penumbra.md measures both). Fills penumbra_max, centroid_from_triangles,
/// the sampling part of the estimate (the worst leaf's term) and rays_per_triangle
/// (per pair 1 for centroids, 4 + share·M otherwise, over each leaf's thinned sky plus
/// `sun_lights` and the ground light). Returns false if even M = cap misses the budget.
bool choose_penumbra(const ErrorModel& model, const std::vector<double>& leaf_triangles, double sample_budget,
                     double sun_lights, DiscretizationChoice& choice, int cap = 256);

/// Per mesh triangle, 1 where the choice traces centroids only (FluxOptions::penumbra_centroid).
std::vector<uint8_t> penumbra_centroid_triangles(const Mesh& mesh, const std::vector<uint8_t>& receiver,
                                                 const DiscretizationChoice& choice);

/// Per mesh triangle, the leaf's sky thinning v at the choice's p (FluxOptions::sky_thinning_log4).
std::vector<uint8_t> sky_thinning_triangles(const Mesh& mesh, const std::vector<uint8_t>& receiver,
                                            const DiscretizationChoice& choice);

/// The sky's shares, from a coarse sky (p = 4) of `conditions`: cheap, and p does not
/// change f_d. triangles_per_leaf is left at its default for the caller to set.
SkyShare sky_share(const SkyConditions& conditions, const DiscretizeOptions& options);

}  // namespace skyleaf
