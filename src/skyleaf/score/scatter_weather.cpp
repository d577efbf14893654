#include "skyleaf/score/scatter_weather.h"

#include "skyleaf/core/error.h"
#include "skyleaf/scatter/scatter_rays.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace skyleaf {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

WeatherScatterModel weather_scatter_model(const PreparedPlant& plant, const std::vector<std::size_t>& leaves,
                                          const std::vector<Vec3>& directions, std::size_t sky_faces,
                                          const std::vector<Vec3>& ground_moments, const FluxOptions& flux,
                                          const ScatterSettings& settings) {
  SKYLEAF_CHECK(plant.scene && directions.size() == sky_faces + ground_moments.size());
  const Mesh& mesh = plant.mesh;
  WeatherScatterModel m;
  m.settings = settings;
  m.resolved = resolve_optics(settings.optics, mesh, plant.layout.get());
  for (const OpticsBand& b : settings.optics.bands) m.shares.push_back(b.share);
  auto t0 = std::chrono::steady_clock::now();
  ScatterRayOptions ray_options;
  ray_options.rays_per_face = settings.rays_per_face;
  const ScatterRays rays = trace_scatter_rays(mesh, emitting_nodes(mesh, m.resolved.bands, {}), *plant.scene, ray_options);
  m.scatter_rays = rays.rays;
  m.instanced_copies = plant.scene->instance_count();
  m.trace_seconds = seconds_since(t0);
  ScatterOptions options;
  options.tolerance = settings.tolerance;
  options.max_bounces = settings.max_bounces;
  m.columns.leaves = leaves.size();
  const std::size_t nodes = 2 * mesh.triangle_count(), c = m.columns.count(), L = leaves.size();
  std::vector<ScatterResponse> responses;
  for (std::size_t b = 0; b < m.resolved.bands.size(); ++b) {
    responses.push_back(scatter_response(mesh, rays, m.resolved.bands[b], leaves, options));
    const ScatterResponse& r = responses.back();
    m.bounces.push_back(r.bounces);
    m.converged.push_back(r.converged);
    m.response_seconds += r.seconds;
  }
  // The error's groups only where every band has them (the ray set is the same, so a
  // band lacks them only when it ran no bounce).
  m.groups = static_cast<std::size_t>(responses.empty() ? 0 : responses.front().groups);
  for (const ScatterResponse& r : responses)
    if (static_cast<std::size_t>(r.groups) != m.groups) m.groups = 0;
  const std::size_t width = m.width(), traced = m.traced_width(), G = m.groups;
  m.weights.assign(nodes * traced, 0.0);
  for (std::size_t b = 0; b < responses.size(); ++b) {
    const ScatterResponse& r = responses[b];
    for (std::size_t n = 0; n < nodes; ++n) {
      std::copy_n(&r.weights[n * c], c, &m.weights[n * traced + b * c]);
      if (G > 0) std::copy_n(&r.group_scattered[n * G * L], G * L, &m.weights[n * traced + width + b * G * L]);
    }
  }
  responses.clear();
  t0 = std::chrono::steady_clock::now();
  m.sky_faces = sky_faces;
  m.sky = weighted_daylight_coefficients(mesh, m.weights, traced, directions, *plant.scene, flux);
  m.coefficient_rays += m.sky.rays;
  m.unit_ground.assign(traced, 0.0);
  for (std::size_t f = 0; f < traced; ++f)
    for (std::size_t k = 0; k < ground_moments.size(); ++k)
      m.unit_ground[f] += glm::dot(ground_moments[k], m.sky.at(sky_faces + k, f));
  m.coefficient_seconds = seconds_since(t0);
  return m;
}

void add_weather_scatter_suns(WeatherScatterModel& m, const PreparedPlant& plant, const std::vector<Vec3>& suns,
                              const FluxOptions& flux) {
  if (suns.empty()) return;
  const auto t0 = std::chrono::steady_clock::now();
  const WeightedCoefficients c = weighted_daylight_coefficients(plant.mesh, m.weights, m.traced_width(), suns, *plant.scene, flux);
  m.suns.insert(m.suns.end(), c.values.begin(), c.values.end());
  m.sun_count += suns.size();
  m.coefficient_rays += c.rays;
  m.coefficient_seconds += seconds_since(t0);
}

std::vector<double> weather_scatter_step(const WeatherScatterModel& m, const StepSky& sky, std::size_t sun) {
  const std::size_t width = m.width(), traced = m.traced_width(), c = m.columns.count();
  const std::size_t per_band_groups = m.groups * m.columns.leaves;
  std::vector<double> v(traced, 0.0);
  for (std::size_t f = 0; f < traced; ++f) {
    double s = 0.0;
    for (std::size_t k = 0; k < sky.face_moment_w_m2.size(); ++k) s += glm::dot(sky.face_moment_w_m2[k], m.sky.at(k, f));
    s += sky.ground_excitance_w_m2 * m.unit_ground[f];
    if (sun != SIZE_MAX) s += sky.sun_excitance_w_m2 * glm::dot(sky.sun, m.suns[sun * traced + f]);
    v[f] = m.shares[f < width ? f / c : (f - width) / per_band_groups] * s;
  }
  for (std::size_t b = 0; b < m.shares.size(); ++b)
    for (std::size_t f = 0; f < 2 * m.columns.leaves; ++f) v[b * c + f] = std::max(0.0, v[b * c + f]);
  for (std::size_t f = width; f < traced; ++f) v[f] = std::max(0.0, v[f]);
  return v;
}

std::vector<double> weather_scatter_errors(const WeatherScatterModel& m, const double* g) {
  return weather_scatter_errors(m.shares.size(), m.groups, m.columns.leaves, g);
}

std::vector<double> weather_scatter_errors(std::size_t bands, std::size_t G, std::size_t L, const double* g) {
  std::vector<double> e(bands * L, 0.0);
  if (G < 2) return e;
  const double gd = static_cast<double>(G);
  for (std::size_t b = 0; b < bands; ++b)
    for (std::size_t i = 0; i < L; ++i) {
      double mean = 0.0, var = 0.0;
      for (std::size_t k = 0; k < G; ++k) mean += g[(b * G + k) * L + i];
      mean /= gd;
      for (std::size_t k = 0; k < G; ++k) var += (g[(b * G + k) * L + i] - mean) * (g[(b * G + k) * L + i] - mean);
      e[b * L + i] = std::sqrt(var / (gd - 1.0) / gd);
    }
  return e;
}

double weather_scatter_balance_error(const WeatherScatterModel& m, const std::vector<double>& v, std::size_t band) {
  const ResponseColumns& c = m.columns;
  const double* b = &v[band * c.count()];
  const double incident = b[c.incident()];
  if (!(incident > 0.0)) return 0.0;
  double out = b[c.absorbed_other()] + b[c.absorbed_ground()] + b[c.escaped()] + b[c.in_flight()];
  for (std::size_t i = 0; i < c.leaves; ++i) out += b[ResponseColumns::leaf_absorbed(i)];
  return std::abs(incident - out) / incident;
}

}  // namespace skyleaf
