// skyleaf.caribu's native side: CARIBU's files read by the caribu layer (read_can,
// read_caribu_lights, read_opt, read_pattern, caribu_band_optics) and a sky written as
// a .light (format_caribu_lights). A .can scene becomes a Scene (one leaf per label)
// with its labels' fields beside it; with a pattern its scene is built as the tile of
// the periodic field, as `skyleaf score --pattern` builds it (docs/caribu.md).
#include "bindings.h"
#include "numpy_arrays.h"
#include "python_scene.h"
#include "python_sky.h"

#include <skyleaf/caribu/can_reader.h>
#include <skyleaf/caribu/caribu_lights.h>
#include <skyleaf/caribu/opt_reader.h>
#include <skyleaf/caribu/pattern_reader.h>
#include <skyleaf/score/can_plant.h>
#include <skyleaf/score/score_settings.h>

#include <nanobind/stl/string.h>
#include <nlohmann/json.hpp>
#include <nanobind/stl/tuple.h>
#include <nanobind/stl/unique_ptr.h>
#include <nanobind/stl/vector.h>

namespace skyleaf::python {
namespace {

double unit_to_m(const std::string& unit) {
  ScoreSettings settings;  // --unit, checked as the CLI checks it
  settings.unit = unit;
  return resolve_score_settings(settings).load.unit_to_m;
}

// The label fields as columns: value, species, plant, organ, element.
nb::tuple label_columns(const std::vector<CanLabel>& labels) {
  std::vector<uint64_t> value;
  std::vector<int64_t> species, plant, organ, element;
  for (const CanLabel& l : labels) {
    value.push_back(static_cast<uint64_t>(l.value));
    species.push_back(l.species);
    plant.push_back(l.plant);
    organ.push_back(l.organ);
    element.push_back(l.element);
  }
  return nb::make_tuple(to_numpy(std::move(value)), to_numpy(std::move(species)), to_numpy(std::move(plant)),
                        to_numpy(std::move(organ)), to_numpy(std::move(element)));
}

// (scene, triangle_label, label columns). pattern "" = a scene standing alone.
nb::tuple read_can_scene(const std::string& path, const std::string& unit, const std::string& pattern) {
  const double to_m = unit_to_m(unit);
  auto s = std::make_unique<PythonScene>();
  CanPlant can;
  {
    nb::gil_scoped_release release;
    can = read_can_plant(path, to_m);
    std::optional<PeriodicOptions> periodic;
    if (!pattern.empty()) periodic = pattern_periodic(pattern, to_m);
    s->plant = std::move(can.plant);
    s->periodic = periodic.has_value();
    build_scene(s->plant, periodic);
  }
  std::vector<int64_t> triangle_label(can.triangle_label.begin(), can.triangle_label.end());
  return nb::make_tuple(std::move(s), to_numpy(std::move(triangle_label)), label_columns(can.labels));
}

// Per label (given as values): the band's (ρ, τ) of the sup face and of the inf face,
// by caribu_band_optics; with the band's name and the soil reflectance.
nb::tuple label_optics(const Ints& label_values, const std::string& opt_path) {
  CanScene labels;  // only the labels: caribu_band_optics maps labels to optics
  for (std::size_t i = 0; i < label_values.shape(0); ++i) {
    labels.labels.push_back(decode_can_label(label_values.data()[i]));
    labels.triangle_label.push_back(static_cast<uint32_t>(i));
  }
  const CaribuOptics optics = read_opt(opt_path);
  const BandOptics band = caribu_band_optics(labels, optics);
  std::vector<double> rho_sup, tau_sup, rho_inf, tau_inf;
  for (const TriangleOptics& t : band.triangles) {
    rho_sup.push_back(t.front.reflectance);
    tau_sup.push_back(t.front.transmittance);
    rho_inf.push_back(t.back.reflectance);
    tau_inf.push_back(t.back.transmittance);
  }
  return nb::make_tuple(band.band, band.ground_albedo, to_numpy(std::move(rho_sup)), to_numpy(std::move(tau_sup)),
                        to_numpy(std::move(rho_inf)), to_numpy(std::move(tau_inf)));
}

// The .opt file as (band, soil reflectance, [(ρ stem, ρ sup, τ sup, ρ inf, τ inf)]).
nb::tuple opt_table(const std::string& path) {
  const CaribuOptics o = read_opt(path);
  std::vector<std::tuple<double, double, double, double, double>> species;
  for (const CaribuSpecies& s : o.species)
    species.emplace_back(s.opaque_reflectance, s.sup.reflectance, s.sup.transmittance, s.inf.reflectance,
                         s.inf.transmittance);
  return nb::make_tuple(o.band, o.soil_reflectance, species);
}

PythonSky lights_sky(SkySource source) {
  PythonSky s;
  s.source = std::move(source);
  return s;
}

}  // namespace

void bind_caribu(nb::module_& m) {
  m.def("caribu_read_can", &read_can_scene, nb::arg("path"), nb::arg("unit"), nb::arg("pattern"));
  m.def("caribu_label_optics", &label_optics, nb::arg("labels"), nb::arg("opt"));
  m.def("caribu_read_opt", &opt_table, nb::arg("path"));
  m.def("caribu_read_pattern", [](const std::string& path, const std::string& unit) {
    const PatternDomain d = read_pattern(path, unit_to_m(unit));
    return nb::make_tuple(d.x_min, d.y_min, d.x_max, d.y_max);
  }, nb::arg("path"), nb::arg("unit"));
  m.def("caribu_read_lights", [](const std::string& path) { return lights_sky(caribu_sky_source(path)); },
        nb::arg("path"));
  // Lights given as text (CARIBU's (E, (vx, vy, vz)) tuples, formatted exactly): read
  // as a file's, so they are checked and converted as a .light file is.
  m.def("caribu_parse_lights", [](const std::string& text, const std::string& name) {
    SkySource source;
    source.lights = parse_caribu_lights(text, name);
    source.origin = name;
    return lights_sky(std::move(source));
  }, nb::arg("text"), nb::arg("name"));
  // The lights with a sky.json that records `albedo` (what a --ground-plane needs of its
  // sky): a CARIBU sky has no ground light, and its soil reflects at the .opt's `s`.
  m.def("caribu_sky_with_albedo", [](const PythonSky& sky, double albedo) {
    PythonSky s = lights_sky(sky.source);
    s.source.summary_json = "{\"inputs\": {\"albedo\": " + nlohmann::json(albedo).dump() + ", \"ground\": \"none\"}}";
    return s;
  }, nb::arg("sky"), nb::arg("albedo"));
  m.def("caribu_write_lights", [](const PythonSky& sky, const std::string& path) {
    write_caribu_lights(path, sky.source.lights);
  }, nb::arg("sky"), nb::arg("path"));
  m.def("caribu_format_lights", [](const PythonSky& sky) { return format_caribu_lights(sky.source.lights); },
        nb::arg("sky"));
}

}  // namespace skyleaf::python
