// `skyleaf compare`: a plant scored under a real sky and under the simplified skies
// plant models use (uniform:N, turtle:16/46), leaf by leaf.
#include "commands.h"
#include "picture_flag.h"
#include "progress.h"
#include "score_flags.h"
#include "sky_options.h"

#include <skyleaf/score/compare_output.h>
#include <skyleaf/core/error.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>

namespace skyleaf::cli {
namespace {

struct CompareArgs {
  std::vector<std::string> plants;
  std::string sky_dir;
  SkyFlags sky;
  std::vector<std::string> baselines;
  bool keep_sun = false;
  bool global = false;
  std::string output = "skyleaf-out";
  ScoreFlags scoring;
  std::string format;
  bool quiet = false;
};

// The two layouts the issue names, when none is given.
const char* const kDefaultBaselines[] = {"uniform:9", "uniform:32"};


std::string percent(double v, bool sign = false) {
  if (!std::isfinite(v)) return "n/a";
  char buf[32];
  std::snprintf(buf, sizeof buf, sign ? "%+.1f %%" : "%.1f %%", 100.0 * v);
  return buf;
}

void run_compare(const CompareArgs& a, const CLI::App& app, std::ostream& out, std::ostream& err) {
  // Everything the user typed is checked before the sky is computed or a file written.
  CompareOptions options;
  const PictureFormat format = choose_picture_format(a.format, "");
  for (const std::string& b : a.baselines) options.baselines.push_back(parse_baseline(b));
  if (a.baselines.empty())
    for (const char* b : kDefaultBaselines) options.baselines.push_back(parse_baseline(b));
  options.basis = a.keep_sun ? CompareBasis::kKeepSun : a.global ? CompareBasis::kGlobal : CompareBasis::kDiffuseOnly;
  validate(options);
  options.score = resolve_score_flags(a.scoring);
  require_plant_files(a.plants);

  const SkySource sky = sky_from_flags(a.sky_dir, a.sky, app);

  for (const std::string& plant : a.plants) {
    Progress progress(err, a.quiet, std::filesystem::path(plant).filename().string());
    const PlantComparison c =
        compare_plant(plant, sky, options, [&](std::size_t d, std::size_t t) { progress(d, t); });
    const std::string stem = std::filesystem::path(plant).stem().string();
    const std::vector<std::string> files = write_compare_outputs(c, sky, options, a.output, stem, format);
    if (a.quiet) continue;
    out << "skyleaf compare: " << plant << ": " << c.reference.size() << " receiving leaves, basis "
        << compare_basis_name(c.basis) << " (" << compare_basis_description(c.basis) << ")\n";
    for (const BaselineComparison& b : c.baselines) {
      const LeafComparisonStats& s = b.stats;
      out << "  " << b.spec.label() << ": total " << percent(s.total_relative_difference, true) << ", per leaf |rel| median "
          << percent(s.median_abs_relative) << ", 95th " << percent(s.p95_abs_relative) << ", max "
          << percent(s.max_abs_relative) << "; Spearman " << s.spearman << ", top-" << s.top_k << " overlap "
          << percent(s.top_overlap) << "\n";
    }
    for (const std::string& f : files) out << "  wrote " << f << "\n";
  }
}

}  // namespace

void add_compare_command(CLI::App& app, Command& command) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* sub = app.add_subcommand(
      "compare", "score plants under a real sky and under uniform/turtle baseline skies, leaf by leaf");
  sub->add_option("plants", args->plants, "plant meshes (.obj, .ply)")->required();
  sub->add_option("--sky", args->sky_dir, "a directory written by 'skyleaf sky' (otherwise the sky flags below)");
  add_sky_flags(*sub, args->sky);
  const std::string comparison = "Comparison";
  sub->add_option("--baseline,-b", args->baselines,
                  "baseline sky, repeatable: uniform:N (N equal lights, skyleaf's reconstruction), turtle:16, "
                  "turtle:46 (CARIBU; add :uoc for uniform-overcast weights) (default: uniform:9 and uniform:32)")
      ->group(comparison);
  auto* keep = sub->add_flag("--keep-sun", args->keep_sun,
                             "both skies carry the reference's sun and ground lights: only the diffuse part differs")
                   ->group(comparison);
  sub->add_flag("--global", args->global,
                "the baseline replaces the sun too, carrying the global horizontal irradiance (default: diffuse "
                "light only on both sides)")
      ->group(comparison)
      ->excludes(keep);
  sub->add_option("-o,--output", args->output, "output directory (default skyleaf-out)");
  add_score_flags(*sub, args->scoring);
  add_picture_format_flag(*sub, args->format, "Options");
  sub->add_flag("--quiet,-q", args->quiet, "print nothing but errors");
  sub->callback([args, sub, &command] {
    command.action = [args, sub](std::ostream& out, std::ostream& err) { run_compare(*args, *sub, out, err); };
  });
}

}  // namespace skyleaf::cli
