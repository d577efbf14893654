#pragma once
/// `skyleaf score PLANT --weather FILE`: a plant over the steps of a weather file, with
/// per-leaf time series (NetCDF), per-leaf totals, period tables and a summary
/// (docs/weather.md).
#include "score_flags.h"
#include "sky_options.h"
#include "weather_input.h"

#include <skyleaf/score/weather_job.h>

#include <CLI/CLI.hpp>

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace skyleaf::cli {

/// The weather score the flags ask for: the file and how to read it, the window, the
/// sky, flux and output options. InputError for a sky flag the weather replaces (--at,
/// --sky, --steps, …), EPW with --lat/--lon/--interval, CSV without --lat/--lon, a bad
/// p, ground, quantity or period. `app` tells which flags were given.
WeatherRequest resolve_weather_flags(const WeatherFlags& weather, const SkyFlags& sky, const ScoreOptions& scoring,
                                     const CLI::App& app);

/// What a weather score runs on: plant files, or one scene file (docs/scene.md) with the
/// copies that receive (`--instances`, empty: all).
struct WeatherInputs {
  std::vector<std::string> plants;
  std::string scene, instances;
  std::string sensors;  ///< --sensors FILE: virtual sensors over the same steps (docs/sensors.md)
  std::optional<ScatterSettings> scatter;  ///< --optics: the scattered part per step (docs/scattering.md)
};

/// Runs the weather scoring of the plants or the scene (with --periodic, as the tile of
/// an infinite field). An .epw file gives the place; a .csv file needs --lat and --lon
/// (and takes --elevation). Sky flags other than the model, lights, albedo, ground and
/// --from/--to/--tz are refused (the weather gives the sky).
void run_weather_score(const WeatherInputs& inputs, const WeatherFlags& weather, const SkyFlags& sky,
                       const ScoreFlags& scoring, const std::string& output, bool quiet, const CLI::App& app,
                       std::ostream& out);

}  // namespace skyleaf::cli
