#include "skyleaf/score/weather_output.h"

#include "skyleaf/core/csv_format.h"
#include "skyleaf/core/error.h"
#include "skyleaf/core/version.h"
#include "skyleaf/scatter/optics_summary.h"
#include "skyleaf/score/periodic_summary.h"
#include "skyleaf/score/scene_columns.h"

#include "skyleaf/weather/weather_summary_json.h"
#include "skyleaf/weather/weather_year.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <map>
#include <sstream>

namespace skyleaf {

WeatherStepColumns weather_step_columns(const WeatherSeries& weather, const std::vector<std::size_t>& steps) {
  WeatherStepColumns c;
  for (std::size_t s : steps) {
    const WeatherStep& step = weather.steps[s];
    c.time_s.push_back(step.sun_at().unix_seconds);
    c.bounds_s.push_back(step.start.unix_seconds);
    c.bounds_s.push_back(step.end.unix_seconds);
    c.ghi_w_m2.push_back(step.ghi_w_m2);
    c.dni_w_m2.push_back(step.dni_w_m2);
    c.dhi_w_m2.push_back(step.dhi_w_m2);
  }
  return c;
}

namespace {

double duration_s(const WeatherSeries& w, std::size_t step) {
  return w.steps[step].end.unix_seconds - w.steps[step].start.unix_seconds;
}

}  // namespace

WeatherSeriesWriter::WeatherSeriesWriter(const std::string& path, const WeatherSeries& w,
                                         const std::vector<std::size_t>& steps, const std::vector<LeafFlux>& leaves,
                                         const std::vector<int64_t>& leaf_ids, const WeatherScoreOptions& options,
                                         const SceneLayout* layout)
    : path_(path), file_(std::make_unique<NetcdfFile>(path)), quantity_(options.quantity) {
  NetcdfFile& f = *file_;
  if (leaves.empty()) throw InputError(path + ": no receiving leaf to write a time series of");
  const int time = f.dimension("time", steps.size());
  const int leaf = f.dimension("leaf", leaves.size());
  const int bounds = f.dimension("nv", 2);
  f.attribute("Conventions", "CF-1.8");
  f.attribute("title", "skyleaf: light per leaf and weather step");
  f.attribute("source", std::string("skyleaf ") + skyleaf_version());
  f.attribute("weather_file", w.source);
  f.attribute("station", w.station);
  f.attribute("sky_model", options.sky.model.name());
  f.attribute("sky_lights", std::to_string(options.sky.faces));
  f.attribute("ground", ground_rule_name(options.sky.ground));
  f.attribute("quantity", light_quantity_name(quantity_));
  if (quantity_ != LightQuantity::kShortwave)
    f.attribute("par_conversion", "PAR = 0.50 x shortwave (Szeicz 1974), split between sky and sun by Spitters et al. "
                                  "1986 eqs. 9-10; 4.57 umol per J of PAR (McCree 1972)");
  const std::string since = "seconds since 1970-01-01 00:00:00";
  const int t = f.variable("time", {time}, {{"units", since}, {"calendar", "standard"}, {"standard_name", "time"},
                                            {"long_name", "middle of the weather step (UTC)"}, {"bounds", "time_bnds"}});
  const int tb = f.variable("time_bnds", {time, bounds}, {{"units", since}, {"calendar", "standard"}});
  const int id = f.variable("leaf_id", {leaf}, {{"long_name", "leaf id, as in the leaves tables"}}, true);
  const int area = f.variable("leaf_area_m2", {leaf}, {{"units", "m2"}, {"long_name", "one-sided leaf area"}});
  int mesh = -1, instance = -1;
  if (layout) {  // a leaf id repeats in every copy of its mesh: these say which copy
    std::string names;
    for (const SceneMeshInfo& m : layout->meshes) names += (names.empty() ? "" : ",") + m.name;
    f.attribute("scene_file", layout->scene_path);
    f.attribute("mesh_names", names);
    mesh = f.variable("leaf_mesh", {leaf}, {{"long_name", "the leaf's mesh: 0-based index into the mesh_names attribute"}}, true);
    instance = f.variable("leaf_instance", {leaf}, {{"long_name", "the leaf's copy: 0-based row of its mesh's instance table"}}, true);
  }
  const int ghi = f.variable("ghi", {time}, {{"units", "W m-2"}, {"long_name", "global horizontal irradiance, mean over the step"}});
  const int dni = f.variable("dni", {time}, {{"units", "W m-2"}, {"long_name", "direct normal irradiance, mean over the step"}});
  const int dhi = f.variable("dhi", {time}, {{"units", "W m-2"}, {"long_name", "diffuse horizontal irradiance, mean over the step"}});
  zenith_ = f.variable("sun_zenith_deg", {time}, {{"units", "degree"}, {"long_name", "apparent sun zenith angle where the sun was placed"}});
  azimuth_ = f.variable("sun_azimuth_deg", {time}, {{"units", "degree"}, {"long_name", "sun azimuth, clockwise from north"}});
  state_ = f.variable("sun_placement", {time}, {{"long_name", "0 up at mid-step, 1 moved into the sunlit part, 2 below all step, 3 dark"}}, true);
  const QuantityUnits u = quantity_units(quantity_);
  const std::string flux = u.prefix + "flux_", flux_suffix = quantity_ == LightQuantity::kPpfd ? "_umol_s" : "_w";
  const std::string of = quantity_ == LightQuantity::kShortwave ? "" : quantity_ == LightQuantity::kPar ? " (PAR)" : " (photons)";
  const auto per_leaf = [&](const std::string& name, const std::string& units, const std::string& what) {
    return f.variable(name, {time, leaf}, {{"units", units}, {"long_name", what + of}});
  };
  sun_ = per_leaf(flux + "sun" + flux_suffix, u.flux, "direct beam intercepted by the leaf, mean over the step");
  sky_ = per_leaf(flux + "sky" + flux_suffix, u.flux, "diffuse sky light intercepted by the leaf, mean over the step");
  ground_ = per_leaf(flux + "ground" + flux_suffix, u.flux, "light from the ground intercepted by the leaf, mean over the step");
  const auto per_step = [&](const char* name, const char* what) {
    return f.variable(name, {time}, {{"units", "1"}, {"long_name", what}});
  };
  par_sun_ = per_step("par_per_shortwave_sun", "W of PAR per W of the step's direct beam (Spitters et al. 1986)");
  par_sky_ = per_step("par_per_shortwave_sky", "W of PAR per W of the step's diffuse sky light (Spitters et al. 1986)");
  par_ground_ = per_step("par_per_shortwave_ground", "W of PAR per W of the step's ground light");
  irradiance_ = per_leaf(quantity_ == LightQuantity::kShortwave ? "irradiance_w_m2"
                         : quantity_ == LightQuantity::kPar     ? "par_irradiance_w_m2"
                                                                : "ppfd_umol_m2_s",
                         u.irradiance, "intercepted flux per one-sided leaf area");
  if (options.scatter) scatter_ = define_scatter_series(f, time, leaf, leaves.size(), *options.scatter);
  f.end_definitions();
  const WeatherStepColumns columns = weather_step_columns(w, steps);
  f.write_rows(t, 0, steps.size(), columns.time_s.data());
  f.write_rows(tb, 0, steps.size(), columns.bounds_s.data());
  f.write_rows(ghi, 0, steps.size(), columns.ghi_w_m2.data());
  f.write_rows(dni, 0, steps.size(), columns.dni_w_m2.data());
  f.write_rows(dhi, 0, steps.size(), columns.dhi_w_m2.data());
  SKYLEAF_CHECK(leaf_ids.size() == leaves.size());
  const std::vector<long long> ids(leaf_ids.begin(), leaf_ids.end());
  for (const LeafFlux& l : leaves) leaf_area_m2_.push_back(l.leaf_area_m2);
  f.write_rows(id, 0, leaves.size(), ids.data());
  f.write_rows(area, 0, leaves.size(), leaf_area_m2_.data());
  if (layout) {
    std::vector<long long> mesh_of, instance_of;
    for (const LeafFlux& l : leaves) {
      const ScenePart& part = layout->parts[layout->leaf_part[l.leaf]];
      mesh_of.push_back(part.mesh);
      instance_of.push_back(part.instance);
    }
    f.write_rows(mesh, 0, leaves.size(), mesh_of.data());
    f.write_rows(instance, 0, leaves.size(), instance_of.data());
  }
}

void WeatherSeriesWriter::write(const WeatherChunk& c) {
  const std::size_t leaves = leaf_area_m2_.size();
  SKYLEAF_CHECK(c.par.size() == c.count);
  std::vector<double> irradiance(c.count * leaves, 0.0), sun(c.sun_w), sky(c.sky_w), ground(c.ground_w);
  for (std::size_t s = 0; s < c.count; ++s)
    for (std::size_t l = 0; l < leaves; ++l) {
      const std::size_t i = s * leaves + l;
      sun[i] = in_quantity(quantity_, c.sun_w[i], c.par[s].sun);
      sky[i] = in_quantity(quantity_, c.sky_w[i], c.par[s].sky);
      ground[i] = in_quantity(quantity_, c.ground_w[i], c.par[s].ground);
      irradiance[i] = leaf_area_m2_[l] > 0.0 ? (sun[i] + sky[i] + ground[i]) / leaf_area_m2_[l] : 0.0;
    }
  file_->write_rows(sun_, c.first, c.count, sun.data());
  file_->write_rows(sky_, c.first, c.count, sky.data());
  file_->write_rows(ground_, c.first, c.count, ground.data());
  file_->write_rows(irradiance_, c.first, c.count, irradiance.data());
  std::vector<double> fs, fk, fg;
  for (const ParFactors& f : c.par) {
    fs.push_back(f.sun);
    fk.push_back(f.sky);
    fg.push_back(f.ground);
  }
  file_->write_rows(par_sun_, c.first, c.count, fs.data());
  file_->write_rows(par_sky_, c.first, c.count, fk.data());
  file_->write_rows(par_ground_, c.first, c.count, fg.data());
  if (scatter_) write_scatter_series(*file_, *scatter_, c);
}

void WeatherSeriesWriter::commit(const WeatherScore& score) {
  std::vector<double> z, a;
  std::vector<long long> state;
  for (const StepSky& s : score.skies) {
    z.push_back(rad_to_deg(s.sun_zenith_rad));
    a.push_back(rad_to_deg(s.sun_azimuth_rad));
    state.push_back(static_cast<long long>(s.sun_state));
  }
  file_->write_rows(zenith_, 0, z.size(), z.data());
  file_->write_rows(azimuth_, 0, a.size(), a.data());
  file_->write_rows(state_, 0, state.size(), state.data());
  file_->commit();
}

std::string weather_leaves_csv(const WeatherScore& score, const WeatherSeries& w, LightQuantity q) {
  double seconds = 0.0;
  for (std::size_t s : score.steps) seconds += duration_s(w, s);
  // Shortwave: energy_*_mj, mean_irradiance_w_m2; PAR: par_energy_*_mj,
  // mean_par_irradiance_w_m2; PPFD: photons_*_mol, mean_ppfd_umol_m2_s.
  const std::string total_name = q == LightQuantity::kShortwave ? "energy" : q == LightQuantity::kPar ? "par_energy" : "photons";
  const std::string unit = q == LightQuantity::kPpfd ? "_mol" : "_mj";
  std::ostringstream os;
  os << scene_column_names(score.layout.get()) << "leaf_id,name,triangles,area_m2";
  for (const char* part : {"", "_sun", "_sky", "_ground"}) os << ',' << total_name << part << unit;
  os << (q == LightQuantity::kShortwave ? ",mean_irradiance_w_m2" : q == LightQuantity::kPar ? ",mean_par_irradiance_w_m2" : ",mean_ppfd_umol_m2_s")
     << (score.scatter ? scatter_weather_header(*score.scatter) : "") << '\n';
  const bool sw = q == LightQuantity::kShortwave;
  const double per_j = q == LightQuantity::kPpfd ? kMicromolPerJoulePar : 1.0;
  for (std::size_t l = 0; l < score.leaves.size(); ++l) {
    const LeafFlux& leaf = score.leaves[l];
    const double sun = (sw ? score.energy_sun_j[l] : score.par_sun_j[l]) * per_j;
    const double sky = (sw ? score.energy_sky_j[l] : score.par_sky_j[l]) * per_j;
    const double ground = (sw ? score.energy_ground_j[l] : score.par_ground_j[l]) * per_j;
    const double total = sun + sky + ground;
    os << scene_leaf_cells(score.layout.get(), leaf.leaf) << score.leaf_ids[l] << ',' << csv_text(leaf.name) << ',' << leaf.triangles << ',' << csv_number(leaf.leaf_area_m2) << ','
       << csv_number(total * 1e-6) << ',' << csv_number(sun * 1e-6) << ',' << csv_number(sky * 1e-6) << ','
       << csv_number(ground * 1e-6) << ','
       << csv_number(leaf.leaf_area_m2 > 0.0 && seconds > 0.0 ? total / leaf.leaf_area_m2 / seconds : 0.0);
    if (score.scatter)
      os << scatter_weather_cells(*score.scatter, l, score.energy_sun_j[l] + score.energy_sky_j[l] + score.energy_ground_j[l]);
    os << '\n';
  }
  return os.str();
}

std::string weather_summary_json(const WeatherScore& score, const WeatherSeries& w, const WeatherScoreOptions& o,
                                 const std::string& plant_path) {
  nlohmann::json j;
  j["program"] = "skyleaf";
  j["version"] = skyleaf_version();
  j["plant"] = plant_path;
  j["weather"] = weather_file_json(w);
  const WeatherStep& first = w.steps[score.steps.front()];
  const WeatherStep& last = w.steps[score.steps.back()];
  j["window"] = {{"steps", score.steps.size()},
                 {"file_in_time_order", in_time_order(w)},
                 {"first_step_start", format_utc_time(first.start)},
                 {"last_step_end", format_utc_time(last.end)}};
  std::map<std::string, std::size_t> states;
  std::size_t checked = 0;
  double dropped = 0.0, ghi = 0.0, dhi = 0.0, direct = 0.0;
  for (std::size_t i = 0; i < score.skies.size(); ++i) {
    const StepSky& s = score.skies[i];
    ++states[step_sun_name(s.sun_state)];
    checked += s.checked;
    const WeatherStep& step = w.steps[score.steps[i]];
    const double dt = duration_s(w, score.steps[i]);
    dropped += s.beam_dropped_w_m2 * dt;
    ghi += step.ghi_w_m2 * dt;
    dhi += step.dhi_w_m2 * dt;
    direct += s.sun_excitance_w_m2 * std::max(0.0, s.sun.z) * dt;
  }
  j["steps_by_sun_placement"] = states;
  j["sky"] = {{"model", o.sky.model.name()},
              {"lights", o.sky.faces},
              {"albedo", o.sky.albedo},
              {"ground", ground_rule_name(o.sky.ground)},
              {"worst_horizontal_error", score.worst_horizontal_error},
              {"steps_checked", checked},
              {"check_every", o.sky.check_every},
              {"worst_step_start", format_utc_time(w.steps[score.steps[score.worst_step]].start)},
              {"note", "each step's sky-face moments are scaled so that their horizontal irradiance is the step's DHI; "
                       "the error is the faces' quadrature against the hemisphere integral, before that scaling, "
                       "worst over the checked steps"}};
  std::size_t lit = 0;
  for (const StepSky& s : score.skies) lit += s.sun_excitance_w_m2 > 0.0;
  j["sun"] = {{"merge_deg", o.sun_merge_deg},
              {"grid_faces", score.sun_grid_faces},
              {"cell_radius_deg", score.sun_cell_radius_deg},
              {"lit_steps", lit},
              {"directions_traced", score.sun_directions},
              {"note", "each lit step's sun traced along the centre of its cell of a fixed sky grid (the coarsest "
                       "subdivision whose cells lie within merge_deg of their centre; none: every sun its own) and "
                       "lit along its own: shadows move by at most cell_radius_deg, unshaded planes are exact"}};
  j["energy_horizontal_mj_m2"] = {{"ghi_measured", ghi * 1e-6},
                                  {"dhi", dhi * 1e-6},
                                  {"direct_modelled", direct * 1e-6},
                                  {"beam_dropped", dropped * 1e-6}};
  j["quantity"] = light_quantity_name(o.quantity);
  j["par"] = {{"fraction_of_shortwave", kParFractionOfShortwave},
              {"diffuse_and_direct", "split per step by Spitters et al. 1986 eqs. 9-10; the ground at 0.50"},
              {"umol_per_joule", kMicromolPerJoulePar},
              {"sources", "Szeicz 1974 (J. Appl. Ecol. 11:617-636); Spitters, Toussaint & Goudriaan 1986 (Agric. For. "
                          "Meteorol. 38:217-229); McCree 1972 (Agric. Meteorol. 10:443-453)"}};
  if (score.layout) {
    nlohmann::json meshes = nlohmann::json::array();
    for (const SceneMeshInfo& m : score.layout->meshes)
      meshes.push_back({{"path", m.path},
                        {"name", m.name},
                        {"role", m.role == SceneRole::kReceiver ? "receiver" : "occluder"},
                        {"instances", m.instances},
                        {"instance_table", m.instances_path}});
    j["scene"] = {{"file", score.layout->scene_path}, {"parts", score.layout->parts.size()}, {"meshes", meshes}};
  }
  if (score.periodic_tile)
    j["periodic"] = nlohmann::json(periodic_summary(*score.periodic_tile, score.periodic_segments, score.rays));
  if (score.scatter) {
    j["optics"] = optics_summary_json(score.scatter->model.settings.optics, score.scatter->model.resolved);
    j["scattering"] = scatter_weather_summary(*score.scatter);
  }
  j["samples"] = o.flux.samples;
  j["rays"] = score.rays;
  j["seconds"] = {{"skies", score.sky_seconds}, {"sky_coefficients", score.coefficient_seconds}, {"suns", score.sun_seconds}};
  j["units"] = {{"flux", "W (mean over a step)"}, {"energy", "MJ"}, {"time", "UTC"}};
  const std::string text = j.dump(2);
  SKYLEAF_CHECK_MSG(text.find("null") == std::string::npos, "a non-finite number reached the weather summary");
  return text + "\n";
}

}  // namespace skyleaf
