#include "score_flags.h"

#include <skyleaf/core/error.h>
#include <skyleaf/trace/periodic_tile.h>
#include <skyleaf/trace/triangle_samples.h>

#include <cmath>
#include <filesystem>

namespace skyleaf::cli {

void add_score_flags(CLI::App& app, ScoreFlags& f) {
  const std::string scoring = "Scoring";
  app.add_option("--samples,-m", f.samples, "sample points per triangle: 1 (centroid), 4, 9, 16, …")->group(scoring);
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

ScoreOptions resolve_score_flags(const ScoreFlags& f) {
  ScoreOptions o;
  if (f.up != "z" && f.up != "y") throw InputError("--up '" + f.up + "' must be z or y");
  o.load.up = f.up == "z" ? MeshLoadOptions::Up::kZ : MeshLoadOptions::Up::kY;
  o.load.unit_to_m = parse_unit(f.unit);
  if (!std::isfinite(f.north_deg)) throw InputError("--north-deg must be a number");
  o.load.north_deg = f.north_deg;
  if (!is_valid_sample_count(f.samples))
    throw InputError("--samples " + std::to_string(f.samples) +
                     " is not a square number in [1, 1024] (1, 4, 9, 16, 25, …): samples stratify the triangle in k² parts");
  o.flux.samples = f.samples;
  if (f.sides != "two" && f.sides != "front") throw InputError("--sides '" + f.sides + "' must be two or front");
  o.flux.sides = f.sides == "two" ? Sides::kTwo : Sides::kFront;
  o.receivers = f.receivers;
  if (f.refine) {
    if (!(std::isfinite(*f.refine) && *f.refine >= 0.0 && *f.refine <= 1.0))
      throw InputError("--refine " + std::to_string(*f.refine) + " must be a relative tolerance in [0, 1], e.g. 0.01");
    o.refine = RefineOptions{};
    o.refine->tolerance = *f.refine;
  }
  if (f.plot && !f.periodic) throw InputError("--plot X,Y sizes the tile of --periodic: give --periodic too");
  if (f.periodic) {
    o.periodic = PeriodicOptions{};
    if (f.plot) o.periodic->plot = parse_plot_size(*f.plot);
  }
  return o;
}

void require_plant_files(const std::vector<std::string>& plants) {
  for (const std::string& p : plants)
    if (!std::filesystem::is_regular_file(p)) throw InputError("plant file '" + p + "' does not exist");
}

}  // namespace skyleaf::cli
