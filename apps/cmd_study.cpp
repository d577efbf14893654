// `skyleaf study`: the speed/accuracy trade of one plant under one sky — every
// (p, m, n) of a grid and the uniform baselines against the Monte Carlo reference.
#include "commands.h"
#include "picture_flag.h"
#include "score_flags.h"
#include "sky_options.h"

#include <skyleaf/core/error.h>
#include <skyleaf/study/tradeoff_output.h>

#include <cstdio>
#include <filesystem>
#include <memory>

namespace skyleaf::cli {
namespace {

struct StudyArgs {
  std::string plant;
  SkyFlags sky;
  ScoreFlags scoring;
  TradeoffOptions study;
  std::string label;
  double reference_se_pct = 0.05;
  std::vector<double> tolerances_pct;
  std::string output = "skyleaf-study";
  std::string format;
  bool quiet = false;
};

void run_study(StudyArgs a, std::ostream& out, std::ostream& err) {
  const PictureFormat format = choose_picture_format(a.format, "");
  resolve_sky_flags(a.sky, a.study.conditions, a.study.discretize);
  a.study.sky_label = a.label.empty() ? a.sky.model : a.label;
  a.study.reference.target_relative_se = a.reference_se_pct / 100.0;
  if (a.scoring.penumbra)
    throw InputError("skyleaf study takes --grid-penumbra M,… (points of their own), not --penumbra");
  for (double t : a.tolerances_pct) a.study.tolerances.push_back(t / 100.0);
  validate(a.study);
  const ScoreOptions score = resolve_score_flags(a.scoring);
  require_plant_files({a.plant});
  if (!a.quiet) err << "skyleaf study: " << a.plant << ": reference, then " << a.study.lights.size() << " × "
                    << a.study.samples.size() << " grid points …\n";
  const TradeoffStudy s = run_tradeoff_study(a.plant, score, a.study);
  const std::string stem = std::filesystem::path(a.plant).stem().string();
  const std::vector<std::string> files = write_tradeoff_outputs(s, a.output, stem, format);
  if (a.quiet) return;
  out << "skyleaf study: " << a.plant << " under " << s.sky_label << ": " << s.leaves << " leaves, reference "
      << s.reference.rays << " rays in " << s.reference_seconds << " s\n";
  for (const TradeoffPoint& p : s.points) {
    char line[200];
    std::snprintf(line, sizeof line, "  %-34s %8.3f s  median %7.3f %%  p95 %7.3f %%  total %+7.3f %%%s\n",
                  p.label.c_str(), p.seconds(), 100 * p.error.median, 100 * p.error.p95, 100 * p.error.total,
                  p.pareto_median || p.pareto_p95 ? "  (front)" : "");
    out << line;
  }
  for (const std::string& f : files) out << "  wrote " << f << "\n";
}

}  // namespace

void add_study_command(CLI::App& app, Command& command) {
  auto args = std::make_shared<StudyArgs>();
  CLI::App* sub = app.add_subcommand(
      "study", "measure the speed/accuracy trade of p, m and n on a plant against the Monte Carlo reference");
  sub->add_option("plant", args->plant, "plant mesh (.obj, .ply)")->required();
  add_sky_flags(*sub, args->sky);
  const std::string grid = "Study";
  TradeoffOptions& o = args->study;
  sub->add_option("--grid-lights", o.lights, "p of the grid (default 16 64 256 1024 4096 16384)")
      ->delimiter(',')
      ->group(grid);
  sub->add_option("--grid-samples", o.samples, "m of the grid (default 1 4 16)")->delimiter(',')->group(grid);
  sub->add_option("--grid-steps", o.steps, "n of the time-step sweep, a span only (default 10 30 100 300 1000)")
      ->delimiter(',')
      ->group(grid);
  sub->add_option("--step-lights", o.step_lights, "p at which n is swept (default 256)")->delimiter(',')->group(grid);
  sub->add_option("--max-rays-per-triangle", o.max_rays_per_triangle,
                  "leave out grid points with p·m above this (default 16384)")
      ->group(grid);
  sub->add_option("--baseline,-b", o.baselines, "baseline skies as points (default uniform:9 uniform:32; 'none')")
      ->delimiter(',')
      ->group(grid);
  sub->add_option("--leaf-sample", o.leaf_sample, "score only this many random receiving leaves (0: all)")->group(grid);
  sub->add_option("--leaf-seed", o.leaf_seed, "seed of --leaf-sample")->group(grid);
  sub->add_option("--reference-se", args->reference_se_pct,
                  "per-leaf relative standard error the reference must reach, percent (default 0.05)")
      ->group(grid);
  sub->add_option("--reference-steps", o.reference_steps, "sun-path instants of the reference (default 3000)")
      ->group(grid);
  sub->add_option("--grid-penumbra", o.penumbra, "M of adaptive penumbra points at each p of the grid (default none)")
      ->delimiter(',')
      ->group(grid);
  sub->add_option("--tolerances", args->tolerances_pct,
                  "score the choices of `score --tolerance PCT` (fixed m, and with --penumbra) as points, e.g. 1")
      ->delimiter(',')
      ->group(grid);
  sub->add_option("--tolerance-penumbra", o.tolerance_penumbra,
                  "the --penumbra MAX of the --tolerances points (default 256; 0: today's choice only)")
      ->group(grid);
  sub->add_option("--label", args->label, "the sky's name in the outputs (default: the model)")->group(grid);
  sub->add_option("-o,--output", args->output, "output directory (default skyleaf-study)");
  add_score_flags(*sub, args->scoring);
  add_picture_format_flag(*sub, args->format, "Options");
  sub->add_flag("--quiet,-q", args->quiet, "print nothing but errors");
  sub->callback([args, &command] {
    if (args->study.baselines.size() == 1 && args->study.baselines[0] == "none") args->study.baselines.clear();
    command.action = [args](std::ostream& out, std::ostream& err) { run_study(*args, out, err); };
  });
}

}  // namespace skyleaf::cli
