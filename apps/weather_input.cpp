#include "weather_input.h"

#include <skyleaf/core/error.h>
#include <skyleaf/core/time_zone.h>
#include <skyleaf/score/weather_score.h>
#include <skyleaf/weather/csv_weather.h>
#include <skyleaf/weather/epw_reader.h>
#include <skyleaf/weather/weather_year.h>

#include <cctype>

namespace skyleaf::cli {


namespace {

std::optional<UtcTime> window_flag(const std::string& text, const std::string& tz) {
  if (text.empty()) return std::nullopt;
  return tz.empty() ? parse_utc_time(text) : parse_zone_local_time(text, tz);
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

WeatherSeries read_weather(const WeatherFlags& wf, const SkyFlags& sky, const CLI::App& app) {
  std::string lower = wf.file;
  for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  const bool csv = ends_with(lower, ".csv");
  if (!csv && !ends_with(lower, ".epw"))
    throw InputError("--weather " + wf.file + ": expected an EnergyPlus .epw file or a .csv table (time,ghi,dni,dhi)");
  if (!csv) {
    for (const char* flag : {"--lat", "--lon", "--elevation", "--interval", "--interval-label"})
      if (app.count(flag) > 0)
        throw InputError(std::string(flag) + " does not go with an EPW --weather file: its header gives the place and "
                         "its rows are hourly, labelled by their end");
    EpwOptions epw;
    epw.skip_missing = wf.skip_missing;
    WeatherSeries w = read_epw(wf.file, epw);
    if (wf.year) place_in_year(w, *wf.year);
    return w;
  }
  if (app.count("--lat") == 0 || app.count("--lon") == 0)
    throw InputError("--weather " + wf.file + ": a CSV weather file names no place: give --lat and --lon");
  CsvWeatherOptions o;
  o.site = {sky.latitude_deg, sky.longitude_deg, sky.elevation_m};
  o.time_zone = sky.tz;
  o.label = parse_interval_label(wf.interval_label);
  o.interval_s = wf.interval_s;
  o.skip_missing = wf.skip_missing;
  WeatherSeries w = read_csv_weather(wf.file, o);
  if (wf.year) place_in_year(w, *wf.year);
  return w;
}

std::vector<std::size_t> weather_steps(const WeatherSeries& weather, const SkyFlags& sky) {
  return weather_window(weather, window_flag(sky.from, sky.tz), window_flag(sky.to, sky.tz));
}

void refuse_flags_weather_gives(const CLI::App& app, std::initializer_list<const char*> also) {
  std::vector<const char*> flags = {"--sky", "--pressure", "--temperature", "--at", "--steps", "--time-rule",
                                    "--sun-zenith", "--sun-azimuth", "--relative", "--dhi", "--dni", "--aod380",
                                    "--aod500", "--water", "--ozone", "--excitance"};
  flags.insert(flags.end(), also.begin(), also.end());
  for (const char* flag : flags)
    if (app.get_option_no_throw(flag) != nullptr && app.count(flag) > 0)
      throw InputError(std::string(flag) + " does not go with --weather: the weather file gives the place, the times "
                       "and the irradiances (see docs/weather.md)");
}

void add_weather_flags(CLI::App& app, WeatherFlags& f) {
  const std::string group = "Weather";
  app.add_option("--weather", f.file,
                 "an EPW file, or a CSV table time,ghi,dni,dhi (any of the three): score every step (or --from/--to), "
                 "per-leaf time series (docs/weather.md)")
      ->group(group);
  app.add_flag("--skip-missing", f.skip_missing,
               "leave out weather rows with a missing irradiance (EPW 9999, CSV empty or NaN) instead of refusing the file")
      ->group(group);
  app.add_option("--interval", f.interval_s, "CSV weather: seconds each row covers (default: the rows' spacing)")
      ->group(group);
  app.add_option("--interval-label", f.interval_label,
                 "CSV weather: a row's time is the interval's ending (default), starting or middle")
      ->group(group);
  app.add_option("--quantity", f.quantity,
                 "weather: the time series and totals in shortwave W (default), par (W of PAR) or ppfd (umol s-1)")
      ->group(group);
  app.add_option("--year", f.year,
                 "weather: place every row in this calendar year (a typical-year file's months come from different "
                 "years); needs a leap year if the file has February 29")
      ->group(group);
  app.add_option("--every", f.every,
                 "weather: period tables: day (daily.csv, always written), month (monthly.csv) or year (yearly.csv)")
      ->group(group);
}

}  // namespace skyleaf::cli
