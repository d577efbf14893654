#pragma once
/// What `--optics` adds to the files of a weather run (weather_output.h,
/// docs/scattering.md "Over a season"): per band B (band_column_prefix) the NetCDF
/// variables B_scattered_w, B_scattered_error_w and B_absorbed_w (time × leaf) and the
/// scene's energy terms per step (B_scene_*_w, time); in weather.csv (and the period
/// tables, per period) B_direct_mj, B_scattered_mj, B_scattered_error_mj, B_absorbed_mj
/// per leaf; the summary's "optics" and "scattering" blocks. Nothing of it without
/// --optics. The errors are standard errors from the ray groups (scatter_weather.h),
/// 0 where there are none (--scatter-rays < 8 or --bounces 0: the summary's
/// error_groups is 0).
#include "skyleaf/core/netcdf_file.h"
#include "skyleaf/score/weather_score.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace skyleaf {

/// The NetCDF variables of the scattering (ids), defined before the file's definitions end.
struct ScatterSeriesVariables {
  std::size_t leaves = 0;
  ResponseColumns columns;
  std::vector<int> scattered, absorbed, error;  ///< per band, time × leaf
  std::vector<std::vector<int>> scene;   ///< per band, the six scene terms, time
};

ScatterSeriesVariables define_scatter_series(NetcdfFile& file, int time, int leaf, std::size_t leaves,
                                             const ScatterSettings& settings);
void write_scatter_series(NetcdfFile& file, const ScatterSeriesVariables& v, const WeatherChunk& chunk);

/// weather.csv's added header cells, each led by a comma, and one leaf's cells.
std::string scatter_weather_header(const WeatherScatterRun& run);
std::string scatter_weather_cells(const WeatherScatterRun& run, std::size_t leaf, double direct_shortwave_j);
/// The same cells from `energy_j` and `group_energy_j` (per column of model.width() and
/// group_width(), J: a period's sums).
std::string scatter_weather_cells(const WeatherScatterModel& model, const std::vector<double>& energy_j,
                                  const std::vector<double>& group_energy_j, std::size_t leaf,
                                  double direct_shortwave_j);

/// The summary's "scattering" block (with "optics" beside it: optics_summary_json).
nlohmann::json scatter_weather_summary(const WeatherScatterRun& run);

}  // namespace skyleaf
