#include "score_flags.h"

#include <skyleaf/core/error.h>

#include <filesystem>

namespace skyleaf::cli {

void add_score_flags(CLI::App& app, ScoreFlags& f) {
  const std::string scoring = "Scoring";
  app.add_option("--samples,-m", f.samples, "sample points per triangle: 1 (centroid), 4, 9, 16, …")->group(scoring);
  app.add_option("--penumbra", f.penumbra,
                 "adaptive penumbra sampling: 4 points per triangle and light, MAX (a square, e.g. 16) where they "
                 "disagree (docs/penumbra.md)")
      ->group(scoring);
  app.add_option("--sides", f.sides, "two (default: both faces receive, reported apart) or front")->group(scoring);
  app.add_option("--receivers", f.receivers, "regular expression a leaf's whole name must match to receive (default all)")
      ->group(scoring);
  app.add_option("--refine", f.refine, "refine the sky per receiver to this relative tolerance, e.g. 0.01 (sky p ≥ 64)")
      ->group(scoring);
  const std::string mesh = "Mesh";
  app.add_option("--up", f.up, "the file's up axis: z (default) or y")->group(mesh);
  app.add_option("--unit", f.unit, "the file's length unit: m (default), cm or mm")->group(mesh);
  app.add_option("--north-deg", f.north_deg, "the azimuth the file's north axis points to, degrees clockwise")
      ->group(mesh);
}

void add_periodic_flags(CLI::App& app, ScoreFlags& f) {
  const std::string scoring = "Scoring";
  app.add_flag("--periodic", f.periodic, "score the plant as one tile of an infinite field (docs/canopy.md)")
      ->group(scoring);
  app.add_option("--plot", f.plot, "the periodic tile's size X,Y in metres (default the mesh's x/y bounds)")
      ->group(scoring);
}

ScoreOptions resolve_score_flags(const ScoreFlags& f) { return resolve_score_settings(f); }

void require_plant_files(const std::vector<std::string>& plants) {
  for (const std::string& p : plants)
    if (!std::filesystem::is_regular_file(p)) throw InputError("plant file '" + p + "' does not exist");
}

}  // namespace skyleaf::cli
