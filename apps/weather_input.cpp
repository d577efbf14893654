#include "weather_input.h"

#include <skyleaf/core/error.h>
#include <skyleaf/core/time_zone.h>
#include <skyleaf/weather/weather_settings.h>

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
  WeatherSettings s;  // the place flags are sky flags: given or not, as an EPW file must know
  s.file = wf.file;
  if (given(app, "--lat")) s.latitude_deg = sky.latitude_deg;
  if (given(app, "--lon")) s.longitude_deg = sky.longitude_deg;
  if (given(app, "--elevation")) s.elevation_m = sky.elevation_m;
  s.tz = sky.tz;
  s.skip_missing = wf.skip_missing;
  s.interval_s = wf.interval_s;
  if (given(app, "--interval-label")) s.interval_label = wf.interval_label;
  if (given(app, "--decomposition")) s.decomposition = wf.decomposition;
  s.year = wf.year;
  return resolve_weather_settings(s);
}

std::vector<std::string> given_flags(const CLI::App& app) {
  std::vector<std::string> flags;
  for (const CLI::Option* o : app.get_options())
    if (o->count() > 0)
      for (const std::string& name : o->get_lnames()) flags.push_back("--" + name);
  return flags;
}

void refuse_flags_weather_gives(const CLI::App& app, std::initializer_list<const char*> also) {
  skyleaf::refuse_flags_weather_gives(given_flags(app), std::vector<std::string>(also.begin(), also.end()));
}

void refuse_weather_only_flags(const CLI::App& app) { skyleaf::refuse_weather_only_flags(given_flags(app)); }

}  // namespace skyleaf::cli
