#include "weather_run.h"

#include <skyleaf/core/atomic_file.h>
#include <skyleaf/core/error.h>
#include <skyleaf/core/time_zone.h>
#include <skyleaf/score/weather_daily.h>
#include <skyleaf/score/sun_clusters.h>
#include <skyleaf/score/weather_output.h>
#include <skyleaf/weather/csv_weather.h>
#include <skyleaf/weather/epw_reader.h>

#include <cctype>
#include <filesystem>
#include <optional>

namespace skyleaf::cli {
namespace {

std::optional<UtcTime> window_flag(const std::string& text, const std::string& tz) {
  if (text.empty()) return std::nullopt;
  return tz.empty() ? parse_utc_time(text) : parse_zone_local_time(text, tz);
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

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
    return read_epw(wf.file, epw);
  }
  if (app.count("--lat") == 0 || app.count("--lon") == 0)
    throw InputError("--weather " + wf.file + ": a CSV weather file names no place: give --lat and --lon");
  CsvWeatherOptions o;
  o.site = {sky.latitude_deg, sky.longitude_deg, sky.elevation_m};
  o.time_zone = sky.tz;
  o.label = parse_interval_label(wf.interval_label);
  o.interval_s = wf.interval_s;
  o.skip_missing = wf.skip_missing;
  return read_csv_weather(wf.file, o);
}

}  // namespace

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
}

void run_weather_score(const std::vector<std::string>& plants, const WeatherFlags& wf, const SkyFlags& sky,
                       const ScoreFlags& scoring, const std::string& output, bool quiet, const CLI::App& app,
                       std::ostream& out) {
  for (const char* flag : {"--sky", "--pressure", "--temperature", "--at", "--steps",
                           "--time-rule", "--sun-zenith", "--sun-azimuth", "--relative", "--dhi", "--dni", "--aod380",
                           "--aod500", "--water", "--ozone", "--excitance", "--ground", "--refine", "--tolerance",
                           "--render"})
    if (app.count(flag) > 0)
      throw InputError(std::string(flag) + " does not go with --weather: the weather file gives the place, the times "
                       "and the irradiances (see docs/weather.md)");
  const WeatherSeries weather = read_weather(wf, sky, app);
  const std::vector<std::size_t> steps = weather_window(weather, window_flag(sky.from, sky.tz), window_flag(sky.to, sky.tz));
  WeatherScoreOptions options;
  options.sky.model = app.count("--model") > 0 ? parse_sky_model(sky.model) : parse_sky_model("perez");
  options.sky.faces = sky.discretize.lights;
  options.sky.albedo = sky.discretize.albedo;
  const ScoreOptions score_options = resolve_score_flags(scoring);
  options.flux = score_options.flux;
  // A weather run merges its suns at its own default unless told (docs/weather.md).
  if (app.count("--sun-merge") > 0) options.sun_merge_deg = sky.discretize.sun_merge_deg;
  (void)SunClusters(options.sun_merge_deg);  // validates the angle before any work
  sky_basis(options.sky.faces);  // validates p before any work
  check_output_directory(output);
  make_directories(output);
  for (const std::string& plant : plants) {
    PreparedPlant prepared = load_plant(plant, score_options.load);
    const std::vector<uint8_t> receiver = select_receivers(prepared.mesh, score_options.receivers);
    build_scene(prepared);
    const std::string stem = std::filesystem::path(plant).stem().string();
    const auto path = [&](const std::string& suffix) { return (std::filesystem::path(output) / (stem + suffix)).string(); };
    const std::vector<LeafFlux> leaves = receiving_leaves(prepared.mesh, receiver);
    std::vector<int64_t> ids;
    for (const LeafFlux& l : leaves) ids.push_back(leaf_output_id(prepared.mesh, l.leaf));
    WeatherSeriesWriter series(path(".timeseries.nc"), weather, steps, leaves, ids, options);
    WeatherDays days(weather, steps, leaves.size());
    const WeatherScore score = score_weather(prepared, receiver, weather, steps, options, [&](const WeatherChunk& c) {
      series.write(c);
      days.add(c);
    });
    series.commit(score);
    write_text_atomically(path(".daily.csv"), days.csv(score));
    write_text_atomically(path(".weather.csv"), weather_leaves_csv(score, weather));
    write_text_atomically(path(".weather.json"), weather_summary_json(score, weather, options, plant));
    if (quiet) continue;
    out << "skyleaf score: " << plant << " over " << steps.size() << " steps of " << weather.source << " ("
        << options.sky.model.name() << ", p = " << options.sky.faces << "): " << score.rays << " rays; worst step's "
        << "horizontal error " << score.worst_horizontal_error << "\n"
        << "  wrote " << series.path() << "\n  wrote " << path(".weather.csv") << "\n  wrote " << path(".daily.csv")
        << "\n  wrote " << path(".weather.json") << "\n";
  }
}

}  // namespace skyleaf::cli
