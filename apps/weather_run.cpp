#include "weather_run.h"

#include <skyleaf/core/atomic_file.h>
#include <skyleaf/core/error.h>
#include <skyleaf/core/time_zone.h>

#include <filesystem>
#include <optional>

namespace skyleaf::cli {
namespace {

std::optional<UtcTime> window_flag(const std::string& text, const std::string& tz) {
  if (text.empty()) return std::nullopt;
  return tz.empty() ? parse_utc_time(text) : parse_zone_local_time(text, tz);
}

// Whether `flag` was given; false for a flag `app` does not have (a batch row has no
// --tolerance or --refine, which the weather refuses on the command line).
bool given(const CLI::App& app, const std::string& flag) {
  const CLI::Option* o = app.get_option_no_throw(flag);
  return o != nullptr && o->count() > 0;
}

WeatherFileRequest weather_file_request(const WeatherFlags& wf, const SkyFlags& sky, const CLI::App& app) {
  WeatherFileRequest r;
  r.path = wf.file;
  r.csv = is_csv_weather_path(wf.file);
  if (!r.csv) {
    for (const char* flag : {"--lat", "--lon", "--elevation", "--interval", "--interval-label"})
      if (given(app, flag))
        throw InputError(std::string(flag) + " does not go with an EPW --weather file: its header gives the place and "
                         "its rows are hourly, labelled by their end");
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
  return r;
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

WeatherRequest resolve_weather_flags(const WeatherFlags& wf, const SkyFlags& sky, const ScoreOptions& scoring,
                                     const CLI::App& app) {
  for (const char* flag : {"--sky", "--pressure", "--temperature", "--at", "--steps",
                           "--time-rule", "--sun-zenith", "--sun-azimuth", "--relative", "--dhi", "--dni", "--aod380",
                           "--aod500", "--water", "--ozone", "--excitance", "--ground", "--refine", "--tolerance",
                           "--render", "--sun-merge"})
    if (given(app, flag))
      throw InputError(std::string(flag) + " does not go with --weather: the weather file gives the place, the times "
                       "and the irradiances (see docs/weather.md)");
  WeatherRequest r;
  r.file = weather_file_request(wf, sky, app);
  r.from = window_flag(sky.from, sky.tz);
  r.to = window_flag(sky.to, sky.tz);
  r.options.sky.model = given(app, "--model") ? parse_sky_model(sky.model) : parse_sky_model("perez");
  r.options.sky.faces = sky.discretize.lights;
  r.options.sky.albedo = sky.discretize.albedo;
  r.options.flux = scoring.flux;
  sky_basis(r.options.sky.faces);  // validates p before any work
  return r;
}

void refuse_weather_only_flags(const CLI::App& app) {
  for (const char* flag : {"--skip-missing", "--interval", "--interval-label"})
    if (given(app, flag)) throw InputError(std::string(flag) + " goes with --weather");
}

void run_weather_score(const std::vector<std::string>& plants, const WeatherFlags& wf, const SkyFlags& sky,
                       const ScoreFlags& scoring, const std::string& output, bool quiet, const CLI::App& app,
                       std::ostream& out) {
  const ScoreOptions score_options = resolve_score_flags(scoring);
  const WeatherRequest request = resolve_weather_flags(wf, sky, score_options, app);
  const WeatherSeries weather = read_weather_file(request.file);
  const std::vector<std::size_t> steps = weather_window(weather, request.from, request.to);
  check_output_directory(output);
  make_directories(output);
  for (const std::string& plant : plants) {
    PreparedPlant prepared = load_plant(plant, score_options.load);
    const std::vector<uint8_t> receiver = select_receivers(prepared.mesh, score_options.receivers);
    build_scene(prepared);
    const std::string stem = std::filesystem::path(plant).stem().string();
    const WeatherJobResult job =
        run_weather_job(prepared, receiver, weather, steps, request.options, plant, output, stem);
    if (quiet) continue;
    out << "skyleaf score: " << plant << " over " << steps.size() << " steps of " << weather.source << " ("
        << request.options.sky.model.name() << ", p = " << request.options.sky.faces << "): " << job.score.rays
        << " rays; worst step's horizontal error " << job.score.worst_horizontal_error << "\n"
        << "  wrote " << job.timeseries << "\n  wrote " << job.leaves_csv << "\n  wrote " << job.daily_csv
        << "\n  wrote " << job.summary_json << "\n";
  }
}

}  // namespace skyleaf::cli
