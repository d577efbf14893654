#include "skyleaf/weather/weather_settings.h"

#include "skyleaf/core/error.h"
#include "skyleaf/sky/sky_settings.h"

#include <algorithm>
#include <utility>

namespace skyleaf {
namespace {

bool holds(const std::vector<std::string>& given, const std::string& flag) {
  return std::find(given.begin(), given.end(), flag) != given.end();
}

}  // namespace

WeatherFileRequest resolve_weather_settings(const WeatherSettings& s) {
  WeatherFileRequest r;
  r.path = s.file;
  r.csv = is_csv_weather_path(s.file);
  r.year = s.year;
  if (!r.csv) {
    const std::pair<const char*, bool> epw_refused[] = {
        {"--lat", s.latitude_deg.has_value()},       {"--lon", s.longitude_deg.has_value()},
        {"--elevation", s.elevation_m.has_value()},  {"--interval", s.interval_s.has_value()},
        {"--interval-label", s.interval_label.has_value()}, {"--decomposition", s.decomposition.has_value()}};
    for (const auto& [flag, set] : epw_refused)
      if (set)
        throw InputError(std::string(flag) + " does not go with an EPW --weather file: its header gives the place and "
                         "its rows are hourly, labelled by their end, with all of GHI, DNI and DHI");
    r.epw_options.skip_missing = s.skip_missing;
    return r;
  }
  if (!s.latitude_deg || !s.longitude_deg)
    throw InputError("--weather " + s.file + ": a CSV weather file names no place: give --lat and --lon");
  CsvWeatherOptions& o = r.csv_options;
  o.site = {*s.latitude_deg, *s.longitude_deg, s.elevation_m.value_or(SkySettings{}.elevation_m)};
  o.time_zone = s.tz;
  o.label = parse_interval_label(s.interval_label.value_or("ending"));
  o.interval_s = s.interval_s;
  o.skip_missing = s.skip_missing;
  o.decomposition = parse_decomposition_model(s.decomposition.value_or("erbs"));
  return r;
}

const std::vector<std::string>& flags_weather_gives() {
  static const std::vector<std::string> flags = {
      "--sky",        "--pressure",    "--temperature", "--at",  "--steps",  "--time-rule",
      "--sun-zenith", "--sun-azimuth", "--relative",    "--dhi", "--dni",    "--aod380",
      "--aod500",     "--water",       "--ozone",       "--excitance"};
  return flags;
}

const std::vector<std::string>& weather_only_flags() {
  static const std::vector<std::string> flags = {"--skip-missing", "--interval", "--interval-label", "--decomposition",
                                                 "--year",         "--quantity", "--every"};
  return flags;
}

void refuse_flags_weather_gives(const std::vector<std::string>& given, const std::vector<std::string>& also) {
  for (const std::vector<std::string>* list : {&flags_weather_gives(), &also})
    for (const std::string& flag : *list)
      if (holds(given, flag))
        throw InputError(flag + " does not go with --weather: the weather file gives the place, the times "
                         "and the irradiances (see docs/weather.md)");
}

void refuse_weather_only_flags(const std::vector<std::string>& given) {
  for (const std::string& flag : weather_only_flags())
    if (holds(given, flag)) throw InputError(flag + " goes with --weather");
}

}  // namespace skyleaf
