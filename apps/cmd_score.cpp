// `skyleaf score`: plants and a sky in; per-triangle and per-leaf light out.
#include "caribu_flags.h"
#include "commands.h"
#include "ground_flags.h"
#include "picture_flag.h"
#include "progress.h"
#include "scatter_flags.h"
#include "score_flags.h"
#include "sky_options.h"
#include "weather_run.h"

#include <skyleaf/caribu/can_reader.h>
#include <skyleaf/core/atomic_file.h>
#include <skyleaf/core/error.h>
#include <skyleaf/score/scene_score.h>
#include <skyleaf/score/score_output.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>

namespace skyleaf::cli {
namespace {

struct ScoreArgs {
  std::vector<std::string> plants;
  std::string sky_dir;
  SkyFlags sky;
  std::string output = "skyleaf-out";
  ScoreFlags scoring;
  std::optional<std::string> render;
  std::string view = "az=135,el=30";
  std::string format;
  bool quiet = false;
  std::optional<double> tolerance_pct;
  WeatherFlags weather;
  std::string scene;      ///< --scene FILE (docs/scene.md), in place of plant files
  std::string instances;  ///< --instances LIST: the copies of the scene that receive
  std::string sensors;    ///< --sensors FILE: virtual sensors (docs/sensors.md)
  std::vector<std::string> fisheye;  ///< --fisheye NAME,…: gap-fraction views of those sensors
  int fisheye_size_px = 512;         ///< --fisheye-size N
  GroundFlags ground;     ///< --ground-plane [Z] (docs/ground.md)
  CaribuFlags caribu;     ///< --light, --pattern (docs/caribu.md)
  ScatterFlags scatter;   ///< --optics FILE, --bounces, --scatter-tol, --scatter-rays
};

// --scene takes the place of the plant files; each mesh's frame is set in the scene file.
void check_scene_flags(const ScoreArgs& a, const CLI::App& app) {
  if (a.scene.empty()) {
    if (a.plants.empty()) throw InputError("give plant files or --scene FILE");
    if (!a.instances.empty()) throw InputError("--instances selects copies of a scene: it needs --scene FILE");
    return;
  }
  if (!a.plants.empty()) throw InputError("--scene FILE replaces the plant files: give one or the other");
  for (const char* flag : {"--up", "--unit", "--north-deg"})
    if (app.count(flag) > 0)
      throw InputError(std::string(flag) + " does not go with --scene: set up and unit per mesh in the scene file");
}

// --tolerance: the error model (error_model.h) picks p, m and n for each plant, so the
// flags it sets may not be given and the sky cannot come from a directory.
void check_tolerance_flags(const ScoreArgs& a, const CLI::App& app) {
  if (!a.sky_dir.empty())
    throw InputError("--tolerance picks the sky's lights and steps itself: give the sky flags, not --sky DIR");
  for (const char* flag : {"--lights", "--steps", "--samples"})
    if (app.count(flag) > 0)
      throw InputError(std::string("--tolerance picks ") + flag + " itself: give one or the other");
  const double t = *a.tolerance_pct;
  if (!(t > 0.0 && t <= 100.0)) throw InputError("--tolerance " + std::to_string(t) + " is outside (0, 100] %");
}

// The skies of a --tolerance run, one per (p, n) the plants need.
class ToleranceSkies {
 public:
  ToleranceSkies(const ScoreArgs& a, const CLI::App& app) : args_(a), app_(app) {
    SkyConditions conditions;
    DiscretizeOptions discretize;
    resolve_sky_flags(a.sky, conditions, discretize);
    share_ = sky_share(conditions, discretize);
  }
  DiscretizationChoice choose(const Mesh& mesh, const std::vector<uint8_t>& receiver) const {
    SkyShare share = share_;
    share.triangles_per_leaf = triangles_per_leaf(mesh, receiver);
    if (args_.scoring.penumbra) {  // adaptive penumbrae with a per-leaf budget may be chosen
      share.leaf_triangles = leaf_triangle_counts(mesh, receiver);
      share.penumbra_cap = *args_.scoring.penumbra;
    }
    DiscretizationChoice c = choose_discretization(fitted_error_model(), share, *args_.tolerance_pct / 100.0);
    c.caveats = tolerance_caveats(share, mesh, receiver);
    return c;
  }
  const SkySource& sky(const DiscretizationChoice& c) {
    const std::pair<int, int> key{c.lights, c.steps};
    auto it = skies_.find(key);
    if (it != skies_.end()) return it->second;
    SkyFlags flags = args_.sky;
    flags.discretize.lights = c.lights;
    if (c.steps > 0) flags.steps = c.steps;
    return skies_.emplace(key, sky_from_flags("", flags, app_)).first->second;
  }

 private:
  const ScoreArgs& args_;
  const CLI::App& app_;
  SkyShare share_;
  std::map<std::pair<int, int>, SkySource> skies_;
};

// --fisheye NAME,… takes point sensors of --sensors FILE; checked before any work.
void check_fisheye_flags(const ScoreArgs& a, const CLI::App& app, ScoreOptions& options) {
  if (app.count("--fisheye") == 0) {
    if (app.count("--fisheye-size") > 0) throw InputError("--fisheye-size needs --fisheye NAME[,NAME...]");
    return;
  }
  if (!options.sensors) throw InputError("--fisheye names sensors of a sensor file: it needs --sensors FILE");
  const FisheyeRequest request{a.fisheye, a.fisheye_size_px};
  check_fisheye_request(request, options.sensors->sensors, a.sensors);
  options.sensors->fisheye = request;
}

std::string penumbra_words(const DiscretizationChoice& c) {
  if (c.penumbra_max == 0) return "";
  const std::string head = "; --penumbra " + std::to_string(c.penumbra_max);
  const std::string thinning = "; sky faces thinned on leaves of " +
                               std::to_string(static_cast<int>(4 * kThinTrianglesPerFace)) +
                               " triangles or more (docs/penumbra.md)";
  if (!(c.centroid_from_triangles < 1e15)) return head + " on every leaf" + thinning;
  return head + " on leaves under " + std::to_string(static_cast<long long>(std::ceil(c.centroid_from_triangles))) +
         " triangles, centroids on the others" + thinning;
}

void print_choice(std::ostream& out, const std::string& plant, const DiscretizationChoice& c) {
  out << "skyleaf score: " << plant << ": --tolerance " << 100.0 * c.tolerance
      << " % (p95 per leaf, discretization only): p = " << c.lights << ", m = " << c.samples;
  if (c.steps > 0) out << ", n = " << c.steps;
  out << " (" << c.share.triangles_per_leaf << " triangles per leaf); estimated median " << 100.0 * c.estimate.median
      << " %, p95 " << 100.0 * c.estimate.p95 << " %"
      << penumbra_words(c)
      << (c.met ? "" : " (the finest choice: the tolerance is not met)")
      << "\n";
  for (const std::string& caveat : c.caveats) out << "skyleaf score: " << plant << ": --tolerance may not hold: " << caveat << "\n";
}

void run_score(const ScoreArgs& a, const CLI::App& app, std::ostream& out, std::ostream& err) {
  const std::optional<GroundPlaneOptions> ground_plane = resolve_ground_flags(a.ground, app);  // it may hold the plant
  check_scene_flags(a, app);
  if (!a.weather.file.empty()) {
    if (!a.caribu.light.empty() || !a.caribu.pattern.empty())
      throw InputError("--light and --pattern do not go with --weather: the weather file gives the sky");
    require_plant_files(a.plants);
    if (!a.sky_dir.empty()) throw InputError("--sky does not go with --weather: the weather file gives the sky");
    if (app.count("--fisheye") > 0) throw InputError("--fisheye does not go with --weather yet: score a fixed sky (--sky or sky flags)");
    if (a.ground.plane) throw InputError("--ground-plane does not go with --weather yet: score a fixed sky (--sky or sky flags)");
    std::optional<ScatterSettings> scatter = resolve_scatter_flags(a.scatter, app);  // read before any work
    if (scatter) check_scatter_knobs(*scatter);
    run_weather_score({a.plants, a.scene, a.instances, a.sensors, scatter}, a.weather, a.sky, a.scoring, a.output,
                      a.quiet, app, out);
    return;
  }
  refuse_weather_only_flags(app);
  ScoreOptions options = resolve_score_flags(a.scoring);
  resolve_caribu_flags(a.caribu, a.plants, app, options);
  options.instances = a.instances;
  options.ground_plane = ground_plane;
  options.scatter = resolve_scatter_flags(a.scatter, app);  // the optics file read before any work
  if (!a.sensors.empty()) options.sensors = SensorInput{a.sensors, read_sensor_file(a.sensors), {}};  // before any work
  check_fisheye_flags(a, app, options);
  if (a.tolerance_pct) check_tolerance_flags(a, app);
  const PlantView view = parse_plant_view(a.view);
  const PictureFormat format = choose_picture_format(a.format, a.render ? *a.render : "");
  require_plant_files(a.plants);
  const std::vector<std::string> inputs = a.scene.empty() ? a.plants : std::vector<std::string>{a.scene};
  if (a.render && !a.render->empty() && a.plants.size() > 1)
    throw InputError("--render PATH names one picture; with several plants give --render alone (OUT/<stem>.png)");

  std::optional<SkySource> fixed_sky;
  std::optional<ToleranceSkies> tolerance_skies;
  if (a.tolerance_pct) tolerance_skies.emplace(a, app);
  else fixed_sky = a.caribu.light.empty() ? sky_from_flags(a.sky_dir, a.sky, app) : *caribu_sky(a.caribu);
  check_output_directory(a.output);  // before the scoring, which may take hours

  for (const std::string& plant : inputs) {
    Progress progress(err, a.quiet, std::filesystem::path(plant).filename().string());
    const FluxProgress on_progress = [&](std::size_t d, std::size_t t) { progress(d, t); };
    ScoreOptions plant_options = options;
    const SkySource* sky = fixed_sky ? &*fixed_sky : nullptr;
    PlantScore score;
    if (!tolerance_skies) {
      if (!a.scene.empty()) score = score_scene(plant, *sky, options, on_progress);
      else if (is_can_file(plant)) score = score_can_plant(plant, *sky, options, on_progress);
      else score = score_plant(plant, *sky, options, on_progress);
    } else {
      PreparedPlant prepared = !a.scene.empty()      ? load_scene_plant(plant, options)
                               : is_can_file(plant) ? load_can_plant(plant, options.load)
                                                    : load_plant(plant, options.load);
      const std::vector<uint8_t> receiver = plant_receivers(prepared, options);
      const DiscretizationChoice c = tolerance_skies->choose(prepared.mesh, receiver);
      plant_options.flux.samples = c.samples;
      plant_options.flux.penumbra_max = c.penumbra_max;
      if (c.penumbra_max > 0) {
        plant_options.flux.penumbra_centroid = penumbra_centroid_triangles(prepared.mesh, receiver, c);
        plant_options.flux.sky_thinning_log4 = sky_thinning_triangles(prepared.mesh, receiver, c);
      }
      plant_options.choice = c;
      if (!a.quiet) print_choice(out, plant, c);
      sky = &tolerance_skies->sky(c);
      build_scene(prepared, plant_options.periodic);
      score = trace_plant(prepared, receiver, *sky, plant_options, on_progress);
    }
    ScoreOutputOptions o;
    o.out_dir = a.output;
    o.stem = std::filesystem::path(plant).stem().string();
    o.view = view;
    o.render_format = format;
    if (a.render)
      o.render = a.render->empty()
                     ? (std::filesystem::path(a.output) / (o.stem + "." + picture_extension(format))).string()
                     : *a.render;
    const std::vector<std::string> files = write_score_outputs(score, *sky, plant_options, o);
    if (a.quiet) continue;
    const MeshLoadReport& r = score.report;
    double total = 0.0;
    for (const LeafFlux& l : score.leaves) total += l.flux_w;
    out << "skyleaf score: " << plant << ": " << r.faces_in_file << " faces in the file, " << r.faces_scored
        << " scored, " << (r.faces_in_file - r.faces_scored) << " skipped; " << score.mesh.triangle_count()
        << " triangles, " << score.leaves.size() << " receiving leaves (" << r.leaf_source << "); "
        << score.flux.rays << " rays in " << score.seconds.trace << " s\n"
        << "  intercepted " << total << (sky->relative ? " Lz sr m2" : " W") << " under " << sky->lights.size()
        << " lights\n";
    if (score.scatter)
      for (const BandTransport& b : score.scatter->bands)
        out << "  " << b.band << ": absorbed by the leaves " << b.energy.absorbed_leaves_w << " W of "
            << b.energy.incident_w << " W incident, " << b.bounces.size() << " bounces"
            << (b.converged ? "" : " (not converged)") << ", balance error " << b.energy.balance_error() << "\n";
    for (const std::string& f : files) out << "  wrote " << f << "\n";
  }
}

}  // namespace

void add_score_command(CLI::App& app, Command& command) {
  auto args = std::make_shared<ScoreArgs>();
  CLI::App* sub = app.add_subcommand("score", "score plants: per-triangle and per-leaf light under a sky");
  sub->add_option("plants", args->plants, "plant meshes (.obj, .ply, or CARIBU .can)");
  sub->add_option("--scene", args->scene, "a scene of many meshes and instances, .json or .csv (docs/scene.md)");
  sub->add_option("--instances", args->instances, "scene copies that receive, 0-based: e.g. 3-5,8 (default all)")
      ->group("Scoring");
  sub->add_option("--sensors", args->sensors,
                  "virtual sensors, CSV of points and bars (docs/sensors.md): OUT/<stem>.sensors.csv")
      ->group("Scoring");
  sub->add_option("--fisheye", args->fisheye,
                  "gap-fraction fisheye views from these point sensors of --sensors, looking up (docs/sensors.md): "
                  "OUT/<stem>.fisheye.<sensor>.exr|png, OUT/<stem>.fisheye.csv")
      ->delimiter(',')
      ->group("Scoring");
  sub->add_option("--fisheye-size", args->fisheye_size_px, "side of the fisheye views, pixels (default 512)")
      ->group("Scoring");
  sub->add_option("--sky", args->sky_dir, "a directory written by 'skyleaf sky' (otherwise the sky flags below)");
  add_sky_flags(*sub, args->sky);
  add_weather_flags(*sub, args->weather);
  sub->add_option("-o,--output", args->output, "output directory (default skyleaf-out)");
  add_score_flags(*sub, args->scoring);
  add_periodic_flags(*sub, args->scoring);
  add_ground_flags(*sub, args->ground);
  add_caribu_flags(*sub, args->caribu);
  add_scatter_flags(*sub, args->scatter);
  const std::string picture = "Picture";
  sub->add_option("--render", args->render,
                  "write a false-colour picture by irradiance (no value: OUT/<stem>.png, or .svg/.pdf by --format)")
      ->expected(0, 1)
      ->group(picture);
  sub->add_option("--view", args->view, "az=DEG,el=DEG, or top, north, south, east, west")->group(picture);
  add_picture_format_flag(*sub, args->format, picture);
  sub->add_option("--tolerance", args->tolerance_pct,
                  "pick p, m and n for this 95th-percentile per-leaf error, percent (docs/speed_accuracy.md)")
      ->group("Scoring");
  sub->add_flag("--quiet,-q", args->quiet, "print nothing but errors");
  sub->callback([args, sub, &command] {
    command.action = [args, sub](std::ostream& out, std::ostream& err) { run_score(*args, *sub, out, err); };
  });
}

}  // namespace skyleaf::cli
