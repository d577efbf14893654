#pragma once
/// The weather flags in the user's own terms (the file, the place of a CSV table, how
/// its rows read), before they are resolved into a WeatherFileRequest: what `skyleaf
/// score --weather`, `skyleaf sky --weather` and batch weather rows, and the Python
/// package's skyleaf.sky(weather=...) and score_weather() all hold, so that all check
/// them the same way and give the same messages (naming the CLI's flags).
#include "skyleaf/weather/weather_file.h"

#include <optional>
#include <string>
#include <vector>

namespace skyleaf {

/// The settings as given; unset: not given (an EPW file refuses what a CSV table needs).
struct WeatherSettings {
  std::string file;                                ///< --weather
  std::optional<double> latitude_deg;              ///< --lat (CSV only, required there)
  std::optional<double> longitude_deg;             ///< --lon (CSV only, required there)
  std::optional<double> elevation_m;               ///< --elevation (CSV only; default SkySettings')
  std::string tz;                                  ///< --tz: the zone of a CSV's times ("" = UTC or offsets)
  bool skip_missing = false;                       ///< --skip-missing
  std::optional<double> interval_s;                ///< --interval (CSV only)
  std::optional<std::string> interval_label;       ///< --interval-label (CSV only; default ending)
  std::optional<std::string> decomposition;        ///< --decomposition (CSV only; default erbs)
  std::optional<int> year;                         ///< --year
};

/// Which reader and options the settings ask for. InputError for an EPW file with
/// --lat, --lon, --elevation, --interval, --interval-label or --decomposition, a CSV
/// table without --lat and --lon, a bad file name, label or decomposition.
WeatherFileRequest resolve_weather_settings(const WeatherSettings& settings);

/// The sky flags a weather file replaces (the place, the times, the irradiances), in
/// the order they are checked.
const std::vector<std::string>& flags_weather_gives();

/// The flags that only go with --weather, in the order they are checked.
const std::vector<std::string>& weather_only_flags();

/// InputError "<flag> does not go with --weather: …" for the first flag of
/// flags_weather_gives(), then of `also` (a command's own), that `given` holds.
/// `given`: the CLI flags the user gave, in any order.
void refuse_flags_weather_gives(const std::vector<std::string>& given, const std::vector<std::string>& also = {});

/// InputError "<flag> goes with --weather" for the first of weather_only_flags() that
/// `given` holds (a run without a weather file).
void refuse_weather_only_flags(const std::vector<std::string>& given);

}  // namespace skyleaf
