#pragma once
/// `--optics` over weather (docs/scattering.md, "Over a season"): the scattered part as
/// its own coefficients. Per band, the scattering's response per unit direct light on
/// each face (scatter_response.h) is run once; tracing every triangle's faces against
/// the weather basis's directions (and each traced sun) weighted by that response
/// (weighted_daylight_coefficients) gives per functional and direction a vector S_fk,
/// so a step's functional is Σ_k M_k·S_fk + the ground's + the sun's, exactly what the
/// transport of that step's direct light gives after the same bounces. No bounce and no
/// ray per step.
#include "skyleaf/scatter/optics_resolve.h"
#include "skyleaf/scatter/scatter_response.h"
#include "skyleaf/score/scatter_score.h"
#include "skyleaf/score/score.h"
#include "skyleaf/trace/daylight_coefficients.h"
#include "skyleaf/weather/weather_sky.h"

#include <cstdint>
#include <string>
#include <vector>

namespace skyleaf {

/// What stays fixed over the run.
struct WeatherScatterModel {
  ScatterSettings settings;
  ResolvedOptics resolved;
  std::vector<double> shares;         ///< per band
  std::vector<int> bounces;           ///< per band: of its response
  std::vector<uint8_t> converged;     ///< per band
  ResponseColumns columns;            ///< one band's functionals; band b's are at b × columns.count()
  /// The statistical error's ray groups (ScatterResponse::groups, the same for every
  /// band; 0: no estimate). Their columns follow the functionals: band b's group g's
  /// leaf i at width() + (b × groups + g) × leaves + i.
  std::size_t groups = 0;
  std::vector<double> weights;        ///< node-major, traced_width() columns: every band's, then the groups'
  std::size_t sky_faces = 0;          ///< p: the first directions are the sky's, then the ground's
  WeightedCoefficients sky;           ///< sky faces, then ground directions
  std::vector<double> unit_ground;    ///< per column: a ground whose downward plane gets 1 W m-2
  std::vector<Vec3> suns;             ///< traced suns × columns
  std::size_t sun_count = 0;
  std::size_t instanced_copies = 0;   ///< the scene's copies not in the mesh: they absorb
  uint64_t scatter_rays = 0, coefficient_rays = 0;
  double trace_seconds = 0.0, response_seconds = 0.0, coefficient_seconds = 0.0;
  std::size_t width() const { return shares.size() * columns.count(); }
  std::size_t group_width() const { return shares.size() * groups * columns.leaves; }
  std::size_t traced_width() const { return width() + group_width(); }
};

/// Resolves the optics on the plant (a scene's layout included), traces the scatter rays
/// through its scene, runs every band's response for the reported `leaves` (mesh leaf
/// indices) and traces the coefficients of `directions` (p sky faces, then the ground's
/// directions, whose unit moments are `ground_moments`). InputError as resolve_optics
/// and scatter_response.
WeatherScatterModel weather_scatter_model(const PreparedPlant& plant, const std::vector<std::size_t>& leaves,
                                          const std::vector<Vec3>& directions, std::size_t sky_faces,
                                          const std::vector<Vec3>& ground_moments, const FluxOptions& flux,
                                          const ScatterSettings& settings);

/// Traces the coefficients of newly traced suns (appended in order).
void add_weather_scatter_suns(WeatherScatterModel& model, const PreparedPlant& plant, const std::vector<Vec3>& suns,
                              const FluxOptions& flux);

/// One step's functionals, W, every band side by side (width()), then its groups'
/// scattered values (group_width()): the step's sky moments, its ground and, with `sun`
/// (an index of a traced sun; SIZE_MAX: none), its beam along its own direction, each
/// band's share of them. A leaf's values are held at ≥ 0 (a face's moment can lean a
/// hair behind a side that faces its direction, as in the direct pass); the scene's
/// energy terms are not, so they balance exactly.
std::vector<double> weather_scatter_step(const WeatherScatterModel& model, const StepSky& sky, std::size_t sun);

/// Per band and leaf [b × leaves + i], the standard error of the scattered value (W, or
/// J for sums) whose groups' values are `group_values` (group_width(), as
/// weather_scatter_step's tail or their sums over steps): the groups' spread / √G, as
/// the forward transport's. Zeros without groups.
std::vector<double> weather_scatter_errors(const WeatherScatterModel& model, const double* group_values);
/// The same for `bands` bands of `groups` groups (< 2: zeros) of `leaves` leaves.
std::vector<double> weather_scatter_errors(std::size_t bands, std::size_t groups, std::size_t leaves,
                                           const double* group_values);

/// |incident − (absorbed by the leaves, other organs, the ground + escaped + in flight)|
/// / incident of band b in `values` (a step's or the run's sums); 0 without light.
double weather_scatter_balance_error(const WeatherScatterModel& model, const std::vector<double>& values, std::size_t band);

/// Over a weather run: the model's per-band facts and the functionals summed over time.
struct WeatherScatterRun {
  WeatherScatterModel model;         ///< its weights and coefficients released after the run
  std::vector<double> energy_j;      ///< per column of width(): Σ value × step length
  std::vector<double> group_energy_j;  ///< per group column (group_width()): the same sums
  std::vector<double> worst_step_balance_error;  ///< per band, over the steps
};

}  // namespace skyleaf
