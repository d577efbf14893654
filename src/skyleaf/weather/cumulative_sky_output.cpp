#include "skyleaf/weather/cumulative_sky_output.h"

#include "skyleaf/core/atomic_file.h"
#include "skyleaf/core/csv_format.h"
#include "skyleaf/core/error.h"
#include "skyleaf/core/version.h"
#include "skyleaf/sky/lights_io.h"

#include "skyleaf/weather/weather_summary_json.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <sstream>

namespace skyleaf {

namespace {

std::string steps_csv(const CumulativeSky& sky, const WeatherSeries& w, const std::vector<std::size_t>& steps) {
  std::ostringstream os;
  os << "start,end,line,ghi_w_m2,dni_w_m2,dhi_w_m2,sun_placement,sun_at,sun_zenith_deg,sun_azimuth_deg,"
        "perez_epsilon,perez_delta,horizontal_error\n";
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const WeatherStep& s = w.steps[steps[i]];
    const StepSky& k = sky.skies[i];
    os << format_utc_time(s.start) << ',' << format_utc_time(s.end) << ',' << s.line << ',' << csv_number(s.ghi_w_m2)
       << ',' << csv_number(s.dni_w_m2) << ',' << csv_number(s.dhi_w_m2) << ',' << step_sun_name(k.sun_state) << ','
       << format_utc_time(k.sun_at) << ',' << csv_number(rad_to_deg(k.sun_zenith_rad)) << ','
       << csv_number(rad_to_deg(k.sun_azimuth_rad)) << ',';
    if (k.perez) os << csv_number(k.perez->clearness) << ',' << csv_number(k.perez->brightness);
    else os << ',';
    os << ',' << (k.checked ? csv_number(k.horizontal_error) : "") << '\n';
  }
  return os.str();
}

std::string summary_json(const CumulativeSky& sky, const WeatherSeries& w, const std::vector<std::size_t>& steps,
                         const CumulativeSkyOptions& o) {
  nlohmann::json j;
  j["program"] = "skyleaf";
  j["version"] = skyleaf_version();
  j["kind"] = "cumulative weather sky";
  j["p"] = o.sky.faces;
  j["relative"] = false;
  j["model"] = o.sky.model.name();
  j["weather"] = weather_file_json(w);
  j["window"] = {{"steps", steps.size()},
                 {"first_step_start", format_utc_time(w.steps[steps.front()].start)},
                 {"last_step_end", format_utc_time(w.steps[steps.back()].end)}};
  std::map<std::string, std::size_t> states;
  for (const StepSky& s : sky.skies) ++states[step_sun_name(s.sun_state)];
  j["steps_by_sun_placement"] = states;
  double lights_horizontal = 0.0;
  for (const Light& l : sky.lights)
    if (l.kind == LightKind::kSky) lights_horizontal += l.excitance * std::max(0.0, l.direction.z);
  j["sky"] = {{"lights", o.sky.faces},
              {"sun_lights", sky.sun_lights},
              {"sun_merge_deg", o.sun_merge_deg},
              {"ground", ground_rule_name(o.sky.ground)},
              {"ground_lights", sky.ground_lights},
              {"albedo", o.sky.albedo},
              {"worst_horizontal_error", sky.worst_horizontal_error},
              {"worst_step_start", format_utc_time(w.steps[steps[sky.worst_step]].start)}};
  j["mean_horizontal_w_m2"] = {{"ghi_file", sky.ghi_w_m2},
                               {"dhi", sky.dhi_w_m2},
                               {"sky_lights", lights_horizontal},
                               {"direct", sky.direct_horizontal_w_m2}};
  j["energy"] = {{"seconds", sky.seconds}, {"note", "excitances are means over the run; energy = mean x seconds"}};
  const std::string text = j.dump(2);
  SKYLEAF_CHECK_MSG(text.find("null") == std::string::npos, "a non-finite number reached the sky summary");
  return text + "\n";
}

}  // namespace

std::vector<std::string> write_cumulative_sky(const CumulativeSky& sky, const WeatherSeries& w,
                                              const std::vector<std::size_t>& steps, const CumulativeSkyOptions& o,
                                              const std::string& dir) {
  const auto path = [&](const char* name) { return (std::filesystem::path(dir) / name).string(); };
  LightsFile lights;
  lights.lights = sky.lights;
  write_lights_csv(path("lights.csv"), lights);
  write_text_atomically(path("sky.json"), summary_json(sky, w, steps, o));
  write_text_atomically(path("steps.csv"), steps_csv(sky, w, steps));
  return {path("lights.csv"), path("sky.json"), path("steps.csv")};
}

}  // namespace skyleaf
