#pragma once
/// The adaptive sky against fixed p (issue 5, "beyond a fixed p"): on one plant and the
/// skies of the accuracy study, per-leaf flux from compute_flux at each fixed p and from
/// compute_adaptive_flux on the finest p at each tolerance, each compared with the
/// finest fixed p and with the Monte Carlo reference (reference_flux.h), with the rays
/// and the wall time each needed. docs/adaptive.md is its output (written by the
/// disabled test AdaptiveStudy.DISABLED_WriteAdaptiveTable).
#include "skyleaf/study/accuracy_study.h"
#include "skyleaf/trace/adaptive_flux.h"

#include <cstdint>
#include <string>
#include <vector>

namespace skyleaf {

/// The sky of a study at p lights: spec.conditions with spec.discretize, lights = p.
Sky make_accuracy_sky(const AccuracySky& spec, int p);

struct AdaptiveStudyOptions {
  std::vector<AccuracySky> skies;                   ///< empty: default_accuracy_skies()
  std::vector<int> lights{16, 64, 256, 1024, 4096};  ///< fixed p; the last is the adaptive sky's p
  std::vector<double> tolerances{0.003, 0.01, 0.03, 0.1};
  RefineOptions refine;                              ///< tolerance overridden by the list
  int samples = 1;                                   ///< m for every pass
  ReferenceOptions reference = study_reference_options();
  bool with_reference = true;
  /// > 0: only this many receiving leaves, drawn without replacement by a hash of
  /// (seed, leaf index), receive (all triangles still cast shadows), to bound the
  /// reference's cost on big plants.
  std::size_t max_leaves = 0;
  uint64_t leaf_seed = 1;
  double exclude_below = 1e-3;  ///< as AccuracyStudyOptions::exclude_below
};

struct AdaptiveRow {
  int lights = 0;          ///< the sky's p
  double tolerance = -1;   ///< < 0: fixed p (compute_flux)
  uint64_t rays = 0;
  double trace_seconds = 0.0;
  LeafErrorStats vs_finest;     ///< against the fixed pass at the finest p
  LeafErrorStats vs_reference;  ///< against the Monte Carlo reference (if computed)
};

struct AdaptiveSkyResult {
  AccuracySky sky;
  bool has_reference = false;
  uint64_t reference_rays = 0;
  double reference_seconds = 0.0, reference_max_relative_se = 0.0;
  bool reference_converged = true;
  std::vector<AdaptiveRow> rows;  ///< fixed p in order, then the adaptive tolerances
};

struct AdaptiveStudy {
  std::string plant_path, label;
  std::size_t triangles = 0, receiver_triangles = 0, leaves = 0, leaves_in_file = 0;
  int samples = 1;
  RefineOptions refine;
  std::vector<AdaptiveSkyResult> skies;
};

/// The subset of receivers: leaves whose receiver[] is set, at most max_leaves of them
/// (all if 0), chosen by the smallest hash(seed, leaf). Returns per-triangle flags.
std::vector<uint8_t> sample_receiving_leaves(const Mesh& mesh, const std::vector<uint8_t>& receiver,
                                             std::size_t max_leaves, uint64_t seed);

/// Runs the study on one plant (loaded with score.load, receivers from score.receivers).
/// Throws InputError for bad input.
AdaptiveStudy run_adaptive_study(const std::string& plant_path, const std::string& label, const ScoreOptions& score,
                                 const AdaptiveStudyOptions& options = {});

/// The study as Markdown: a heading per plant and sky, one row per pass.
std::string format_adaptive_table(const AdaptiveStudy& study);

}  // namespace skyleaf
