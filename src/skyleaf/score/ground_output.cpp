#include "skyleaf/score/ground_output.h"

#include "skyleaf/core/atomic_file.h"
#include "skyleaf/core/csv_format.h"
#include "skyleaf/report/exr.h"
#include "skyleaf/report/scalar_map.h"
#include "skyleaf/score/scatter_output.h"

#include <filesystem>
#include <limits>
#include <sstream>

namespace skyleaf {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double ratio_or_nan(double a, double b) { return b > 0.0 ? a / b : kNaN; }

// A JSON number for a ratio that may be undefined (no sun): null is refused in summaries.
nlohmann::ordered_json ratio_json(double a, double b) {
  return b > 0.0 ? nlohmann::ordered_json(a / b) : nlohmann::ordered_json("undefined");
}

// Row 0 of the picture is the grid's northern row: a top view with north up.
FloatImage irradiance_image(const GroundMap& map) {
  FloatImage im = make_float_image(map.grid.nx, map.grid.ny, 1);
  for (int iy = 0; iy < map.grid.ny; ++iy)
    for (int ix = 0; ix < map.grid.nx; ++ix) {
      const SensorLight& c = map.cells[static_cast<std::size_t>(iy) * static_cast<std::size_t>(map.grid.nx) + static_cast<std::size_t>(ix)];
      im.at(ix, map.grid.ny - 1 - iy) = static_cast<float>(c.sun_w_m2 + c.sky_w_m2);
    }
  return im;
}

}  // namespace

nlohmann::ordered_json ground_plane_json(const GroundScore& g, const SkySource& sky) {
  const GroundGrid& grid = g.map.grid;
  const SensorLight mean = g.map.mean();
  nlohmann::ordered_json j;
  j["z_m"] = grid.z_m;
  j["extent"] = {{"x0_m", grid.x0_m},
                 {"y0_m", grid.y0_m},
                 {"size_x_m", grid.nx * grid.cell_x_m},
                 {"size_y_m", grid.ny * grid.cell_y_m},
                 {"periodic", grid.periodic.has_value()},
                 {"outside", grid.periodic ? "the tile repeats" : "open ground (no plant overhead)"}};
  j["cells"] = {{"x", grid.nx},
                {"y", grid.ny},
                {"cell_x_m", grid.cell_x_m},
                {"cell_y_m", grid.cell_y_m},
                {"points_per_cell", grid.samples_per_side * grid.samples_per_side}};
  j["ground_light"] = ground_light_mode_name(g.mode);
  j["ground_light_description"] =
      g.mode == GroundLightMode::kLambertian
          ? "the leaves gather the plane's own lit irradiance x albedo / pi from the lower hemisphere, occluded"
          : "the sky's single upward light (" + g.sky_ground_rule + "); the plane only reports its map";
  j["albedo"] = g.albedo;
  if (g.mode == GroundLightMode::kLambertian) j["directions"] = g.directions;
  j["mean_irradiance_w_m2"] = {{"total", mean.sun_w_m2 + mean.sky_w_m2},
                               {"sun", mean.sun_w_m2},
                               {"sky", mean.sky_w_m2},
                               {"open_total", g.map.open.sun_w_m2 + g.map.open.sky_w_m2}};
  j["gap_fraction"] = {{"sun", ratio_json(mean.sun_seen_w_m2, g.map.sun_excitance_w_m2)},
                       {"sky", ratio_json(mean.sky_w_m2, mean.sky_open_w_m2)}};
  j["rays"] = {{"map", g.map.rays}, {"gather", g.gather_rays}};
  j["seconds"] = g.seconds;
  if (sky.relative) j["units"] = "Lz sr (relative)";
  return j;
}

std::string ground_csv(const GroundScore& g, const SkySource& sky) {
  const GroundGrid& grid = g.map.grid;
  std::ostringstream os;
  os << "# skyleaf ground plane at z = " << csv_number(grid.z_m) << " m (world frame: ENU metres)"
     << (sky.relative ? "; irradiance in units of Lz sr" : "") << "\n";
  os << "ix,iy,x,y,irradiance_w_m2,sun_w_m2,sky_w_m2,sun_gap_fraction,sky_gap_fraction\n";
  for (int iy = 0; iy < grid.ny; ++iy)
    for (int ix = 0; ix < grid.nx; ++ix) {
      const SensorLight& c = g.map.cells[static_cast<std::size_t>(iy) * static_cast<std::size_t>(grid.nx) + static_cast<std::size_t>(ix)];
      os << ix << ',' << iy << ',' << csv_number(grid.x0_m + (ix + 0.5) * grid.cell_x_m) << ','
         << csv_number(grid.y0_m + (iy + 0.5) * grid.cell_y_m);
      for (const double v : {c.sun_w_m2 + c.sky_w_m2, c.sun_w_m2, c.sky_w_m2,
                             ratio_or_nan(c.sun_seen_w_m2, g.map.sun_excitance_w_m2), ratio_or_nan(c.sky_w_m2, c.sky_open_w_m2)})
        os << ',' << csv_number(v);
      os << '\n';
    }
  return os.str();
}

std::vector<std::string> write_ground_outputs(const GroundScore& g, const SkySource& sky, const std::string& out_dir,
                                              const std::string& stem, const std::vector<BandAlbedo>& band_albedo) {
  const std::filesystem::path base(out_dir);
  const GroundGrid& grid = g.map.grid;
  const FloatImage image = irradiance_image(g.map);
  const std::string units = sky.relative ? "Lz sr" : "W m-2";
  ExrMetadata meta;
  meta.strings = {{"skyleafQuantity", "ground irradiance (sun + sky), top view, north up, x east"}, {"skyleafUnits", units}};
  meta.numbers = {{"skyleafZ_m", grid.z_m},          {"skyleafX0_m", grid.x0_m},         {"skyleafY0_m", grid.y0_m},
                  {"skyleafCellX_m", grid.cell_x_m}, {"skyleafCellY_m", grid.cell_y_m}};
  if (band_albedo.empty()) {
    meta.numbers.push_back({"skyleafAlbedo", g.albedo});
  } else {
    for (const BandAlbedo& b : band_albedo) meta.numbers.push_back({"skyleafAlbedo_" + band_column_prefix(b.band), b.albedo});
    meta.strings.push_back({"skyleafAlbedoSource", "the optics file (--optics), per band: the plane took part in the "
                                                   "scattering with these; the sky's albedo was not used"});
  }
  const std::string exr = (base / (stem + ".ground.exr")).string();
  write_exr(exr, image, meta);
  ScalarMapStyle style;
  style.title = "ground irradiance, top view (north up)";
  style.units = sky.relative ? "Lz sr" : "W/m\xC2\xB2";
  style.min_value = 0.0;
  const std::string png = (base / (stem + ".ground.png")).string();
  render_scalar_map(image, {}, style).save(png, PictureFormat::kPng);
  const std::string csv = (base / (stem + ".ground.csv")).string();
  write_text_atomically(csv, ground_csv(g, sky));
  return {exr, png, csv};
}

}  // namespace skyleaf
