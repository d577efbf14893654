#pragma once
/// The "weather" block of every summary a weather run writes (weather.json, a
/// cumulative sky's sky.json): the file, its station and site, and what the reader
/// repaired or left out, each counted.
#include "skyleaf/weather/weather_series.h"

#include <nlohmann/json.hpp>

namespace skyleaf {

nlohmann::json weather_file_json(const WeatherSeries& weather);

}  // namespace skyleaf
