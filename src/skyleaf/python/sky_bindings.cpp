// skyleaf.sky() and Sky.from_dir(): the sky flags of `skyleaf sky` as keyword
// arguments, resolved by the library (resolve_sky_settings, make_sky), and a sky
// directory read by read_sky_directory.
#include "bindings.h"
#include "numpy_arrays.h"
#include "python_sky.h"

#include <skyleaf/core/atomic_file.h>
#include <skyleaf/core/error.h>
#include <skyleaf/report/picture_format.h>
#include <skyleaf/sky/sky_output.h>
#include <skyleaf/sky/sky_settings.h>
#include <skyleaf/sky/sky_summary.h>

#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/tuple.h>
#include <nanobind/stl/vector.h>

#include <filesystem>

namespace skyleaf::python {
namespace {

PythonSky make_python_sky(const SkySettings& settings) {
  SkyConditions conditions;
  DiscretizeOptions options;
  resolve_sky_settings(settings, conditions, options);
  PythonSky s;
  {
    nb::gil_scoped_release release;
    s.sky = make_sky(conditions, options);
    s.source = sky_source(*s.sky);
  }
  return s;
}

// The lights as columns: id, kind name, direction (n × 3), excitance, solid angle.
nb::tuple light_columns(const PythonSky& s) {
  const std::vector<Light>& lights = s.source.lights;
  std::vector<int64_t> id;
  std::vector<std::string> kind;
  std::vector<Vec3> direction;
  std::vector<double> excitance, solid_angle;
  for (const Light& l : lights) {
    id.push_back(l.id);
    kind.emplace_back(light_kind_name(l.kind));
    direction.push_back(l.direction);
    excitance.push_back(l.excitance);
    solid_angle.push_back(l.solid_angle_sr);
  }
  return nb::make_tuple(to_numpy(std::move(id)), kind, positions_to_numpy(direction), to_numpy(std::move(excitance)),
                        to_numpy(std::move(solid_angle)));
}

}  // namespace

void bind_sky(nb::module_& m) {
  static const SkySettings kDefaults;
  nb::class_<PythonSky>(m, "_Sky")
      .def_prop_ro("summary_json", [](const PythonSky& s) { return s.source.summary_json; })
      .def_prop_ro("relative", [](const PythonSky& s) { return s.source.relative; })
      .def_prop_ro("span_seconds", [](const PythonSky& s) { return s.source.span_seconds; })
      .def_prop_ro("face_count", [](const PythonSky& s) { return s.source.face_count; })
      .def_prop_ro("origin", [](const PythonSky& s) { return s.source.origin; })
      .def_prop_ro("computed", [](const PythonSky& s) { return s.sky.has_value(); })
      .def("light_columns", &light_columns)
      .def("write", [](const PythonSky& s, const std::string& dir, int map_size, const std::string& format) {
        if (!s.files.empty()) {  // a weather sky: the folder `skyleaf sky --weather -o DIR` writes
          nb::gil_scoped_release release;
          check_output_directory(dir);
          make_directories(dir);
          std::vector<std::string> written;
          for (const auto& [name, text] : s.files) {
            written.push_back((std::filesystem::path(dir) / name).string());
            write_text_atomically(written.back(), text);
          }
          return written;
        }
        if (!s.sky) throw InputError("a sky read from " + s.source.origin + " has no radiance to write: only a sky made by skyleaf.sky() can be written");
        if (map_size < 16 || map_size > 8192)
          throw InputError("map_size " + std::to_string(map_size) + " is outside [16, 8192] pixels");
        const PictureFormat f = parse_picture_format(format);
        nb::gil_scoped_release release;
        return write_sky_outputs(*s.sky, dir, map_size, f);
      });

  m.def("make_sky",
        [](double lat, double lon, double elevation, double pressure, double temperature, const std::string& at,
           const std::string& from, const std::string& to, const std::string& tz, int steps,
           const std::string& time_rule, std::optional<double> sun_zenith, std::optional<double> sun_azimuth,
           const std::string& model, bool relative, std::optional<double> dhi, std::optional<double> dni,
           int lights, const std::string& excitance, const std::string& ground, double albedo, double sun_merge) {
          SkySettings s;
          s.latitude_deg = lat;
          s.longitude_deg = lon;
          s.elevation_m = elevation;
          s.pressure_mbar = pressure;
          s.temperature_c = temperature;
          s.at = at;
          s.from = from;
          s.to = to;
          s.tz = tz;
          s.steps = steps;
          s.time_rule = time_rule;
          s.sun_zenith_deg = sun_zenith;
          s.sun_azimuth_deg = sun_azimuth;
          s.model = model;
          s.relative = relative;
          s.dhi_w_m2 = dhi;
          s.dni_w_m2 = dni;
          s.discretize.lights = lights;
          s.excitance = excitance;
          s.ground = ground;
          s.discretize.albedo = albedo;
          s.discretize.sun_merge_deg = sun_merge;
          return make_python_sky(s);
        },
        // The defaults are the CLI's: those of a default SkySettings.
        nb::arg("lat") = kDefaults.latitude_deg, nb::arg("lon") = kDefaults.longitude_deg,
        nb::arg("elevation") = kDefaults.elevation_m, nb::arg("pressure") = kDefaults.pressure_mbar,
        nb::arg("temperature") = kDefaults.temperature_c, nb::arg("at") = kDefaults.at,
        nb::arg("start") = kDefaults.from, nb::arg("end") = kDefaults.to, nb::arg("tz") = kDefaults.tz,
        nb::arg("steps") = kDefaults.steps, nb::arg("time_rule") = kDefaults.time_rule,
        nb::arg("sun_zenith") = kDefaults.sun_zenith_deg, nb::arg("sun_azimuth") = kDefaults.sun_azimuth_deg,
        nb::arg("model") = kDefaults.model, nb::arg("relative") = kDefaults.relative,
        nb::arg("dhi") = kDefaults.dhi_w_m2, nb::arg("dni") = kDefaults.dni_w_m2,
        nb::arg("lights") = kDefaults.discretize.lights, nb::arg("excitance") = kDefaults.excitance,
        nb::arg("ground") = kDefaults.ground, nb::arg("albedo") = kDefaults.discretize.albedo,
        nb::arg("sun_merge") = kDefaults.discretize.sun_merge_deg);
  m.def("read_sky_directory", [](const std::string& dir) {
    PythonSky s;
    s.source = read_sky_directory(dir);
    return s;
  });
}

}  // namespace skyleaf::python
