#pragma once
/// `skyleaf sky --weather FILE -o DIR`: the cumulative sky of a weather window, a sky
/// folder that `skyleaf score --sky DIR` reads (weather/cumulative_sky_output.h).
#include "sky_options.h"
#include "weather_input.h"

#include <CLI/CLI.hpp>

#include <ostream>
#include <string>

namespace skyleaf::cli {

void run_weather_sky(const WeatherFlags& weather, const SkyFlags& sky, const std::string& output, bool quiet,
                     const CLI::App& app, std::ostream& out);

}  // namespace skyleaf::cli
