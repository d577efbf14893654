#pragma once
/// The speed/accuracy trade of one plant under one sky (issue #5, model.md §9): the
/// plant scored at every (p lights, m sample points) of a grid and, for a span, at
/// several time steps n, plus the uniform baseline skies of older models, each point
/// with its per-leaf error against the Monte Carlo reference and its cost (rays and
/// wall seconds). What `skyleaf study` runs; tradeoff_output.h writes it.
///
/// The reference is independent of every point: it evaluates the time-averaged sky
/// radiance directly (no faces), traces the sun path of `reference_steps` instants
/// (merged at the sky's sun-merge angle, 0.25° by default, below which no shadow
/// changes) and uses the Sky's single upward ground light, as every point does, so
/// the errors measure the discretization (p, m, n) and nothing else. For speed it
/// evaluates the diffuse radiance averaged over `reference_diffuse_steps` instants:
/// the time-averaging error of the diffuse sky is ~1e-5 at n = 100
/// (docs/sky_accuracy.md), far below the reference's own standard error.
#include "skyleaf/study/accuracy_study.h"
#include "skyleaf/score/score.h"
#include "skyleaf/sky/sky.h"

#include <cstdint>
#include <string>
#include <vector>

namespace skyleaf {

struct TradeoffOptions {
  SkyConditions conditions;      ///< the sky; for a span, conditions.steps is the n of the (p, m) grid
  DiscretizeOptions discretize;  ///< `lights` is overridden by the grid
  std::string sky_label;         ///< e.g. "clear summer day"
  std::string sky_description;   ///< the conditions in words, e.g. the command-line flags
  std::vector<int> lights{16, 64, 256, 1024, 4096, 16384};  ///< p of the grid
  std::vector<int> samples{1, 4, 16};                        ///< m of the grid
  /// Grid points with p·m above this are left out (and listed as skipped): they cost
  /// more rays per triangle than the finest p at m = 1 and never win on this axis.
  uint64_t max_rays_per_triangle = 16384;
  /// n of the time-step sweep (a span only), at m = 1 and each p of `step_lights`.
  std::vector<int> steps{10, 30, 100, 300, 1000};
  std::vector<int> step_lights{256};
  /// Baseline skies (baseline_sky.h) as points: each replaces the sky's diffuse lights
  /// with the same diffuse horizontal irradiance and keeps the sun and ground lights
  /// (the keep-sun basis of compare.h), scored at m = the first of `samples`.
  std::vector<std::string> baselines{"uniform:9", "uniform:32"};
  /// M of adaptive penumbra points (penumbra_flux.h, every receiver adaptive, each leaf's
  /// sky thinning of error_model.h at that p), at each p of the grid and the grid's n;
  /// empty: none.
  std::vector<int> penumbra;
  /// p95 tolerances (fractions) whose `skyleaf score --tolerance` choices are scored as
  /// points: today's (fixed m) and, with `tolerance_penumbra` > 0, the one with
  /// `--penumbra tolerance_penumbra` (adaptive penumbrae, per-leaf budget).
  std::vector<double> tolerances;
  int tolerance_penumbra = 256;
  ReferenceOptions reference = study_reference_options();
  int reference_steps = 3000;          ///< sun path of the reference (span only)
  int reference_diffuse_steps = 300;   ///< instants the reference's diffuse radiance averages
  double exclude_below = 1e-3;         ///< as AccuracyStudyOptions::exclude_below
  /// > 0: score only this many receiving leaves, drawn without replacement with
  /// `leaf_seed` (every other triangle still casts shadows), to keep the reference
  /// affordable on plants with thousands of leaves.
  std::size_t leaf_sample = 0;
  uint64_t leaf_seed = 1;
};

/// Throws InputError naming the first bad field.
void validate(const TradeoffOptions& options);

/// One point of the trade.
struct TradeoffPoint {
  std::string family;  ///< "sky" (the discretized sky), "baseline", "penumbra" (m: M) or "tolerance"
  std::string label;   ///< "p=256 m=1 n=100", or the baseline's label
  int lights = 0;      ///< p (sky faces), or the baseline's N
  int samples = 0;     ///< m
  int steps = 0;       ///< n (0 for an instant or a fixed sun)
  std::size_t traced_lights = 0;  ///< lights traced: sky faces that carry light + sun + ground
  LeafErrorStats error;
  uint64_t rays = 0;
  uint64_t pairs_refined = 0;  ///< penumbra points: (triangle side, light) pairs refined to M
  double sky_seconds = 0.0;    ///< make_sky wall time
  double trace_seconds = 0.0;  ///< compute_flux wall time
  bool pareto_median = false;  ///< on the front of (seconds, median error)
  bool pareto_p95 = false;     ///< on the front of (seconds, p95 error)
  double seconds() const { return sky_seconds + trace_seconds; }
};

struct TradeoffStudy {
  std::string plant_path, sky_label, sky_description;
  std::size_t triangles = 0, receiver_triangles = 0, leaves = 0, leaves_in_plant = 0;
  bool leaf_subset = false;      ///< leaves is a random subset of leaves_in_plant
  bool span = false;             ///< the sky is a span: the n sweep ran
  int base_steps = 0;            ///< n of the grid (0 without a span)
  double global_horizontal_w_m2 = 0.0, diffuse_horizontal_w_m2 = 0.0;  ///< of the reference sky
  double diffuse_fraction = 0.0;  ///< diffuse / global horizontal (1 with no sun)
  ReferenceResult reference;     ///< triangles dropped; leaves kept
  double reference_seconds = 0.0;
  std::vector<TradeoffPoint> points;    ///< grid (lights-major), then the n sweep, then baselines
  std::vector<std::string> skipped;     ///< grid points left out by max_rays_per_triangle
  std::string visibility;
};

/// Marks the Pareto fronts: a point is on a front when no other point is at most as
/// slow and at most as wrong with one of the two strictly better.
void mark_pareto(std::vector<TradeoffPoint>& points);

/// Receiver flags restricted to `count` receiving leaves drawn without replacement
/// (deterministic in `seed`, independent of the platform's <random>); all of them
/// when count is 0 or at least the number of receiving leaves.
std::vector<uint8_t> sample_receiver_leaves(const Mesh& mesh, const std::vector<uint8_t>& receiver, std::size_t count,
                                            uint64_t seed);

/// Runs the study on one plant (loading, receivers and flux options from `score`,
/// except the sample count). Throws InputError for bad input.
TradeoffStudy run_tradeoff_study(const std::string& plant_path, const ScoreOptions& score,
                                 const TradeoffOptions& options);

}  // namespace skyleaf
