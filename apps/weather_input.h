#pragma once
/// The weather flags shared by `skyleaf score --weather`, `skyleaf sky --weather` and
/// batch weather rows: the file and how to read it, and the flags the weather replaces.
#include "sky_options.h"

#include <skyleaf/core/utc_time.h>
#include <skyleaf/weather/weather_file.h>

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
  std::string decomposition = "erbs";     ///< CSV weather with GHI alone: erbs or dirint
  std::optional<int> year;                ///< restamp every step into this year (typical-year files)
  std::string quantity = "shortwave";     ///< of the time series and the totals
  std::string every = "day";              ///< period tables: day (daily.csv), month or year as well
};

/// Registers --weather, --skip-missing, --interval, --interval-label, --decomposition,
/// --year, --quantity and --every on `app`.
void add_weather_flags(CLI::App& app, WeatherFlags& flags);

/// Whether `flag` was given; false for a flag `app` does not have (a batch row has no
/// --tolerance or --refine, which the weather refuses on the command line).
bool given(const CLI::App& app, const std::string& flag);

/// --from or --to as an instant (in --tz when given); nullopt when empty.
std::optional<UtcTime> window_flag(const std::string& text, const std::string& tz);

/// Which reader and options --weather asks for: resolve_weather_settings
/// (weather_settings.h) of the flags, with their messages.
WeatherFileRequest weather_file_request(const WeatherFlags& weather, const SkyFlags& sky, const CLI::App& app);

/// The long flags of `app` given on the command line, with their dashes.
std::vector<std::string> given_flags(const CLI::App& app);

/// The library's refuse_flags_weather_gives of the flags given: InputError for any sky
/// flag the weather file replaces (the place, the times, the irradiances), and for each of `also`.
void refuse_flags_weather_gives(const CLI::App& app, std::initializer_list<const char*> also);

/// The library's refuse_weather_only_flags of the flags given: InputError for a
/// weather-only flag given without --weather.
void refuse_weather_only_flags(const CLI::App& app);

}  // namespace skyleaf::cli
