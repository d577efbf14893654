#pragma once
/// The files of a plant scored over weather (docs/weather.md), each written atomically:
///   OUT/<stem>.timeseries.nc   NetCDF-4, dimensions time × leaf: flux_sun_w, flux_sky_w,
///                              flux_ground_w and irradiance_w_m2 per leaf and step, with a
///                              CF time coordinate (the middle of each step) and its bounds,
///                              GHI, DNI, DHI, the sun's place and the PAR factors per step;
///                              xarray reads it.
///   OUT/<stem>.weather.csv     per leaf, the energies over the run (MJ) and the mean irradiance
///   OUT/<stem>.daily.csv       per local day and leaf: energy, PAR and DLI (weather_periods.h),
///                              and monthly.csv or yearly.csv with --every
///   OUT/<stem>.weather.json    inputs, steps by how the sun was placed, the worst step's
///                              horizontal error, rays, seconds
#include "skyleaf/core/netcdf_file.h"
#include "skyleaf/score/scatter_weather_output.h"
#include "skyleaf/score/weather_score.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace skyleaf {

/// Streams the chunks of a run into OUT/<stem>.timeseries.nc (a resource: the open file).
class WeatherSeriesWriter {
 public:
  /// `leaves` and `leaf_ids` as score_weather will report them (receiving_leaves). For a
  /// scene (`layout` set) the file also holds each leaf's mesh (an index into the
  /// `mesh_names` attribute) and instance.
  WeatherSeriesWriter(const std::string& path, const WeatherSeries& weather, const std::vector<std::size_t>& steps,
                      const std::vector<LeafFlux>& leaves, const std::vector<int64_t>& leaf_ids,
                      const WeatherScoreOptions& options, const SceneLayout* layout = nullptr);
  void write(const WeatherChunk& chunk);
  /// Writes the per-step sun places (known once the run is done) and renames the file
  /// into place.
  void commit(const WeatherScore& score);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::unique_ptr<NetcdfFile> file_;
  std::vector<double> leaf_area_m2_;
  LightQuantity quantity_;
  int sun_, sky_, ground_, irradiance_, zenith_, azimuth_, state_, par_sun_, par_sky_, par_ground_;
  std::optional<ScatterSeriesVariables> scatter_;  ///< with --optics
};

/// Per step of `steps` (indices into weather.steps): the instant its sun stands for,
/// its [start, end) bounds (2 per step), and its mean GHI, DNI, DHI (W m-2); the time
/// axis of the NetCDF file and of skyleaf.score_weather().
struct WeatherStepColumns {
  std::vector<double> time_s, bounds_s, ghi_w_m2, dni_w_m2, dhi_w_m2;
};
WeatherStepColumns weather_step_columns(const WeatherSeries& weather, const std::vector<std::size_t>& steps);

/// OUT/<stem>.weather.csv: (mesh,instance, for a scene) leaf_id,name,triangles,area_m2, the totals over the run in
/// quantity `q` (energy_mj, energy_sun_mj, energy_sky_mj, energy_ground_mj for
/// shortwave; par_energy_* for PAR; photons_*_mol for PPFD) and the mean irradiance.
std::string weather_leaves_csv(const WeatherScore& score, const WeatherSeries& weather,
                               LightQuantity q = LightQuantity::kShortwave);

/// OUT/<stem>.weather.json.
std::string weather_summary_json(const WeatherScore& score, const WeatherSeries& weather,
                                 const WeatherScoreOptions& options, const std::string& plant_path);

}  // namespace skyleaf
