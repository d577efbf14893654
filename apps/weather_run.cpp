#include "weather_run.h"

#include <skyleaf/core/atomic_file.h>
#include <skyleaf/core/error.h>
#include <skyleaf/score/weather_periods.h>
#include <skyleaf/score/weather_output.h>

#include <filesystem>
#include <optional>

namespace skyleaf::cli {

void run_weather_score(const std::vector<std::string>& plants, const WeatherFlags& wf, const SkyFlags& sky,
                       const ScoreFlags& scoring, const std::string& output, bool quiet, const CLI::App& app,
                       std::ostream& out) {
  refuse_flags_weather_gives(app, {"--refine", "--tolerance", "--render", "--sun-merge"});
  const WeatherSeries weather = read_weather(wf, sky, app);
  const std::vector<std::size_t> steps = weather_steps(weather, sky);
  WeatherScoreOptions options;
  options.sky.model = app.count("--model") > 0 ? parse_sky_model(sky.model) : parse_sky_model("perez");
  options.sky.faces = sky.discretize.lights;
  options.sky.albedo = sky.discretize.albedo;
  options.quantity = parse_light_quantity(wf.quantity);
  const WeatherPeriod every = parse_weather_period(wf.every);
  options.sky.ground = app.count("--ground") > 0 ? parse_ground_rule(sky.ground) : GroundRule::kHemisphere;
  const ScoreOptions score_options = resolve_score_flags(scoring);
  options.flux = score_options.flux;
  ground_directions(sky_basis(options.sky.faces), options.sky.ground);  // validates p and the ground before any work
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
    WeatherPeriods days(weather, steps, leaves.size(), WeatherPeriod::kDay);
    std::optional<WeatherPeriods> periods;
    if (every != WeatherPeriod::kDay) periods.emplace(weather, steps, leaves.size(), every);
    const WeatherScore score = score_weather(prepared, receiver, weather, steps, options, [&](const WeatherChunk& c) {
      series.write(c);
      days.add(c);
      if (periods) periods->add(c);
    });
    series.commit(score);
    write_text_atomically(path(".daily.csv"), days.csv(score));
    if (periods) write_text_atomically(path(std::string(".") + weather_period_file(every)), periods->csv(score));
    write_text_atomically(path(".weather.csv"), weather_leaves_csv(score, weather, options.quantity));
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
