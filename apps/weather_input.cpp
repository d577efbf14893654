#include "weather_input.h"

#include <skyleaf/core/error.h>
#include <skyleaf/core/time_zone.h>

#include <vector>

namespace skyleaf::cli {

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
  app.add_option("--decomposition", f.decomposition,
                 "CSV weather with GHI alone: split by erbs (Erbs et al. 1982, default) or dirint (Perez et al. 1992)")
      ->group(group);
  app.add_option("--year", f.year,
                 "weather: place every row in this calendar year (a typical-year file's months come from different "
                 "years); needs a leap year if the file has February 29")
      ->group(group);
  app.add_option("--quantity", f.quantity,
                 "weather: the time series and totals in shortwave W (default), par (W of PAR) or ppfd (umol s-1)")
      ->group(group);
  app.add_option("--every", f.every,
                 "weather: period tables: day (daily.csv, always written), month (monthly.csv) or year (yearly.csv)")
      ->group(group);
}

bool given(const CLI::App& app, const std::string& flag) {
  const CLI::Option* o = app.get_option_no_throw(flag);
  return o != nullptr && o->count() > 0;
}

std::optional<UtcTime> window_flag(const std::string& text, const std::string& tz) {
  if (text.empty()) return std::nullopt;
  return tz.empty() ? parse_utc_time(text) : parse_zone_local_time(text, tz);
}

WeatherFileRequest weather_file_request(const WeatherFlags& wf, const SkyFlags& sky, const CLI::App& app) {
  WeatherFileRequest r;
  r.path = wf.file;
  r.csv = is_csv_weather_path(wf.file);
  r.year = wf.year;
  if (!r.csv) {
    for (const char* flag : {"--lat", "--lon", "--elevation", "--interval", "--interval-label", "--decomposition"})
      if (given(app, flag))
        throw InputError(std::string(flag) + " does not go with an EPW --weather file: its header gives the place and "
                         "its rows are hourly, labelled by their end, with all of GHI, DNI and DHI");
    r.epw_options.skip_missing = wf.skip_missing;
    return r;
  }
  if (!given(app, "--lat") || !given(app, "--lon"))
    throw InputError("--weather " + wf.file + ": a CSV weather file names no place: give --lat and --lon");
  CsvWeatherOptions& o = r.csv_options;
  o.site = {sky.latitude_deg, sky.longitude_deg, sky.elevation_m};
  o.time_zone = sky.tz;
  o.label = parse_interval_label(wf.interval_label);
  o.interval_s = wf.interval_s;
  o.skip_missing = wf.skip_missing;
  o.decomposition = parse_decomposition_model(wf.decomposition);
  return r;
}

void refuse_flags_weather_gives(const CLI::App& app, std::initializer_list<const char*> also) {
  std::vector<const char*> flags = {"--sky", "--pressure", "--temperature", "--at", "--steps", "--time-rule",
                                    "--sun-zenith", "--sun-azimuth", "--relative", "--dhi", "--dni", "--aod380",
                                    "--aod500", "--water", "--ozone", "--excitance"};
  flags.insert(flags.end(), also.begin(), also.end());
  for (const char* flag : flags)
    if (given(app, flag))
      throw InputError(std::string(flag) + " does not go with --weather: the weather file gives the place, the times "
                       "and the irradiances (see docs/weather.md)");
}

void refuse_weather_only_flags(const CLI::App& app) {
  for (const char* flag :
       {"--skip-missing", "--interval", "--interval-label", "--decomposition", "--year", "--quantity", "--every"})
    if (given(app, flag)) throw InputError(std::string(flag) + " goes with --weather");
}

}  // namespace skyleaf::cli
