#pragma once
/// A plant over a run of weather steps (docs/weather.md): every step's sky on one fixed
/// basis (weather_sky.h), the geometry traced once against the basis and the ground
/// (daylight_coefficients.h) and once against each step's sun, and each leaf's flux at
/// every step as a product of the two, streamed out in chunks of steps so that memory
/// stays O(leaves × p + (leaves + p) × chunk) however long the run (plus a few numbers
/// per step for the summary).
#include "skyleaf/score/scatter_weather.h"
#include "skyleaf/score/score.h"
#include "skyleaf/trace/sensor_light.h"
#include "skyleaf/weather/light_quantity.h"
#include "skyleaf/weather/weather_sky.h"

#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace skyleaf {

/// The default merge angle of a weather run's suns (docs/weather.md: what it costs on
/// the bundled maize over the Chicago year against tracing every sun).
inline constexpr double kWeatherSunMergeDeg = 1.5;

struct WeatherScoreOptions {
  WeatherSkyOptions sky;
  FluxOptions flux;
  std::size_t chunk_steps = 256;  ///< steps whose suns are traced together
  LightQuantity quantity = LightQuantity::kShortwave;  ///< what the time series and totals report
  /// Suns within this angle of an earlier step's traced sun are traced along that one
  /// (sun_clusters.h), degrees in [0, 10]; 0 traces every step's own sun.
  double sun_merge_deg = kWeatherSunMergeDeg;
  /// Virtual sensor points scored along with the leaves (weather_sensors.h), through
  /// the same sky faces, ground and sun clusters; they leave the leaves' numbers alone.
  std::vector<SensorPoint> sensor_points;
  /// Set (--optics): leaves reflect and transmit; the scattered part of every step comes
  /// from its own coefficients (scatter_weather.h). The direct columns stay as without.
  std::optional<ScatterSettings> scatter;
};

/// Per-leaf flux of a chunk of steps, W: index [s × leaves + l] for step s of the chunk
/// and receiving leaf l (in the order of WeatherScore::leaves).
struct WeatherChunk {
  std::size_t first = 0, count = 0;  ///< positions in the run's step list
  std::vector<double> sun_w, sky_w, ground_w;  ///< shortwave
  std::vector<ParFactors> par;                 ///< per step of the chunk: its PAR per W of each part
  /// Per step of the chunk and sensor point, [s × points + i]: irradiances on its plane,
  /// W m-2 shortwave (empty without sensors).
  std::vector<SensorLight> sensors;
  std::vector<double> seconds;  ///< per step of the chunk: its length
  /// With --optics, per step of the chunk [s × width + f]: every band's functionals,
  /// W (WeatherScatterModel::width, ResponseColumns: per leaf scattered and absorbed,
  /// then the scene's incident, absorbed by other organs and the ground, escaped, in
  /// flight). Empty without.
  std::vector<double> scatter_w;
  /// With --optics and error groups, per step [s × group_width + f]: each band's groups'
  /// scattered values per leaf (WeatherScatterModel::group_width), W. Empty without.
  std::vector<double> scatter_group_w;
};
using WeatherChunkSink = std::function<void(const WeatherChunk&)>;

struct WeatherScore {
  std::vector<LeafFlux> leaves;   ///< receiving leaves: names, ids, areas (their flux fields unused)
  std::vector<int64_t> leaf_ids;  ///< the id each is reported under (leaf_output_id)
  std::vector<std::size_t> steps;  ///< indices into the weather's steps, in time order
  std::vector<double> energy_sun_j, energy_sky_j, energy_ground_j;  ///< per leaf over the run, shortwave
  std::vector<double> par_sun_j, par_sky_j, par_ground_j;           ///< the same in PAR
  std::vector<StepSky> skies;       ///< per step, with its face moments dropped after use
  double worst_horizontal_error = 0.0;  ///< |Σ M·z − DHI| / DHI before scaling, worst step
  std::size_t worst_step = 0;           ///< a position in `steps`
  std::size_t sun_directions = 0;  ///< suns traced: the clusters of the lit steps' suns
  int sun_grid_faces = 0;              ///< the sun grid (SunClusters::grid_faces), 0: every sun its own
  double sun_cell_radius_deg = 0.0;
  uint64_t rays = 0;
  double sky_seconds = 0.0, coefficient_seconds = 0.0, sun_seconds = 0.0;
  /// Set for a scene (scene_score.h): the mesh and instance of every leaf, so that the
  /// tables say which copy each row is.
  std::shared_ptr<const SceneLayout> layout;
  /// Set for a periodic tile: the tile, and the segments its rays cast (one per column
  /// crossed; `rays` without the wraps).
  std::optional<PeriodicTile> periodic_tile;
  uint64_t periodic_segments = 0;
  /// Sensors (WeatherScoreOptions::sensor_points), per point over the run: shortwave
  /// J m-2 in each SensorLight field, and PAR J m-2 of sun, sky and ground.
  std::vector<SensorLight> sensor_energy_j_m2, sensor_par_j_m2;
  double sun_excitance_j_m2 = 0.0;  ///< Σ E_sun dt over the run: the sun gap fraction's denominator
  uint64_t sensor_rays = 0;         ///< not in `rays`
  double sensor_seconds = 0.0;
  /// Set with --optics: the bands' responses and the functionals over the run.
  std::optional<WeatherScatterRun> scatter;
};

/// Scores `plant` (its scene built) with `receiver` over `steps` of `weather`, handing
/// each chunk of per-step leaf fluxes to `sink` in step order. Sky-face fluxes are
/// held at ≥ 0 per leaf (the moment of a face can lean a hair behind a side that faces
/// its fixed direction). A step's sun flux is E_sun · max(0, C·s) with C the
/// coefficient of its sun's cluster and s its own sun: an unshaded plane gets E_sun
/// A max(0, n·s) exactly, and only shadows move, by at most the merge angle.
WeatherScore score_weather(const PreparedPlant& plant, const std::vector<uint8_t>& receiver,
                           const WeatherSeries& weather, const std::vector<std::size_t>& steps,
                           const WeatherScoreOptions& options, const WeatherChunkSink& sink);

/// Adds a chunk's scattering functionals to the run's sums (step order) and its steps'
/// balance errors to the worst.
void add_chunk_scatter_energies(WeatherScatterRun& run, const WeatherChunk& chunk);

/// Adds a chunk's sensor irradiances to the run's per-point energies.
void add_chunk_sensor_energies(WeatherScore& score, const WeatherChunk& chunk);

/// Sizes the run's per-leaf energies (shortwave and PAR) to `leaves` zeros.
void clear_energies(WeatherScore& score, std::size_t leaves);

/// Adds a chunk's steps to the run's per-leaf energies (shortwave and PAR), in step and
/// leaf order, `seconds[s]` the length of the chunk's step s: how a run and a merge of
/// its parts sum, so that the two agree to the last bit.
void add_chunk_energies(WeatherScore& score, const WeatherChunk& chunk, const std::vector<double>& seconds);

/// The receiving leaves (leaves with a receiver triangle) in leaf order, as the leaf
/// table lists them: names, ids and areas; their flux fields are 0.
std::vector<LeafFlux> receiving_leaves(const Mesh& mesh, const std::vector<uint8_t>& receiver);

/// The positions of the steps of `weather` whose interval overlaps [from, to) (both
/// optional: the whole file). InputError naming the window when none does.
std::vector<std::size_t> weather_window(const WeatherSeries& weather, const std::optional<UtcTime>& from,
                                        const std::optional<UtcTime>& to);

}  // namespace skyleaf
