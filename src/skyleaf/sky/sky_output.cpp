#include "skyleaf/sky/sky_output.h"

#include "skyleaf/core/atomic_file.h"
#include "skyleaf/report/exr.h"
#include "skyleaf/sky/lights_io.h"
#include "skyleaf/report/scalar_map.h"
#include "skyleaf/sky/sky_map.h"
#include "skyleaf/sky/sky_summary.h"

#include <tbb/parallel_invoke.h>

#include <filesystem>

namespace skyleaf {
namespace {

ExrMetadata map_metadata(const Sky& sky, const std::string& quantity, const std::string& units) {
  const SkyConditions& c = sky.conditions;
  ExrMetadata m;
  m.strings = {{"skyleaf:quantity", quantity},
               {"skyleaf:units", units},
               {"skyleaf:projection", "angular fisheye looking up: zenith at the centre, north up, east left, "
                                      "radius proportional to the zenith angle, horizon at the disc edge"},
               {"skyleaf:model", c.model.name()},
               {"skyleaf:mode", c.relative ? "relative" : "absolute"},
               {"skyleaf:excitance_rule", excitance_rule_name(sky.options.rule)},
               {"skyleaf:version", skyleaf_version()}};
  m.numbers = {{"skyleaf:latitude_deg", c.site.latitude_deg},
               {"skyleaf:longitude_deg", c.site.longitude_deg},
               {"skyleaf:lights", static_cast<double>(sky.options.lights)},
               {"skyleaf:exact_horizontal_irradiance", sky.budget.exact_horizontal},
               {"skyleaf:lights_horizontal_irradiance", sky.budget.lights_horizontal}};
  if (c.timing == SunTiming::kSpan) {
    m.strings.push_back({"skyleaf:from", format_utc_time(c.from)});
    m.strings.push_back({"skyleaf:to", format_utc_time(c.to)});
    m.numbers.push_back({"skyleaf:steps", static_cast<double>(c.steps)});
  } else if (c.timing == SunTiming::kInstant) {
    m.strings.push_back({"skyleaf:at", format_utc_time(c.at)});
  } else {
    m.numbers.push_back({"skyleaf:sun_zenith_deg", rad_to_deg(c.sun_zenith_rad)});
    m.numbers.push_back({"skyleaf:sun_azimuth_deg", rad_to_deg(c.sun_azimuth_rad)});
  }
  return m;
}

}  // namespace

std::vector<std::string> write_sky_outputs(const Sky& sky, const std::string& dir, int map_size,
                                           PictureFormat preview_format) {
  make_directories(dir);
  const std::filesystem::path base(dir);
  std::vector<std::string> written;
  auto path = [&](const std::string& name) { return (base / name).string(); };
  auto preview_path = [&](const char* stem) { return path(std::string(stem) + "." + picture_extension(preview_format)); };

  write_lights_csv(path("lights.csv"), {sky.lights, sky.conditions.relative});
  written.push_back(path("lights.csv"));
  write_text_atomically(path("sky.json"), sky_summary_json(sky));
  written.push_back(path("sky.json"));

  const bool rel = sky.conditions.relative;
  const std::string radiance_units = rel ? "Lz (relative to the zenith radiance)" : "W m-2 sr-1";
  SkyMap radiance, lights;
  tbb::parallel_invoke([&] { radiance = render_radiance_map(sky.radiance, map_size); },
                       [&] { lights = render_lights_map(sky.lights, sky.options.lights, map_size); });
  struct Map {
    const char* exr;
    const char* preview;  // without the extension
    const SkyMap& map;
    const char* quantity;
  };
  const Map maps[] = {
      {"sky_radiance.exr", "sky_radiance", radiance, "time-averaged sky radiance"},
      {"sky_lights.exr", "sky_lights", lights, "radiance-equivalent E_k / Omega_k of each sky light"},
  };
  // The EXRs and the previews are independent files: written side by side, the previews
  // in one task so that Cairo (fonts) is never entered from two threads at once.
  tbb::parallel_invoke(
      [&] {
        for (const Map& m : maps) write_exr(path(m.exr), m.map.image, map_metadata(sky, m.quantity, radiance_units));
      },
      [&] {
        for (const Map& m : maps) {
          ScalarMapStyle style;
          style.title = std::string(m.quantity) + ", " + sky.conditions.model.name() + ", p = " +
                        std::to_string(sky.options.lights);
          style.units = rel ? "Lz" : "W/m\xC2\xB2/sr";
          style.sky_fisheye = true;
          render_scalar_map(m.map.image, m.map.mask, style).save(preview_path(m.preview), preview_format);
        }
      });
  for (const Map& m : maps) {
    written.push_back(path(m.exr));
    written.push_back(preview_path(m.preview));
  }
  return written;
}

}  // namespace skyleaf
