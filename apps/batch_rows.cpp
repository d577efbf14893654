#include "batch_rows.h"

#include "picture_flag.h"
#include "scatter_flags.h"
#include "score_flags.h"
#include "sky_options.h"
#include "weather_run.h"

#include <skyleaf/core/error.h>
#include <skyleaf/report/plant_render.h>

#include <CLI/CLI.hpp>

#include <algorithm>

namespace skyleaf::cli {
namespace {

struct RowFlags {
  std::string sky_dir;
  SkyFlags sky;
  ScoreFlags scoring;
  WeatherFlags weather;
  ScatterFlags scatter;
  bool render = false;
  std::string view = "az=135,el=30";
  std::string format;
};

// The options of a row, as `skyleaf score` registers them (less the plants, the output
// and the picture, which the batch decides).
void add_row_flags(CLI::App& app, RowFlags& f) {
  app.set_help_flag();
  app.add_option("--sky", f.sky_dir, "a directory written by 'skyleaf sky'");
  add_sky_flags(app, f.sky);
  add_score_flags(app, f.scoring);
  add_periodic_flags(app, f.scoring);
  add_weather_flags(app, f.weather);
  add_scatter_flags(app, f.scatter);
  // A row's picture has one place, OUT/rows/<id>/<stem>.<format>: `render` is yes or no.
  app.add_flag("--render", f.render, "also write the false-colour picture");
  app.add_option("--view", f.view, "az=DEG,el=DEG, or top, north, south, east, west");
  add_picture_format_flag(app, f.format);
}

}  // namespace

std::vector<std::string> batch_columns() {
  CLI::App app;
  RowFlags f;
  add_row_flags(app, f);
  std::vector<std::string> columns;
  for (const CLI::Option* o : app.get_options())
    for (const std::string& name : o->get_lnames()) columns.push_back(name);
  columns.push_back("part-of");  // the batch's own, like id (jobs_file.h: part_groups)
  return columns;
}

BatchRow resolve_batch_row(const JobsFile& jobs, const JobsRow& r) {
  BatchRow row;
  row.row = r.row;
  row.id = r.id;
  const std::string& plant = jobs.cell(r, "plant");
  row.plant = plant.empty() ? "" : jobs.resolve_path(plant);
  const std::string where = jobs.path + ":" + std::to_string(r.line) + ": ";
  if (plant.empty()) {
    row.error = where + "no plant given (the 'plant' cell is empty)";
    return row;
  }
  std::vector<std::string> args;
  for (std::size_t c = 0; c < jobs.columns.size(); ++c) {
    const std::string& name = jobs.columns[c].text;
    const std::string& cell = r.cells[c].text;
    if (name == "plant" || name == "id" || name == "part-of" || cell.empty()) continue;
    // "--name=value" keeps a negative number a value, and lets a flag say true/false.
    const bool path = name == "sky" || name == "weather" || name == "optics";
    args.push_back("--" + name + "=" + (path ? jobs.resolve_path(cell) : cell));
  }
  try {
    CLI::App app;
    RowFlags f;
    add_row_flags(app, f);
    std::reverse(args.begin(), args.end());
    app.parse(args);
    row.options = resolve_score_flags(f.scoring);
    row.part_of = jobs.cell(r, "part-of");
    row.options.scatter = resolve_scatter_flags(f.scatter, app);
    if (row.options.scatter) check_scatter_knobs(*row.options.scatter);
    if (row.options.scatter && !row.part_of.empty())
      throw InputError("optics: a weather run cut into parts (part-of) does not merge its scattering yet; score the "
                       "run in one row");
    if (!f.weather.file.empty()) {
      row.weather = resolve_weather_flags(f.weather, f.sky, row.options, app);
      row.weather->options.scatter = row.options.scatter;
    }
    else refuse_weather_only_flags(app);
    if (!row.weather) row.sky = sky_request_from_flags(f.sky_dir, f.sky, app);
    const PlantView view = parse_plant_view(f.view);  // checked with or without a picture, as in score
    row.render_format = choose_picture_format(f.format, "");
    if (f.render) row.render = view;
  } catch (const CLI::ParseError& e) {
    row.error = where + e.what();
  } catch (const InputError& e) {
    row.error = where + e.what();
  }
  return row;
}

}  // namespace skyleaf::cli
