#pragma once
/// `skyleaf compare`: one plant scored under a reference sky and under simplified
/// baseline skies (baseline_sky.h), leaf by leaf, with the statistics that say which
/// leaves a simplified sky mis-scores and by how much.
///
/// What a baseline replaces is the comparison's basis; whatever it does not replace
/// is identical on both sides, so every difference comes from the replaced part:
/// - diffuse-only (default): both skies are diffuse light alone. The reference keeps
///   only its sky lights (its sun and ground lights are dropped); the baseline carries
///   the same diffuse horizontal irradiance Σ_sky E·max(0, d·z).
/// - keep-sun: the baseline carries the same diffuse horizontal irradiance plus the
///   reference's sun and ground lights unchanged: the whole light, with only the
///   diffuse part differing.
/// - global: the baseline's lights carry the reference's diffuse and direct horizontal
///   irradiance together and the reference's ground light is kept: what a model that
///   lights leaves with the simplified sky alone, sun included, gets wrong.
#include "skyleaf/sky/baseline_sky.h"
#include "skyleaf/score/score.h"

#include <cstdint>
#include <string>
#include <vector>

namespace skyleaf {

/// What a baseline replaces (see the file comment).
enum class CompareBasis { kDiffuseOnly, kKeepSun, kGlobal };

/// "diffuse-only", "keep-sun", "global".
const char* compare_basis_name(CompareBasis basis);
/// One sentence for outputs: what both sides carry.
const char* compare_basis_description(CompareBasis basis);

struct CompareOptions {
  ScoreOptions score;                   ///< loading, receivers, sampling: as `skyleaf score`
  std::vector<BaselineSpec> baselines;  ///< at least one, no name twice
  CompareBasis basis = CompareBasis::kDiffuseOnly;
  double top_share = 0.10;        ///< "top leaves": the ⌈share·n⌉ best-lit leaves
  double rank_move_share = 0.10;  ///< a rank "moves" when it changes by more than share·n
};

/// Throws InputError for no baselines, a baseline named twice, or shares outside (0, 1].
void validate(const CompareOptions& options);

/// The statistics of one baseline against the reference, over the receiving leaves.
struct LeafComparisonStats {
  std::size_t leaves = 0;             ///< receiving leaves n
  std::size_t leaves_compared = 0;    ///< leaves with reference flux > 0 (relative difference defined)
  double reference_total_w = 0.0;     ///< Σ reference leaf flux
  double baseline_total_w = 0.0;      ///< Σ baseline leaf flux
  double total_relative_difference = 0.0;  ///< (baseline − reference) / reference totals; NaN if the reference total is 0
  /// Median, 95th percentile (rank_stats.h: percentile, type 7) and maximum of
  /// |relative difference| over the compared leaves; NaN when none is compared.
  double median_abs_relative = 0.0, p95_abs_relative = 0.0, max_abs_relative = 0.0;
  double share_over_scored = 0.0;     ///< share of compared leaves with relative difference > 0
  /// Spearman's ρ of the leaves' irradiance (flux / one-sided area) under both skies,
  /// average ranks for ties; NaN when undefined (fewer than 2 leaves, or all equal).
  double spearman = 0.0;
  double rank_move_threshold = 0.0;   ///< rank_move_share · n
  double share_rank_moved = 0.0;      ///< share of leaves with |rank change| > threshold
  std::size_t top_k = 0;              ///< top_count(n, top_share)
  double top_overlap = 0.0;           ///< |top-k by reference ∩ top-k by baseline| / k (NaN for n = 0)
};

/// (baseline − reference) / reference; NaN when the reference is not > 0 (a leaf the
/// reference leaves dark has no relative error).
double relative_difference(double reference, double baseline);

/// The statistics from per-leaf values (equal lengths): flux under each sky and the
/// one-sided leaf area (irradiance = flux / area, 0 for zero area). Pure, for tests.
LeafComparisonStats compare_leaf_values(const std::vector<double>& reference_flux_w,
                                        const std::vector<double>& baseline_flux_w,
                                        const std::vector<double>& leaf_area_m2, double top_share,
                                        double rank_move_share);

/// The reference sky's horizontal irradiances, from its lights.
struct ReferenceBudget {
  double diffuse_horizontal = 0.0;  ///< Σ over sky lights of E·max(0, d·z)
  double direct_horizontal = 0.0;   ///< the same over sun lights
  double ground_excitance = 0.0;    ///< Σ E over ground lights
  std::size_t sky_lights = 0, sun_lights = 0, ground_lights = 0;
};
ReferenceBudget reference_budget(const std::vector<Light>& lights);

/// The lights a basis keeps on both sides unchanged: none (diffuse-only), the sun and
/// ground lights (keep-sun), the ground lights (global).
std::vector<Light> kept_lights(const std::vector<Light>& reference, CompareBasis basis);
/// The lights the baseline replaces: the sky lights, plus the sun lights for global.
std::vector<Light> replaced_lights(const std::vector<Light>& reference, CompareBasis basis);

/// The baseline's whole sky under a basis: its own lights scaled to the horizontal
/// irradiance of replaced_lights, then kept_lights (ids renumbered after its own).
/// Throws InputError when the replaced lights carry no horizontal irradiance.
std::vector<Light> baseline_sky(const BaselineSpec& spec, const std::vector<Light>& reference, CompareBasis basis);

/// One baseline's result for one plant.
struct BaselineComparison {
  BaselineSpec spec;
  std::vector<Light> lights;      ///< the baseline's whole sky as traced (baseline_sky)
  double horizontal = 0.0;        ///< horizontal irradiance its own lights carry
  FluxResult flux;                ///< per triangle, the baseline's whole sky
  std::vector<LeafFlux> leaves;   ///< same rows, same order as PlantComparison::reference
  std::vector<double> relative;   ///< per leaf, relative_difference (NaN: undefined)
  std::vector<double> ranks;      ///< per leaf, average rank of irradiance, 1 = best lit
  LeafComparisonStats stats;
};

struct PlantComparison {
  std::string plant_path;
  Mesh mesh;
  MeshLoadReport report;
  std::vector<uint8_t> receiver;  ///< per triangle
  std::size_t receiver_triangles = 0;
  CompareBasis basis = CompareBasis::kDiffuseOnly;
  std::vector<Light> reference_lights;  ///< the reference side as traced (basis applied)
  ReferenceBudget budget;               ///< of the whole reference sky, before the basis
  FluxResult reference_flux;            ///< per triangle, the reference side
  std::vector<LeafFlux> reference;      ///< one row per receiving leaf
  std::vector<double> reference_ranks;  ///< per leaf, average rank of irradiance
  std::vector<BaselineComparison> baselines;
  uint64_t rays = 0;                    ///< shadow rays cast in all
  PhaseSeconds seconds;                 ///< trace: every sky together
  std::string visibility;
};

/// Compares on an already loaded mesh and visibility (tests can pass a brute-force
/// occluder). Traces the reference's sky lights, the kept lights once and each
/// baseline's own lights, and adds them per triangle (flux is linear in the lights).
/// Throws InputError as validate(options) and baseline_sky.
PlantComparison compare_mesh(Mesh mesh, std::vector<uint8_t> receiver, const std::vector<Light>& sky,
                             const VisibilityQuery& visibility, const CompareOptions& options,
                             const FluxProgress& progress = {});

/// Loads the plant, selects receivers, builds the Embree scene once and compares.
/// Throws InputError for bad input (before anything is traced).
PlantComparison compare_plant(const std::string& path, const SkySource& sky, const CompareOptions& options,
                              const FluxProgress& progress = {});

}  // namespace skyleaf
