#include "skyleaf/score/scatter_weather_output.h"

#include "skyleaf/core/csv_format.h"
#include "skyleaf/core/error.h"
#include "skyleaf/score/scatter_output.h"

#include <algorithm>
#include <sstream>

namespace skyleaf {

namespace {

/// The scene's terms in ResponseColumns order after the leaves, and what each is.
struct SceneTerm {
  const char* name;
  const char* what;
};
constexpr SceneTerm kSceneTerms[] = {
    {"incident", "direct light on every face of the plant"},
    {"absorbed_leaves", "absorbed by the reported leaves (direct and scattered)"},
    {"absorbed_other", "absorbed by other organs and instanced copies"},
    {"absorbed_ground", "scattered down and absorbed by the black ground below"},
    {"escaped", "scattered to the sky"},
    {"in_flight", "left the faces after the last bounce, not carried on"},
};

/// A band's six scene terms from its functionals (absorbed_leaves summed over leaves).
std::vector<double> scene_terms(const ResponseColumns& c, const double* v) {
  double leaves = 0.0;
  for (std::size_t i = 0; i < c.leaves; ++i) leaves += v[ResponseColumns::leaf_absorbed(i)];
  return {v[c.incident()], leaves, v[c.absorbed_other()], v[c.absorbed_ground()], v[c.escaped()], v[c.in_flight()]};
}

}  // namespace

ScatterSeriesVariables define_scatter_series(NetcdfFile& f, int time, int leaf, std::size_t leaves,
                                             const ScatterSettings& settings) {
  ScatterSeriesVariables v;
  v.leaves = leaves;
  v.columns.leaves = leaves;
  for (const OpticsBand& b : settings.optics.bands) {
    const std::string p = band_column_prefix(b.name), of = " (band " + b.name + "), mean over the step";
    v.scattered.push_back(f.variable(p + "_scattered_w", {time, leaf},
                                     {{"units", "W"}, {"long_name", "light scattered onto the leaf by the plant" + of}}));
    v.error.push_back(f.variable(p + "_scattered_error_w", {time, leaf},
                                 {{"units", "W"},
                                  {"long_name", "standard error of " + p + "_scattered_w from its ray groups (0: none)" + of}}));
    v.absorbed.push_back(f.variable(p + "_absorbed_w", {time, leaf},
                                    {{"units", "W"}, {"long_name", "absorbed by the leaf, direct and scattered" + of}}));
    std::vector<int> scene;
    for (const SceneTerm& t : kSceneTerms)
      scene.push_back(f.variable(p + "_scene_" + t.name + "_w", {time}, {{"units", "W"}, {"long_name", t.what + of}}));
    v.scene.push_back(scene);
  }
  return v;
}

void write_scatter_series(NetcdfFile& f, const ScatterSeriesVariables& v, const WeatherChunk& c) {
  const std::size_t bands = v.scattered.size(), cols = v.columns.count(), width = bands * cols;
  const std::size_t gw = c.count == 0 ? 0 : c.scatter_group_w.size() / c.count, groups = gw / (bands * v.leaves);
  SKYLEAF_CHECK(c.scatter_w.size() == c.count * width && c.scatter_group_w.size() == c.count * groups * bands * v.leaves);
  std::vector<double> errors(c.count * bands * v.leaves, 0.0);  // [s][b][leaf]
  for (std::size_t s = 0; s < c.count; ++s) {
    const std::vector<double> e = weather_scatter_errors(bands, groups, v.leaves, c.scatter_group_w.data() + s * gw);
    std::copy(e.begin(), e.end(), errors.begin() + static_cast<std::ptrdiff_t>(s * e.size()));
  }
  for (std::size_t b = 0; b < v.scattered.size(); ++b) {
    std::vector<double> scattered(c.count * v.leaves), absorbed(c.count * v.leaves), error(c.count * v.leaves);
    std::vector<std::vector<double>> scene(std::size(kSceneTerms), std::vector<double>(c.count));
    for (std::size_t s = 0; s < c.count; ++s) {
      const double* x = &c.scatter_w[s * width + b * cols];
      for (std::size_t l = 0; l < v.leaves; ++l) {
        scattered[s * v.leaves + l] = x[ResponseColumns::leaf_scattered(l)];
        absorbed[s * v.leaves + l] = x[ResponseColumns::leaf_absorbed(l)];
        error[s * v.leaves + l] = errors[(s * v.scattered.size() + b) * v.leaves + l];
      }
      const std::vector<double> terms = scene_terms(v.columns, x);
      for (std::size_t t = 0; t < terms.size(); ++t) scene[t][s] = terms[t];
    }
    f.write_rows(v.scattered[b], c.first, c.count, scattered.data());
    f.write_rows(v.absorbed[b], c.first, c.count, absorbed.data());
    f.write_rows(v.error[b], c.first, c.count, error.data());
    for (std::size_t t = 0; t < scene.size(); ++t) f.write_rows(v.scene[b][t], c.first, c.count, scene[t].data());
  }
}

std::string scatter_weather_header(const WeatherScatterRun& run) {
  std::string h;
  for (const OpticsBand& b : run.model.settings.optics.bands) {
    const std::string p = band_column_prefix(b.name);
    h += "," + p + "_direct_mj," + p + "_scattered_mj," + p + "_scattered_error_mj," + p + "_absorbed_mj";
  }
  return h;
}

std::string scatter_weather_cells(const WeatherScatterRun& run, std::size_t leaf, double direct_shortwave_j) {
  return scatter_weather_cells(run.model, run.energy_j, run.group_energy_j, leaf, direct_shortwave_j);
}

std::string scatter_weather_cells(const WeatherScatterModel& m, const std::vector<double>& energy_j,
                                  const std::vector<double>& group_energy_j, std::size_t leaf,
                                  double direct_shortwave_j) {
  const std::size_t cols = m.columns.count();
  SKYLEAF_CHECK(energy_j.size() == m.width() && group_energy_j.size() == m.group_width());
  const std::vector<double> error = weather_scatter_errors(m, group_energy_j.data());
  std::ostringstream os;
  for (std::size_t b = 0; b < m.shares.size(); ++b) {
    const double* e = &energy_j[b * cols];
    os << ',' << csv_number(m.shares[b] * direct_shortwave_j * 1e-6) << ','
       << csv_number(e[ResponseColumns::leaf_scattered(leaf)] * 1e-6) << ','
       << csv_number(error[b * m.columns.leaves + leaf] * 1e-6) << ','
       << csv_number(e[ResponseColumns::leaf_absorbed(leaf)] * 1e-6);
  }
  return os.str();
}

nlohmann::json scatter_weather_summary(const WeatherScatterRun& run) {
  const WeatherScatterModel& m = run.model;
  const std::size_t cols = m.columns.count();
  nlohmann::json bands = nlohmann::json::object();
  for (std::size_t b = 0; b < m.shares.size(); ++b) {
    const std::vector<double> terms = scene_terms(m.columns, &run.energy_j[b * cols]);
    nlohmann::json energy = nlohmann::json::object();
    for (std::size_t t = 0; t < terms.size(); ++t) energy[std::string(kSceneTerms[t].name) + "_mj"] = terms[t] * 1e-6;
    energy["balance_error"] = weather_scatter_balance_error(m, run.energy_j, b);
    bands[m.settings.optics.bands[b].name] = {{"share", m.shares[b]},
                                              {"bounces", m.bounces[b]},
                                              {"converged", m.converged[b] != 0},
                                              {"energy", energy},
                                              {"worst_step_balance_error", run.worst_step_balance_error[b]}};
  }
  return {{"method", "the scattering's response per unit direct light on each face (the transport's adjoint, run "
                     "once per band over rays traced once), traced against the weather basis and each traced sun: "
                     "every step's scattered light is a dot product of its sky, ground and sun with those "
                     "coefficients (docs/scattering.md, 'Over a season')"},
          {"rays_per_face", m.settings.rays_per_face},
          {"max_bounces", m.settings.max_bounces},
          {"tolerance", m.settings.tolerance},
          {"stopping_rule", "a band stops after the bounce that raised no reported leaf's response to any face by "
                            "more than the tolerance of its incident response there: for every step at once, no "
                            "leaf's incident light rose by more than the tolerance in that bounce"},
          {"error_groups", m.groups},
          {"error_note", "each B_scattered_error_* is the standard error (spread / sqrt(G)) of G interleaved groups "
                         "of every face's rays (ray k in group k mod G), each group's response run through the same "
                         "bounces and traced with the same coefficients as the functionals: one trace, G x leaves "
                         "more columns per band; 0 and error_groups 0 where not estimated (--scatter-rays < 2G, "
                         "--bounces 0)"},
          {"rays", m.scatter_rays},
          {"coefficient_rays", m.coefficient_rays},
          {"seconds", {{"rays", m.trace_seconds}, {"responses", m.response_seconds}, {"coefficients", m.coefficient_seconds}}},
          {"ground", "no ground grid with weather: the sky's ground light is direct light (at the weather's albedo), "
                     "and light scattered down that meets nothing is absorbed by a black ground (absorbed_ground); "
                     "the optics file's ground albedo is not used"},
          {"instanced_copies", m.instanced_copies},
          {"instanced_copies_rule", "with --optics a scene's copies are all written out (instanced_copies 0): "
                                    "each reflects and transmits with its own optics; its triangles are not "
                                    "reported unless they receive, and what they absorb is absorbed_other"},
          {"bands_of_the_light", "each band's direct light is its share of the step's shortwave sun, sky and ground "
                                 "(the optics file's share, not the per-step PAR split of --quantity par)"},
          {"bands", bands}};
}

}  // namespace skyleaf
