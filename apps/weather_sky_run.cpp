#include "weather_sky_run.h"

#include <skyleaf/core/atomic_file.h>
#include <skyleaf/core/error.h>
#include <skyleaf/score/weather_score.h>
#include <skyleaf/weather/cumulative_sky_output.h>

namespace skyleaf::cli {

void run_weather_sky(const WeatherFlags& wf, const SkyFlags& sky, const std::string& output, bool quiet,
                     const CLI::App& app, std::ostream& out) {
  refuse_flags_weather_gives(app, {"--map-size", "--format"});
  for (const char* flag : {"--quantity", "--every"})
    if (given(app, flag))
      throw InputError(std::string(flag) + " goes with skyleaf score --weather (a sky has no leaves to total)");
  CumulativeSkyOptions options;
  options.sky.model = given(app, "--model") ? parse_sky_model(sky.model) : parse_sky_model("perez");
  options.sky.faces = sky.discretize.lights;
  options.sky.albedo = sky.discretize.albedo;
  options.sky.ground = given(app, "--ground") ? parse_ground_rule(sky.ground) : GroundRule::kHemisphere;
  options.sun_merge_deg = sky.discretize.sun_merge_deg;
  ground_directions(sky_basis(options.sky.faces), options.sky.ground);  // validates p and the ground
  const WeatherSeries weather = read_weather_file(weather_file_request(wf, sky, app));
  const std::vector<std::size_t> steps =
      weather_window(weather, window_flag(sky.from, sky.tz), window_flag(sky.to, sky.tz));
  const CumulativeSky cumulative = cumulative_weather_sky(weather, steps, options);
  check_output_directory(output);
  make_directories(output);
  const std::vector<std::string> files = write_cumulative_sky(cumulative, weather, steps, options, output);
  if (quiet) return;
  out << "skyleaf sky: the cumulative " << options.sky.model.name() << " sky of " << steps.size() << " steps of "
      << weather.source << ": " << cumulative.lights.size() << " lights (" << options.sky.faces << " faces, "
      << cumulative.sun_lights << " sun, " << cumulative.ground_lights << " ground), means over "
      << cumulative.seconds / 3600.0 << " h; worst step's horizontal error " << cumulative.worst_horizontal_error
      << "\n";
  for (const std::string& f : files) out << "  wrote " << f << "\n";
}

}  // namespace skyleaf::cli
