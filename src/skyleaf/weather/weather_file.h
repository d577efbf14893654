#pragma once
/// Which reader a weather file goes to and with what options, as one value: the CLI
/// and the batch build it from their flags, and a batch reads each distinct one once
/// (weather_job.h: weather_request_json). An .epw file gives its own place and hourly rows; a .csv table
/// needs the caller's place and may say how its rows are labelled.
#include "skyleaf/weather/csv_weather.h"
#include "skyleaf/weather/epw_reader.h"

#include <optional>
#include <string>

namespace skyleaf {

struct WeatherFileRequest {
  std::string path;
  bool csv = false;          ///< a CSV table (csv_options apply), else EPW (epw_options apply)
  EpwOptions epw_options;
  CsvWeatherOptions csv_options;
  std::optional<int> year;  ///< restamp every step into this calendar year (weather_year.h)
};

/// Whether `path` names a CSV table (.csv) rather than an EPW file (.epw), by its
/// extension in any case. InputError naming `flag` and the file for any other name.
bool is_csv_weather_path(const std::string& path, const std::string& flag = "--weather");

/// Reads the file with the reader and options of `request`, then places it in its year.
WeatherSeries read_weather_file(const WeatherFileRequest& request);

}  // namespace skyleaf
