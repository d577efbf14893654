#include "skyleaf/sky/sky_source.h"

#include "skyleaf/core/error.h"
#include "skyleaf/sky/hemisphere.h"
#include "skyleaf/sky/lights_io.h"
#include "skyleaf/sky/sky_summary.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace skyleaf {

SkySource read_sky_directory(const std::string& dir) {
  if (!std::filesystem::is_directory(dir)) throw InputError("--sky '" + dir + "' is not a directory made by 'skyleaf sky'");
  SkySource s;
  s.origin = dir;
  const std::string lights = (std::filesystem::path(dir) / "lights.csv").string();
  if (!std::filesystem::exists(lights)) throw InputError("--sky '" + dir + "' has no lights.csv");
  const LightsFile file = read_lights_csv(lights);
  s.lights = file.lights;
  s.relative = file.relative;
  const std::string json_path = (std::filesystem::path(dir) / "sky.json").string();
  std::ifstream in(json_path, std::ios::binary);
  if (!in) return s;
  std::ostringstream text;
  text << in.rdbuf();
  s.summary_json = text.str();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(s.summary_json);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(json_path + ": not valid JSON: " + e.what());
  }
  // A relative sky or an instant has no span (no energy); a sky.json without p leaves
  // the face count to the light ids (sky_face_count).
  if (j.contains("energy") && j.at("energy").contains("seconds")) {
    const nlohmann::json& seconds = j.at("energy").at("seconds");
    if (!seconds.is_number()) throw InputError(json_path + ": energy.seconds = " + seconds.dump() + " is not a number");
    s.span_seconds = seconds.get<double>();
  }
  if (j.contains("p")) {
    const nlohmann::json& p = j.at("p");
    if (!p.is_number_integer() || !is_valid_light_count(p.get<int>()))
      throw InputError(json_path + ": p = " + p.dump() + " is not a light count (4^k, 4 … 65536)");
    s.face_count = p.get<int>();
  }
  return s;
}

SkySource sky_source(const Sky& sky) {
  SkySource s;
  s.lights = sky.lights;
  s.relative = sky.conditions.relative;
  if (sky.conditions.timing == SunTiming::kSpan)
    s.span_seconds = sky.conditions.to.unix_seconds - sky.conditions.from.unix_seconds;
  s.origin = "inline";
  s.face_count = sky.budget.faces;
  s.summary_json = sky_summary_json(sky);
  return s;
}

SkySource load_sky(const SkyRequest& r) {
  if (!r.directory.empty()) return read_sky_directory(r.directory);
  return sky_source(make_sky(r.conditions, r.discretize));
}

std::string sky_request_key(const SkyRequest& r) {
  if (!r.directory.empty()) return "dir:" + r.directory;
  return "inline:" + sky_inputs_json(r.conditions, r.discretize);
}

}  // namespace skyleaf
