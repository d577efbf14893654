#include "weather_run.h"

#include <skyleaf/core/atomic_file.h>
#include <skyleaf/core/error.h>
#include <skyleaf/score/scene_score.h>
#include <skyleaf/score/sun_clusters.h>

#include <filesystem>
#include <optional>

namespace skyleaf::cli {

WeatherRequest resolve_weather_flags(const WeatherFlags& wf, const SkyFlags& sky, const ScoreOptions& scoring,
                                     const CLI::App& app) {
  refuse_flags_weather_gives(app, {"--refine", "--penumbra", "--tolerance", "--render"});
  WeatherRequest r;
  r.file = weather_file_request(wf, sky, app);
  r.from = window_flag(sky.from, sky.tz);
  r.to = window_flag(sky.to, sky.tz);
  r.options.sky.model = given(app, "--model") ? parse_sky_model(sky.model) : parse_sky_model("perez");
  r.options.sky.faces = sky.discretize.lights;
  r.options.sky.albedo = sky.discretize.albedo;
  r.options.sky.ground = given(app, "--ground") ? parse_ground_rule(sky.ground) : GroundRule::kHemisphere;
  r.options.quantity = parse_light_quantity(wf.quantity);
  r.every = parse_weather_period(wf.every);
  r.options.flux = scoring.flux;
  // A weather run merges its suns at its own default unless told (docs/weather.md).
  if (given(app, "--sun-merge")) r.options.sun_merge_deg = sky.discretize.sun_merge_deg;
  (void)SunClusters(r.options.sun_merge_deg);  // validates the angle before any work
  ground_directions(sky_basis(r.options.sky.faces), r.options.sky.ground);  // validates p and the ground before any work
  return r;
}

void run_weather_score(const WeatherInputs& inputs, const WeatherFlags& wf, const SkyFlags& sky,
                       const ScoreFlags& scoring, const std::string& output, bool quiet, const CLI::App& app,
                       std::ostream& out) {
  ScoreOptions score_options = resolve_score_flags(scoring);
  score_options.instances = inputs.instances;
  score_options.scatter = inputs.scatter;  // a scene's copies are written out to scatter (load_scene_plant)
  const std::vector<std::string> plants = inputs.scene.empty() ? inputs.plants : std::vector<std::string>{inputs.scene};
  WeatherRequest request = resolve_weather_flags(wf, sky, score_options, app);
  request.options.scatter = inputs.scatter;
  std::optional<SensorInput> sensors;  // read before any work, so a bad file fails fast
  if (!inputs.sensors.empty()) sensors = SensorInput{inputs.sensors, read_sensor_file(inputs.sensors), {}};
  const WeatherSeries weather = read_weather_file(request.file);
  const std::vector<std::size_t> steps = weather_window(weather, request.from, request.to);
  check_output_directory(output);
  make_directories(output);
  for (const std::string& plant : plants) {
    PreparedPlant prepared = inputs.scene.empty() ? load_plant(plant, score_options.load) : load_scene_plant(plant, score_options);
    const std::vector<uint8_t> receiver = plant_receivers(prepared, score_options);
    build_scene(prepared, score_options.periodic);
    const std::string stem = std::filesystem::path(plant).stem().string();
    const WeatherJobResult job =
        run_weather_job(prepared, receiver, weather, steps, request.options, request.every, plant, output, stem,
                        sensors ? &*sensors : nullptr);
    if (quiet) continue;
    out << "skyleaf score: " << plant << " over " << steps.size() << " steps of " << weather.source << " ("
        << request.options.sky.model.name() << ", p = " << request.options.sky.faces << "): " << job.score.rays
        << " rays; worst step's horizontal error " << job.score.worst_horizontal_error << "\n";
    for (const std::string& f : job.files()) out << "  wrote " << f << "\n";
  }
}

}  // namespace skyleaf::cli
