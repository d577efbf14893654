// skyleaf.sky(weather=...) and skyleaf.score_weather(): a weather file read and windowed
// as `skyleaf sky --weather` and `skyleaf score --weather` read it (read_weather_file,
// weather_window), its cumulative sky made and written by the weather layer
// (cumulative_weather_sky, write_cumulative_sky: a sky folder, read back as any sky
// folder is, so the lights are those `skyleaf score --sky DIR` traces), and a plant's
// per-leaf time series by score_weather, whose chunks are collected into steps × leaves
// arrays in the quantity asked for, as WeatherSeriesWriter writes them.
#include "bindings.h"
#include "numpy_arrays.h"
#include "python_scene.h"
#include "python_sky.h"

#include <skyleaf/core/atomic_file.h>
#include <skyleaf/core/error.h>
#include <skyleaf/core/text_file.h>
#include <skyleaf/core/time_zone.h>
#include <skyleaf/score/scene_score.h>
#include <skyleaf/score/score_settings.h>
#include <skyleaf/score/sun_clusters.h>
#include <skyleaf/score/weather_output.h>
#include <skyleaf/score/weather_score.h>
#include <skyleaf/sky/sky_settings.h>
#include <skyleaf/weather/cumulative_sky_output.h>
#include <skyleaf/weather/weather_file.h>
#include <skyleaf/weather/weather_settings.h>

#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <shared_mutex>

namespace skyleaf::python {
namespace {

// The weather flags as keyword arguments; unset: not given (the CLI's `given`).
struct WeatherArgs {
  std::string path;
  std::optional<double> lat, lon, elevation;
  std::string tz, at, start, end;
  bool skip_missing = false;
  std::optional<double> interval_s;
  std::optional<std::string> interval_label, decomposition;
  std::optional<int> year;
  std::optional<std::string> model, ground;
  std::optional<int> lights;
  std::optional<double> albedo, sun_merge;
};

std::optional<UtcTime> instant(const std::string& text, const std::string& tz) {
  if (text.empty()) return std::nullopt;
  return tz.empty() ? parse_utc_time(text) : parse_zone_local_time(text, tz);
}

// The CLI's weather flags, resolved as apps/weather_input.cpp resolves them.
WeatherFileRequest file_request(const WeatherArgs& a) {
  WeatherSettings s;
  s.file = a.path;
  s.latitude_deg = a.lat;
  s.longitude_deg = a.lon;
  s.elevation_m = a.elevation;
  s.tz = a.tz;
  s.skip_missing = a.skip_missing;
  s.interval_s = a.interval_s;
  s.interval_label = a.interval_label;
  s.decomposition = a.decomposition;
  s.year = a.year;
  return resolve_weather_settings(s);
}

// The window: --from/--to, or `at` alone as the step holding that instant ([at, at + 1 s)).
std::pair<std::optional<UtcTime>, std::optional<UtcTime>> window(const WeatherArgs& a) {
  if (!a.at.empty()) {
    if (!a.start.empty() || !a.end.empty()) throw InputError("--at does not go with --from/--to: give one instant or a span");
    const UtcTime t = *instant(a.at, a.tz);
    return {t, UtcTime{t.unix_seconds + 1.0}};
  }
  return {instant(a.start, a.tz), instant(a.end, a.tz)};
}

WeatherSkyOptions sky_options(const WeatherArgs& a) {
  static const SkySettings kDefaults;
  WeatherSkyOptions o;
  o.model = parse_sky_model(a.model.value_or("perez"));
  o.faces = a.lights.value_or(kDefaults.discretize.lights);
  o.albedo = a.albedo.value_or(kDefaults.discretize.albedo);
  o.ground = a.ground ? parse_ground_rule(*a.ground) : GroundRule::kHemisphere;
  ground_directions(sky_basis(o.faces), o.ground);  // validates p and the ground before any work
  return o;
}

// What `skyleaf sky --weather FILE -o DIR` writes, written into a fresh temporary folder
// and read back from it, then removed: the lights, summary and span are those of the
// folder the command writes, and `files` its texts.
PythonSky weather_sky(const WeatherArgs& a) {
  static const SkySettings kDefaults;
  CumulativeSkyOptions options;
  options.sky = sky_options(a);
  options.sun_merge_deg = a.sun_merge.value_or(kDefaults.discretize.sun_merge_deg);
  const WeatherFileRequest request = file_request(a);
  const auto [from, to] = window(a);
  PythonSky s;
  nb::gil_scoped_release release;
  const WeatherSeries weather = read_weather_file(request);
  const std::vector<std::size_t> steps = weather_window(weather, from, to);
  const CumulativeSky cumulative = cumulative_weather_sky(weather, steps, options);
  std::string pattern = (std::filesystem::temp_directory_path() / "skyleaf-weather-sky-XXXXXX").string();
  if (!mkdtemp(pattern.data())) throw IoError("cannot make a temporary folder for the weather sky: " + pattern);
  const std::filesystem::path dir = pattern;
  try {
    for (const std::string& f : write_cumulative_sky(cumulative, weather, steps, options, dir.string()))
      s.files.emplace_back(std::filesystem::path(f).filename().string(), read_text_file(f, "the weather sky"));
    s.source = read_sky_directory(dir.string());
  } catch (...) {
    std::filesystem::remove_all(dir);
    throw;
  }
  std::filesystem::remove_all(dir);
  s.source.origin = "weather:" + weather.source;
  return s;
}

// The steps × leaves columns of a weather run in its quantity, as WeatherSeriesWriter
// writes them into the time series.
struct SeriesCollector {
  LightQuantity quantity;
  std::size_t leaves;
  std::vector<double> area_m2;
  std::vector<double> sun, sky, ground, irradiance, par_sun, par_sky, par_ground;

  void add(const WeatherChunk& c) {
    for (std::size_t s = 0; s < c.count; ++s) {
      const std::size_t row = c.first + s;
      for (std::size_t l = 0; l < leaves; ++l) {
        const std::size_t i = s * leaves + l, o = row * leaves + l;
        sun[o] = in_quantity(quantity, c.sun_w[i], c.par[s].sun);
        sky[o] = in_quantity(quantity, c.sky_w[i], c.par[s].sky);
        ground[o] = in_quantity(quantity, c.ground_w[i], c.par[s].ground);
        irradiance[o] = area_m2[l] > 0.0 ? (sun[o] + sky[o] + ground[o]) / area_m2[l] : 0.0;
      }
      par_sun[row] = c.par[s].sun;
      par_sky[row] = c.par[s].sky;
      par_ground[row] = c.par[s].ground;
    }
  }
};

nb::dict score_weather_series(const PythonScene& scene, const WeatherArgs& a, const std::string& quantity_name,
                              int samples, const std::string& sides, const std::string& receivers) {
  ScoreSettings settings;  // the CLI's --samples, --sides and --receivers, checked as it checks them
  settings.samples = samples;
  settings.sides = sides;
  settings.receivers = receivers;
  ScoreOptions score_options = resolve_score_settings(settings);
  score_options.instances = scene.instances;
  WeatherScoreOptions options;
  options.sky = sky_options(a);
  options.quantity = parse_light_quantity(quantity_name);
  options.flux = score_options.flux;
  if (a.sun_merge) options.sun_merge_deg = *a.sun_merge;  // a weather run's own default otherwise
  (void)SunClusters(options.sun_merge_deg);                // validates the angle before any work
  const WeatherFileRequest request = file_request(a);
  const auto [from, to] = window(a);

  WeatherSeries weather;
  std::vector<std::size_t> steps;
  WeatherScore score;
  SeriesCollector c{options.quantity, 0, {}, {}, {}, {}, {}, {}, {}, {}};
  std::string summary;
  {
    nb::gil_scoped_release release;
    std::shared_lock<std::shared_mutex> lock(scene.mutex);
    const std::vector<uint8_t> receiver = plant_receivers(scene.plant, score_options);
    weather = read_weather_file(request);
    steps = weather_window(weather, from, to);
    const std::vector<LeafFlux> leaves = receiving_leaves(scene.plant.mesh, receiver);
    c.leaves = leaves.size();
    for (const LeafFlux& l : leaves) c.area_m2.push_back(l.leaf_area_m2);
    for (auto* v : {&c.sun, &c.sky, &c.ground, &c.irradiance}) v->assign(steps.size() * c.leaves, 0.0);
    for (auto* v : {&c.par_sun, &c.par_sky, &c.par_ground}) v->assign(steps.size(), 0.0);
    score = score_weather(scene.plant, receiver, weather, steps, options, [&](const WeatherChunk& k) { c.add(k); });
    summary = weather_summary_json(score, weather, options, scene.plant.plant_path);
  }

  const std::size_t n = steps.size(), leaves = c.leaves;
  WeatherStepColumns columns = weather_step_columns(weather, steps);
  std::vector<double> zenith, azimuth;
  std::vector<int64_t> placement;
  for (std::size_t i = 0; i < n; ++i) {
    const StepSky& k = score.skies[i];
    zenith.push_back(rad_to_deg(k.sun_zenith_rad));
    azimuth.push_back(rad_to_deg(k.sun_azimuth_rad));
    placement.push_back(static_cast<int64_t>(k.sun_state));
  }
  // Per leaf over the run, in the quantity (weather_leaves_csv's totals before its 1e-6).
  const bool sw = options.quantity == LightQuantity::kShortwave;
  const double per_j = options.quantity == LightQuantity::kPpfd ? kMicromolPerJoulePar : 1.0;
  std::vector<double> total_sun, total_sky, total_ground;
  std::vector<int64_t> ids, triangles, mesh, instance;
  std::vector<std::string> names;
  const SceneLayout* layout = score.layout.get();
  for (std::size_t l = 0; l < leaves; ++l) {
    total_sun.push_back((sw ? score.energy_sun_j[l] : score.par_sun_j[l]) * per_j);
    total_sky.push_back((sw ? score.energy_sky_j[l] : score.par_sky_j[l]) * per_j);
    total_ground.push_back((sw ? score.energy_ground_j[l] : score.par_ground_j[l]) * per_j);
    ids.push_back(score.leaf_ids[l]);
    names.push_back(score.leaves[l].name);
    triangles.push_back(static_cast<int64_t>(score.leaves[l].triangles));
    if (layout) {
      const ScenePart& part = layout->parts[layout->leaf_part[score.leaves[l].leaf]];
      mesh.push_back(static_cast<int64_t>(part.mesh));
      instance.push_back(static_cast<int64_t>(part.instance));
    }
  }
  nb::dict d;
  d["time_s"] = to_numpy(std::move(columns.time_s));
  d["time_bounds_s"] = to_numpy(std::move(columns.bounds_s), {n, 2});
  d["ghi_w_m2"] = to_numpy(std::move(columns.ghi_w_m2));
  d["dni_w_m2"] = to_numpy(std::move(columns.dni_w_m2));
  d["dhi_w_m2"] = to_numpy(std::move(columns.dhi_w_m2));
  d["sun_zenith_deg"] = to_numpy(std::move(zenith));
  d["sun_azimuth_deg"] = to_numpy(std::move(azimuth));
  d["sun_placement"] = to_numpy(std::move(placement));
  d["par_per_shortwave_sun"] = to_numpy(std::move(c.par_sun));
  d["par_per_shortwave_sky"] = to_numpy(std::move(c.par_sky));
  d["par_per_shortwave_ground"] = to_numpy(std::move(c.par_ground));
  d["sun"] = to_numpy(std::move(c.sun), {n, leaves});
  d["sky"] = to_numpy(std::move(c.sky), {n, leaves});
  d["ground"] = to_numpy(std::move(c.ground), {n, leaves});
  d["irradiance"] = to_numpy(std::move(c.irradiance), {n, leaves});
  d["leaf_id"] = to_numpy(std::move(ids));
  d["name"] = names;
  d["triangles"] = to_numpy(std::move(triangles));
  d["area_m2"] = to_numpy(std::move(c.area_m2));
  if (layout) {
    std::vector<std::string> mesh_names;
    for (const SceneMeshInfo& m : layout->meshes) mesh_names.push_back(m.name);
    d["mesh_names"] = mesh_names;
    d["mesh"] = to_numpy(std::move(mesh));
    d["instance"] = to_numpy(std::move(instance));
  }
  d["total_sun"] = to_numpy(std::move(total_sun));
  d["total_sky"] = to_numpy(std::move(total_sky));
  d["total_ground"] = to_numpy(std::move(total_ground));
  d["quantity"] = std::string(light_quantity_name(options.quantity));
  d["summary_json"] = summary;
  return d;
}

WeatherArgs weather_args(const std::string& path, std::optional<double> lat, std::optional<double> lon,
                         std::optional<double> elevation, const std::string& tz, const std::string& at,
                         const std::string& start, const std::string& end, bool skip_missing,
                         std::optional<double> interval_s, std::optional<std::string> interval_label,
                         std::optional<std::string> decomposition, std::optional<int> year,
                         std::optional<std::string> model, std::optional<int> lights, std::optional<double> albedo,
                         std::optional<std::string> ground, std::optional<double> sun_merge) {
  return WeatherArgs{path, lat, lon, elevation, tz, at, start, end, skip_missing, interval_s, std::move(interval_label),
                     std::move(decomposition), year, std::move(model), std::move(ground), lights, albedo, sun_merge};
}

}  // namespace

void bind_weather(nb::module_& m) {
  // The checks of skyleaf.sky()'s arguments against a weather file, on the CLI flags
  // those arguments stand for (python/skyleaf/_weather.py maps them).
  m.def("refuse_flags_weather_gives", [](const std::vector<std::string>& given) { refuse_flags_weather_gives(given); },
        nb::arg("given"));
  m.def("refuse_weather_only_flags", [](const std::vector<std::string>& given) { refuse_weather_only_flags(given); },
        nb::arg("given"));
  // The weather keywords, shared by both functions (None: not given).
#define SKYLEAF_WEATHER_ARGS                                                                                  \
  nb::arg("weather"), nb::arg("lat").none(), nb::arg("lon").none(), nb::arg("elevation").none(), nb::arg("tz"), \
      nb::arg("at"), nb::arg("start"), nb::arg("end"), nb::arg("skip_missing"), nb::arg("interval").none(),     \
      nb::arg("interval_label").none(), nb::arg("decomposition").none(), nb::arg("year").none(),               \
      nb::arg("model").none(), nb::arg("lights").none(), nb::arg("albedo").none(), nb::arg("ground").none(),   \
      nb::arg("sun_merge").none()
  m.def("weather_sky",
        [](const std::string& path, std::optional<double> lat, std::optional<double> lon,
           std::optional<double> elevation, const std::string& tz, const std::string& at, const std::string& start,
           const std::string& end, bool skip_missing, std::optional<double> interval_s,
           std::optional<std::string> interval_label, std::optional<std::string> decomposition,
           std::optional<int> year, std::optional<std::string> model, std::optional<int> lights,
           std::optional<double> albedo, std::optional<std::string> ground, std::optional<double> sun_merge) {
          return weather_sky(weather_args(path, lat, lon, elevation, tz, at, start, end, skip_missing, interval_s,
                                          interval_label, decomposition, year, model, lights, albedo, ground,
                                          sun_merge));
        },
        SKYLEAF_WEATHER_ARGS);
  m.def("score_weather",
        [](const PythonScene& scene, const std::string& path, std::optional<double> lat, std::optional<double> lon,
           std::optional<double> elevation, const std::string& tz, const std::string& at, const std::string& start,
           const std::string& end, bool skip_missing, std::optional<double> interval_s,
           std::optional<std::string> interval_label, std::optional<std::string> decomposition,
           std::optional<int> year, std::optional<std::string> model, std::optional<int> lights,
           std::optional<double> albedo, std::optional<std::string> ground, std::optional<double> sun_merge,
           const std::string& quantity, int samples, const std::string& sides, const std::string& receivers) {
          return score_weather_series(scene,
                                      weather_args(path, lat, lon, elevation, tz, at, start, end, skip_missing,
                                                   interval_s, interval_label, decomposition, year, model, lights,
                                                   albedo, ground, sun_merge),
                                      quantity, samples, sides, receivers);
        },
        nb::arg("scene"), SKYLEAF_WEATHER_ARGS, nb::arg("quantity"), nb::arg("samples"), nb::arg("sides"),
        nb::arg("receivers"));
#undef SKYLEAF_WEATHER_ARGS
}

}  // namespace skyleaf::python
