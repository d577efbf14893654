#pragma once
/// The speed/accuracy study of model.md §9: a plant scored with the discretized sky at
/// every (p lights, m sample points) of a grid, each per-leaf flux compared with the
/// Monte Carlo reference (reference_flux.h). docs/score_accuracy.md is its output
/// (written by the disabled test AccuracyStudy.DISABLED_WriteScoreAccuracyTable).
#include "skyleaf/score/leaf_table.h"
#include "skyleaf/study/reference_flux.h"
#include "skyleaf/score/score.h"
#include "skyleaf/sky/sky.h"
#include "skyleaf/trace/visibility.h"

#include <cstdint>
#include <string>
#include <vector>

namespace skyleaf {

/// One sky of the study.
struct AccuracySky {
  std::string label;             ///< a row heading, e.g. "clear summer"
  std::string description;       ///< conditions in words, as the command line would give them
  SkyConditions conditions;
  DiscretizeOptions discretize;  ///< `lights` is overridden by the grid
};

/// The two skies of docs/score_accuracy.md, at 51.97° N 5.67° E: "clear" (CIE 12, the
/// Bird clear-sky sun, absolute, the instant 2026-06-21T10:00Z) and "overcast" (CIE 1,
/// DHI 150 W m⁻², DNI 0, a fixed sun at zenith 50°, azimuth 180°: no sun light).
std::vector<AccuracySky> default_accuracy_skies();

/// The reference settings the study uses by default: the Sky's single upward ground
/// light (so the table measures the sky and sample-point error alone), 256 samples per
/// triangle side, doubled until every leaf's relative standard error is < 0.05 %.
ReferenceOptions study_reference_options();

struct AccuracyStudyOptions {
  std::vector<AccuracySky> skies;  ///< empty: default_accuracy_skies()
  std::vector<int> lights{16, 64, 256, 1024, 4096};  ///< p, each a valid light count
  std::vector<int> samples{1, 4, 16};                ///< m, each a valid sample count
  ReferenceOptions reference = study_reference_options();
  /// Leaves whose reference flux is below this fraction of the median leaf's are left
  /// out of the relative errors (and counted): their relative error means nothing.
  double exclude_below = 1e-3;
  /// Also compare the finest (p, m) with a reference that has the isotropic ground,
  /// to show what the single ground light itself costs.
  bool isotropic_ground_row = true;
};

/// compute_reference_flux on Embree's single-ray path (each sample has its own
/// direction), timed: `seconds` gets the wall time, `most` the largest samples per
/// triangle side; the per-triangle rows are dropped to save memory (leaves kept).
ReferenceResult timed_reference(const Mesh& mesh, const std::vector<uint8_t>& receiver, const Sky& sky,
                                EmbreeScene& scene, const ReferenceOptions& options, double& seconds, int& most);

/// Per-leaf relative errors |Φ − Φ_ref| / Φ_ref of one scoring against a reference.
struct LeafErrorStats {
  std::size_t compared = 0;  ///< leaves in the statistics
  std::size_t excluded = 0;  ///< leaves below exclude_below × the median reference flux
  double median = 0.0, p95 = 0.0, max = 0.0;  ///< quantiles: linear between order statistics
  double total = 0.0;  ///< (ΣΦ − ΣΦ_ref) / ΣΦ_ref over all leaves, signed
};

/// Errors of `scored` (leaf_fluxes rows) against `reference` (the same leaves, same
/// order). Throws std::logic_error if the leaves do not match.
LeafErrorStats leaf_error_stats(const std::vector<LeafFlux>& scored, const std::vector<LeafReference>& reference,
                                double exclude_below);

struct AccuracyRow {
  int lights = 0, samples = 0;
  LeafErrorStats error;
  uint64_t rays = 0;
  double trace_seconds = 0.0;  ///< compute_flux wall time (excludes making the sky)
  double sky_seconds = 0.0;    ///< make_sky wall time for this p
};

struct AccuracySkyResult {
  AccuracySky sky;
  double global_horizontal_w_m2 = 0.0;  ///< E_h of the sky (relative units in relative mode)
  double diffuse_horizontal_w_m2 = 0.0;
  ReferenceResult reference;  ///< triangles dropped to save memory; leaves kept
  double reference_seconds = 0.0;
  int reference_max_samples = 0;  ///< largest samples per side any triangle got
  std::vector<AccuracyRow> rows;  ///< lights-major, in the order of the options
  /// The finest row against the isotropic-ground reference (if asked for).
  bool has_isotropic_row = false;
  LeafErrorStats isotropic_error;
  ReferenceResult isotropic_reference;
};

struct AccuracyStudy {
  std::string plant_path;
  std::size_t triangles = 0, receiver_triangles = 0, leaves = 0;
  std::string visibility;  ///< back end of the scoring
  double exclude_below = 0.0;  ///< AccuracyStudyOptions::exclude_below used
  std::vector<AccuracySkyResult> skies;
};

/// Runs the study on one plant (loaded with score.load, receivers from score.receivers,
/// flux options from score.flux except the sample count). Throws InputError for bad
/// input, like score_plant.
AccuracyStudy run_accuracy_study(const std::string& plant_path, const ScoreOptions& score,
                                 const AccuracyStudyOptions& options = {});

/// The study as Markdown: per sky, the reference's rays and largest per-leaf relative
/// standard error, then one table row per (p, m).
std::string format_accuracy_table(const AccuracyStudy& study);

/// A generated reading of the table, per sky: for each m the smallest p whose median
/// error is ≤ `median_target` and the smallest whose p95 is ≤ `p95_target`, and the
/// cheapest (fewest rays) row meeting both, as Markdown bullet points.
std::string accuracy_reading(const AccuracyStudy& study, double median_target = 0.01, double p95_target = 0.05);

/// run_accuracy_study + format_accuracy_table.
std::string score_accuracy_table(const std::string& plant_path, const ScoreOptions& score,
                                 const AccuracyStudyOptions& options = {});

}  // namespace skyleaf
