// `skyleaf score`: plants and a sky in; per-triangle and per-leaf light out.
#include "commands.h"
#include "progress.h"
#include "score_flags.h"
#include "sky_options.h"

#include <skyleaf/atomic_file.h>
#include <skyleaf/error.h>
#include <skyleaf/score_output.h>

#include <chrono>
#include <filesystem>
#include <memory>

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
  bool quiet = false;
};


void run_score(const ScoreArgs& a, const CLI::App& app, std::ostream& out, std::ostream& err) {
  const ScoreOptions options = resolve_score_flags(a.scoring);
  const PlantView view = parse_plant_view(a.view);
  require_plant_files(a.plants);
  if (a.render && !a.render->empty() && a.plants.size() > 1)
    throw InputError("--render PATH names one picture; with several plants give --render alone (OUT/<stem>.png)");

  const SkySource sky = sky_from_flags(a.sky_dir, a.sky, app);
  check_output_directory(a.output);  // before the scoring, which may take hours

  for (const std::string& plant : a.plants) {
    Progress progress(err, a.quiet, std::filesystem::path(plant).filename().string());
    const PlantScore score = score_plant(plant, sky, options, [&](std::size_t d, std::size_t t) { progress(d, t); });
    ScoreOutputOptions o;
    o.out_dir = a.output;
    o.stem = std::filesystem::path(plant).stem().string();
    o.view = view;
    if (a.render) o.render = a.render->empty() ? (std::filesystem::path(a.output) / (o.stem + ".png")).string() : *a.render;
    const std::vector<std::string> files = write_score_outputs(score, sky, options, o);
    if (a.quiet) continue;
    const MeshLoadReport& r = score.report;
    double total = 0.0;
    for (const LeafFlux& l : score.leaves) total += l.flux_w;
    out << "skyleaf score: " << plant << ": " << r.faces_in_file << " faces in the file, " << r.faces_scored
        << " scored, " << (r.faces_in_file - r.faces_scored) << " skipped; " << score.mesh.triangle_count()
        << " triangles, " << score.leaves.size() << " receiving leaves (" << r.leaf_source << "); "
        << score.flux.rays << " rays in " << score.seconds.trace << " s\n"
        << "  intercepted " << total << (sky.relative ? " Lz sr m2" : " W") << " under " << sky.lights.size()
        << " lights\n";
    for (const std::string& f : files) out << "  wrote " << f << "\n";
  }
}

}  // namespace

void add_score_command(CLI::App& app, Command& command) {
  auto args = std::make_shared<ScoreArgs>();
  CLI::App* sub = app.add_subcommand("score", "score plants: per-triangle and per-leaf light under a sky");
  sub->add_option("plants", args->plants, "plant meshes (.obj, .ply)")->required();
  sub->add_option("--sky", args->sky_dir, "a directory written by 'skyleaf sky' (otherwise the sky flags below)");
  add_sky_flags(*sub, args->sky);
  sub->add_option("-o,--output", args->output, "output directory (default skyleaf-out)");
  add_score_flags(*sub, args->scoring);
  const std::string picture = "Picture";
  sub->add_option("--render", args->render, "write a false-colour PNG by irradiance (no value: OUT/<stem>.png)")
      ->expected(0, 1)
      ->group(picture);
  sub->add_option("--view", args->view, "az=DEG,el=DEG, or top, north, south, east, west")->group(picture);
  sub->add_flag("--quiet,-q", args->quiet, "print nothing but errors");
  sub->callback([args, sub, &command] {
    command.action = [args, sub](std::ostream& out, std::ostream& err) { run_score(*args, *sub, out, err); };
  });
}

}  // namespace skyleaf::cli
