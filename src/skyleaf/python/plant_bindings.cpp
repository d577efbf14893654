// skyleaf.Scene and skyleaf.score(): a plant from numpy arrays (mesh_from_arrays) or a
// file (load_plant), its Embree scene kept between scorings and moved in place
// (move_plant_vertices), and trace_plant with the GIL released. The results are the
// library's own: face_properties (the PLY's per-face values), the leaf table's rows
// and score_summary_json, exactly what `skyleaf score` writes.
#include "bindings.h"
#include "numpy_arrays.h"
#include "python_scene.h"
#include "python_sky.h"

#include <skyleaf/core/error.h>
#include <skyleaf/mesh/mesh_arrays.h>
#include <skyleaf/score/moving_plant.h>
#include <skyleaf/score/scatter_output.h>
#include <skyleaf/score/scene_score.h>
#include <skyleaf/score/score_output.h>
#include <skyleaf/score/score_settings.h>

#include <nanobind/stl/map.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/unique_ptr.h>
#include <nanobind/stl/tuple.h>
#include <nanobind/stl/vector.h>

#include <cmath>
#include <mutex>
#include <shared_mutex>

namespace skyleaf::python {
namespace {

BvhQuality bvh_quality(bool refit) { return refit ? BvhQuality::kRefit : BvhQuality::kMedium; }

std::unique_ptr<PythonScene> scene_from_arrays(const Rows3& vertices, const IndexRows3& triangles, const Ints& leaf_ids,
                                               const std::map<int64_t, std::string>& leaf_names, bool refit) {
  std::vector<Vec3> positions = positions_of(vertices);
  std::vector<std::array<int64_t, 3>> corners(triangles.shape(0));
  const int64_t* t = triangles.data();
  for (std::size_t i = 0; i < corners.size(); ++i) corners[i] = {t[3 * i], t[3 * i + 1], t[3 * i + 2]};
  const std::vector<int64_t> ids(leaf_ids.data(), leaf_ids.data() + leaf_ids.shape(0));
  auto s = std::make_unique<PythonScene>();
  s->refit = refit;
  nb::gil_scoped_release release;
  s->plant.plant_path = "(arrays)";
  s->plant.mesh = mesh_from_arrays(std::move(positions), corners, ids, leaf_names, &s->plant.report);
  build_moving_scene(s->plant, bvh_quality(refit));
  return s;
}

// The CLI's --up, --unit, --north-deg, --periodic and --plot, checked as it checks them.
ScoreOptions load_options(const std::string& up, const std::string& unit, double north_deg, bool periodic,
                          const std::optional<std::string>& plot) {
  ScoreSettings settings;
  settings.up = up;
  settings.unit = unit;
  settings.north_deg = north_deg;
  settings.periodic = periodic;
  settings.plot = plot;
  return resolve_score_settings(settings);
}

std::unique_ptr<PythonScene> scene_from_file(const std::string& path, const std::string& up, const std::string& unit,
                                             double north_deg, bool refit, bool periodic,
                                             const std::optional<std::string>& plot) {
  const ScoreOptions options = load_options(up, unit, north_deg, periodic, plot);
  if (refit && periodic) throw InputError("refit=True does not go with periodic=True: a periodic tile cannot be moved");
  auto s = std::make_unique<PythonScene>();
  s->refit = refit;
  s->periodic = periodic;
  nb::gil_scoped_release release;
  s->plant = load_plant(path, options.load);
  if (periodic) build_scene(s->plant, options.periodic);  // as `skyleaf score --periodic` builds it
  else build_moving_scene(s->plant, bvh_quality(refit));
  return s;
}

// A scene file (docs/scene.md) as `skyleaf score --scene FILE [--instances SEL]
// [--periodic [--plot X,Y]]` loads and builds it. The instance selection is checked
// here (plant_receivers), so a bad one fails before any scoring.
// Each mesh's frame is the scene file's (its up and unit keys): no --up, --unit or --north-deg.
std::unique_ptr<PythonScene> scene_from_scene_file(const std::string& path, const std::string& instances,
                                                   bool periodic, const std::optional<std::string>& plot) {
  ScoreOptions options = load_options("z", "m", 0.0, periodic, plot);
  options.instances = instances;
  auto s = std::make_unique<PythonScene>();
  s->periodic = periodic;
  s->instances = instances;
  nb::gil_scoped_release release;
  s->plant = load_scene_plant(path, options);
  (void)plant_receivers(s->plant, options);
  build_scene(s->plant, options.periodic);
  return s;
}

void update_vertices(PythonScene& s, const Rows3& vertices) {
  if (s.periodic) throw InputError("the vertices of a periodic scene (a periodic tile or a CARIBU pattern's) cannot be moved: read it again");
  if (s.plant.layout)
    throw InputError("the vertices of a scene file's scene (" + s.plant.plant_path + ") cannot be moved: read it again");
  std::vector<Vec3> positions = positions_of(vertices);
  nb::gil_scoped_release release;
  std::unique_lock<std::shared_mutex> lock(s.mutex);
  move_plant_vertices(s.plant, std::move(positions));
}

std::vector<std::string> leaf_names(const PythonScene& s) {
  std::vector<std::string> names;
  for (const Leaf& l : s.plant.mesh.leaves) names.push_back(l.name);
  return names;
}

std::vector<int64_t> leaf_output_ids(const Mesh& mesh) {
  std::vector<int64_t> ids;
  for (uint32_t l = 0; l < mesh.leaves.size(); ++l) ids.push_back(leaf_output_id(mesh, l));
  return ids;
}

// A scored plant as Python receives it: named per-triangle and per-leaf columns.
struct PythonResult {
  std::vector<std::pair<std::string, nb::object>> triangle_columns;  // numpy arrays
  std::vector<std::pair<std::string, nb::object>> leaf_columns;
  std::string summary_json;
  double trace_seconds = 0.0;
  /// With optics, per band: each triangle's front and back incident power, W.
  std::vector<std::pair<std::string, std::pair<std::vector<double>, std::vector<double>>>> face_incident;
};

// The leaves table's columns (leaves_csv), as arrays.
std::vector<std::pair<std::string, nb::object>> leaf_columns(const PlantScore& s, const SkySource& sky) {
  const std::size_t n = s.leaves.size();
  std::vector<int64_t> id(n), triangles(n), closed(n);
  std::vector<std::string> name(n);
  std::vector<double> area(n), flux(n), irradiance(n), sun(n), skyf(n), ground(n), front(n), back(n), lit(n);
  for (std::size_t i = 0; i < n; ++i) {
    const LeafFlux& l = s.leaves[i];
    id[i] = leaf_output_id(s.mesh, l.leaf);
    name[i] = l.name;
    triangles[i] = static_cast<int64_t>(l.triangles);
    area[i] = l.leaf_area_m2;
    flux[i] = l.flux_w;
    irradiance[i] = l.irradiance_w_m2;
    sun[i] = l.flux_sun_w;
    skyf[i] = l.flux_sky_w;
    ground[i] = l.flux_ground_w;
    front[i] = l.flux_front_w;
    back[i] = l.flux_back_w;
    lit[i] = l.sunlit_fraction;
    closed[i] = l.closed_shell ? 1 : 0;
  }
  std::vector<std::pair<std::string, nb::object>> c;
  const auto add = [&](const char* column, nb::object values) { c.emplace_back(column, std::move(values)); };
  if (s.layout) {  // scene_column_names: which copy of which mesh each row is
    std::vector<std::string> mesh(n);
    std::vector<int64_t> instance(n);
    for (std::size_t i = 0; i < n; ++i) {
      const ScenePart& part = s.layout->parts[s.layout->leaf_part[s.leaves[i].leaf]];
      mesh[i] = s.layout->meshes[part.mesh].name;
      instance[i] = part.instance;
    }
    add("mesh", nb::cast(mesh));
    add("instance", nb::cast(to_numpy(std::move(instance))));
  }
  add("leaf_id", nb::cast(to_numpy(std::move(id))));
  add("name", nb::cast(name));
  add("triangles", nb::cast(to_numpy(std::move(triangles))));
  add("area_m2", nb::cast(to_numpy(std::move(area))));
  add("flux_w", nb::cast(to_numpy(std::vector<double>(flux))));
  add("irradiance_w_m2", nb::cast(to_numpy(std::move(irradiance))));
  add("flux_sun_w", nb::cast(to_numpy(std::move(sun))));
  add("flux_sky_w", nb::cast(to_numpy(std::move(skyf))));
  add("flux_ground_w", nb::cast(to_numpy(std::move(ground))));
  add("flux_front_w", nb::cast(to_numpy(std::move(front))));
  add("flux_back_w", nb::cast(to_numpy(std::move(back))));
  add("sunlit_fraction", nb::cast(to_numpy(std::move(lit))));
  add("closed_shell", nb::cast(to_numpy(std::move(closed))));
  if (sky.span_seconds > 0.0 && !sky.relative) {  // leaves_csv's energy_j: the flux over the span
    for (double& f : flux) f *= sky.span_seconds;
    add("energy_j", nb::cast(to_numpy(std::move(flux))));
  }
  if (s.scatter) {  // leaves_csv's per-band columns (scatter_leaf_header), same names and order
    const std::vector<std::string> names = scatter_leaf_columns(*s.scatter);
    std::vector<std::vector<double>> values(names.size(), std::vector<double>(n));
    for (std::size_t i = 0; i < n; ++i) {
      const std::vector<double> row = scatter_leaf_values(*s.scatter, s.leaves[i]);
      for (std::size_t k = 0; k < names.size(); ++k) values[k][i] = row[k];
    }
    for (std::size_t k = 0; k < names.size(); ++k) {
      if (names[k] != "red_far_red") {
        c.emplace_back(names[k], nb::cast(to_numpy(std::move(values[k]))));
        continue;
      }
      // No NaN in any output: where no far-red reaches a leaf the ratio has no value,
      // None, as the command leaves that cell of leaves.csv empty (scatter_leaf_cells).
      nb::list ratio;
      for (double v : values[k]) ratio.append(std::isnan(v) ? nb::none() : nb::cast(v));
      c.emplace_back(names[k], std::move(ratio));
    }
  }
  return c;
}

// The ground plane the Python score takes (--ground-plane [Z], --ground-cells N,
// --ground-samples K; its Lambertian mode): none unless `plane`.
struct GroundPlaneRequest {
  bool plane = false;
  std::optional<double> z_m;
  int cells = 256, samples = 2;
};

PythonResult score(const PythonScene& scene, const PythonSky& sky, int samples, std::optional<int> penumbra,
                   const std::string& sides, const std::string& receivers, const ScatterRequest& scatter,
                   const GroundPlaneRequest& ground) {
  ScoreSettings settings;  // the CLI's --samples, --penumbra, --sides and --receivers, checked as it checks them
  settings.samples = samples;
  settings.penumbra = penumbra;
  settings.sides = sides;
  settings.receivers = receivers;
  ScoreOptions options = resolve_score_settings(settings);
  options.instances = scene.instances;  // a scene file's receiving copies (--instances)
  options.scatter = resolve_scatter_request(scatter);  // --optics and its knobs, as the CLI resolves them
  if (ground.plane) {  // checked by ground_grid as the CLI's flags are
    options.ground_plane = GroundPlaneOptions{};
    options.ground_plane->z_m = ground.z_m;
    options.ground_plane->cells_long_side = ground.cells;
    options.ground_plane->samples_per_side = ground.samples;
  }
  PlantScore s;
  std::vector<std::pair<std::string, std::vector<double>>> faces;
  PythonResult r;
  {
    nb::gil_scoped_release release;
    std::shared_lock<std::shared_mutex> lock(scene.mutex);
    const std::vector<uint8_t> receiver = plant_receivers(scene.plant, options);
    s = trace_plant(scene.plant, receiver, sky.source, options);
    faces = face_properties(s);
    if (s.scatter)  // per face, the light arriving (direct + scattered), for CARIBU's Ei_sup and Ei_inf
      for (const BandTransport& b : s.scatter->bands) {
        std::vector<double> front, back;
        for (std::size_t t = 0; t < b.triangles.size(); ++t) {
          front.push_back(s.receiver[t] ? b.triangles[t].front.incident_w() : 0.0);
          back.push_back(s.receiver[t] ? b.triangles[t].back.incident_w() : 0.0);
        }
        r.face_incident.emplace_back(b.band, std::make_pair(std::move(front), std::move(back)));
      }
    r.summary_json = score_summary_json(s, sky.source, options, 0.0);
    r.trace_seconds = s.seconds.trace;
  }
  for (auto& [name, values] : faces) r.triangle_columns.emplace_back(name, nb::cast(to_numpy(std::move(values))));
  r.leaf_columns = leaf_columns(s, sky.source);
  return r;
}

}  // namespace

void bind_plant(nb::module_& m) {
  nb::class_<PythonScene>(m, "_Scene")
      .def_static("from_arrays", &scene_from_arrays, nb::arg("vertices"), nb::arg("triangles"), nb::arg("leaf_ids"),
                  nb::arg("leaf_names"), nb::arg("refit"))
      .def_static("from_file", &scene_from_file, nb::arg("path"), nb::arg("up"), nb::arg("unit"),
                  nb::arg("north_deg"), nb::arg("refit"), nb::arg("periodic"), nb::arg("plot").none())
      .def_static("from_scene_file", &scene_from_scene_file, nb::arg("path"), nb::arg("instances"),
                  nb::arg("periodic"), nb::arg("plot").none())
      .def_prop_ro("periodic", [](const PythonScene& s) { return s.periodic; })
      .def_prop_ro("instances", [](const PythonScene& s) { return s.instances; })
      .def_prop_ro("is_scene", [](const PythonScene& s) { return s.plant.layout != nullptr; })
      .def("update_vertices", &update_vertices, nb::arg("vertices"))
      .def_prop_ro("refit", [](const PythonScene& s) { return s.refit; })
      // Arrays are fresh copies the caller owns (rv_policy::move: not views of the scene).
      .def_prop_ro("vertices", [](const PythonScene& s) { return positions_to_numpy(s.plant.mesh.positions); },
                   nb::rv_policy::move)
      .def_prop_ro("triangles", [](const PythonScene& s) {
        std::vector<int64_t> flat;
        for (const auto& t : s.plant.mesh.triangles) flat.insert(flat.end(), t.begin(), t.end());
        return to_numpy(std::move(flat), {s.plant.mesh.triangle_count(), 3});
      }, nb::rv_policy::move)
      .def_prop_ro("triangle_leaf", [](const PythonScene& s) {
        return to_numpy(std::vector<int64_t>(s.plant.mesh.triangle_leaf.begin(), s.plant.mesh.triangle_leaf.end()));
      }, nb::rv_policy::move)
      .def_prop_ro("source_face", [](const PythonScene& s) {
        const auto& f = s.plant.mesh.triangle_source_face;
        return to_numpy(std::vector<int64_t>(f.begin(), f.end()));
      }, nb::rv_policy::move)
      .def_prop_ro("leaf_names", &leaf_names)
      .def_prop_ro("leaf_ids", [](const PythonScene& s) { return to_numpy(leaf_output_ids(s.plant.mesh)); },
                   nb::rv_policy::move)
      .def_prop_ro("path", [](const PythonScene& s) { return s.plant.plant_path; })
      .def_prop_ro("bvh_seconds", [](const PythonScene& s) { return s.plant.bvh_seconds; })
      .def_prop_ro("warnings", [](const PythonScene& s) { return s.plant.report.warnings; })
      .def_prop_ro("leaf_source", [](const PythonScene& s) { return s.plant.report.leaf_source; });

  nb::class_<PythonResult>(m, "_Result")
      .def_ro("triangle_columns", &PythonResult::triangle_columns)
      .def_ro("leaf_columns", &PythonResult::leaf_columns)
      .def_ro("summary_json", &PythonResult::summary_json)
      .def_ro("trace_seconds", &PythonResult::trace_seconds)
      .def_prop_ro("face_incident", [](const PythonResult& r) {
        nb::dict d;
        for (const auto& [band, faces] : r.face_incident)
          d[band.c_str()] = nb::make_tuple(to_numpy(std::vector<double>(faces.first)),
                                           to_numpy(std::vector<double>(faces.second)));
        return d;
      });

  m.def("score",
        [](const PythonScene& scene, const PythonSky& sky, int samples, std::optional<int> penumbra,
           const std::string& sides, const std::string& receivers, std::optional<std::string> optics,
           std::optional<int> bounces, std::optional<double> scatter_tol, std::optional<int> scatter_rays,
           bool ground_plane, std::optional<double> ground_z, int ground_cells, int ground_samples) {
          return score(scene, sky, samples, penumbra, sides, receivers,
                       ScatterRequest{std::move(optics), bounces, scatter_tol, scatter_rays},
                       GroundPlaneRequest{ground_plane, ground_z, ground_cells, ground_samples});
        },
        nb::arg("scene"), nb::arg("sky"), nb::arg("samples"), nb::arg("penumbra").none(), nb::arg("sides"),
        nb::arg("receivers"),
        nb::arg("optics").none(), nb::arg("bounces").none(), nb::arg("scatter_tol").none(),
        nb::arg("scatter_rays").none(), nb::arg("ground_plane") = false, nb::arg("ground_z").none() = nb::none(),
        nb::arg("ground_cells") = 256, nb::arg("ground_samples") = 2);
}

}  // namespace skyleaf::python
