#include "caribu_flags.h"

#include "sky_options.h"

#include <skyleaf/caribu/caribu_lights.h>
#include <skyleaf/caribu/can_reader.h>
#include <skyleaf/core/error.h>

namespace skyleaf::cli {

void add_caribu_flags(CLI::App& app, CaribuFlags& f) {
  const std::string group = "CARIBU (docs/caribu.md)";
  app.add_option("--light", f.light, "a CARIBU .light file as the sky: E (horizontal) vx vy vz per line")->group(group);
  app.add_option("--pattern", f.pattern, "a CARIBU pattern file (*.8): score as a periodic tile of that period")
      ->group(group);
}

void resolve_caribu_flags(const CaribuFlags& f, const std::vector<std::string>& plants, const CLI::App& app,
                          ScoreOptions& options) {
  if (!f.light.empty()) {
    if (app.count("--sky") > 0) throw InputError("--light FILE is the sky: it does not go with --sky DIR");
    if (app.count("--tolerance") > 0) throw InputError("--tolerance picks the sky's lights: it does not go with --light");
    refuse_sky_flags(app, "--light reads the lights from a CARIBU file");
  }
  for (const std::string& p : plants) {
    if (!is_can_file(p)) continue;
    for (const char* flag : {"--up", "--north-deg"})
      if (app.count(flag) > 0)
        throw InputError(std::string(flag) + " does not go with the CARIBU scene " + p + ": .can files are z-up, x and y as given");
  }
  if (f.pattern.empty()) return;
  if (app.count("--periodic") > 0 || app.count("--plot") > 0)
    throw InputError("--pattern FILE sets the periodic tile: it does not go with --periodic or --plot");
  options.periodic = pattern_periodic(f.pattern, options.load.unit_to_m);
}

std::optional<SkySource> caribu_sky(const CaribuFlags& f) {
  if (f.light.empty()) return std::nullopt;
  return caribu_sky_source(f.light);
}

}  // namespace skyleaf::cli
