#pragma once
/// `skyleaf score PLANT --weather FILE`: a plant over the steps of a weather file, with
/// per-leaf time series (NetCDF), per-leaf totals and a summary (docs/weather.md).
#include "score_flags.h"
#include "sky_options.h"
#include "weather_input.h"

#include <CLI/CLI.hpp>

#include <ostream>
#include <string>
#include <vector>

namespace skyleaf::cli {

/// Runs the weather scoring of `plants`. An .epw file gives the place; a .csv file
/// needs --lat and --lon (and takes --elevation). Sky flags other than the model,
/// lights, albedo and --from/--to/--tz are refused (the weather gives the sky).
void run_weather_score(const std::vector<std::string>& plants, const WeatherFlags& weather, const SkyFlags& sky,
                       const ScoreFlags& scoring, const std::string& output, bool quiet, const CLI::App& app,
                       std::ostream& out);

}  // namespace skyleaf::cli
