#pragma once
/// The weather flags shared by `skyleaf score --weather` and `skyleaf sky --weather`:
/// the file and how to read it, into a series and the window of its steps to run.
#include "sky_options.h"

#include <skyleaf/weather/weather_series.h>

#include <CLI/CLI.hpp>

#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

namespace skyleaf::cli {

struct WeatherFlags {
  std::string file;
  bool skip_missing = false;
  std::optional<double> interval_s;       ///< CSV weather: each row's length
  std::string interval_label = "ending";  ///< CSV weather: what a row's time stands for
  std::string quantity = "shortwave";     ///< of the time series and the totals
  std::string every = "day";              ///< period tables: day (daily.csv), month or year as well
  std::optional<int> year;                ///< restamp every step into this year (typical-year files)
};
/// Registers --weather, --skip-missing, --interval, --interval-label, --quantity and
/// --every on `app`.
void add_weather_flags(CLI::App& app, WeatherFlags& flags);

/// The series of --weather: an .epw file gives the place; a .csv file needs --lat and
/// --lon (and takes --elevation, --tz, --interval, --interval-label); --year restamps.
WeatherSeries read_weather(const WeatherFlags& weather, const SkyFlags& sky, const CLI::App& app);

/// The positions of the steps in --from/--to (with --tz), all when neither is given.
std::vector<std::size_t> weather_steps(const WeatherSeries& weather, const SkyFlags& sky);

/// InputError for any sky flag the weather file replaces (the place, the times, the
/// irradiances), and for each of `also`.
void refuse_flags_weather_gives(const CLI::App& app, std::initializer_list<const char*> also);

}  // namespace skyleaf::cli
