#include "skyleaf/score/weather_score.h"

#include "skyleaf/core/error.h"
#include "skyleaf/score/sun_clusters.h"
#include "skyleaf/score/weather_sensors.h"
#include "skyleaf/trace/flux_receivers.h"
#include "skyleaf/trace/daylight_coefficients.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>

namespace skyleaf {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

void clear_energies(WeatherScore& out, std::size_t leaves) {
  for (std::vector<double>* e : {&out.energy_sun_j, &out.energy_sky_j, &out.energy_ground_j, &out.par_sun_j,
                                 &out.par_sky_j, &out.par_ground_j})
    e->assign(leaves, 0.0);
}

void add_chunk_energies(WeatherScore& out, const WeatherChunk& chunk, const std::vector<double>& seconds) {
  const std::size_t leaves = out.energy_sun_j.size();
  SKYLEAF_CHECK(chunk.par.size() == chunk.count && seconds.size() == chunk.count && out.par_sun_j.size() == leaves);
  for (std::size_t s = 0; s < chunk.count; ++s) {
    const double dt = seconds[s];
    const ParFactors& f = chunk.par[s];
    for (std::size_t l = 0; l < leaves; ++l) {
      const std::size_t i = s * leaves + l;
      out.energy_sun_j[l] += chunk.sun_w[i] * dt;
      out.energy_sky_j[l] += chunk.sky_w[i] * dt;
      out.energy_ground_j[l] += chunk.ground_w[i] * dt;
      out.par_sun_j[l] += chunk.sun_w[i] * f.sun * dt;
      out.par_sky_j[l] += chunk.sky_w[i] * f.sky * dt;
      out.par_ground_j[l] += chunk.ground_w[i] * f.ground * dt;
    }
  }
}

void add_chunk_scatter_energies(WeatherScatterRun& run, const WeatherChunk& chunk) {
  const std::size_t width = run.model.width();
  SKYLEAF_CHECK(chunk.scatter_w.size() == chunk.count * width && chunk.seconds.size() == chunk.count &&
                chunk.scatter_group_w.size() == chunk.count * run.model.group_width());
  for (std::size_t s = 0; s < chunk.count; ++s) {
    const std::vector<double> step(chunk.scatter_w.begin() + static_cast<std::ptrdiff_t>(s * width),
                                   chunk.scatter_w.begin() + static_cast<std::ptrdiff_t>((s + 1) * width));
    for (std::size_t f = 0; f < width; ++f) run.energy_j[f] += step[f] * chunk.seconds[s];
    const std::size_t gw = run.model.group_width();
    for (std::size_t f = 0; f < gw; ++f) run.group_energy_j[f] += chunk.scatter_group_w[s * gw + f] * chunk.seconds[s];
    for (std::size_t b = 0; b < run.worst_step_balance_error.size(); ++b)
      run.worst_step_balance_error[b] =
          std::max(run.worst_step_balance_error[b], weather_scatter_balance_error(run.model, step, b));
  }
}

void add_chunk_sensor_energies(WeatherScore& out, const WeatherChunk& chunk) {
  const std::size_t points = out.sensor_energy_j_m2.size();
  SKYLEAF_CHECK(chunk.sensors.size() == chunk.count * points && chunk.seconds.size() == chunk.count);
  for (std::size_t s = 0; s < chunk.count; ++s) {
    const double dt = chunk.seconds[s];
    const ParFactors& f = chunk.par[s];
    for (std::size_t i = 0; i < points; ++i) {
      const SensorLight& e = chunk.sensors[s * points + i];
      SensorLight& sw = out.sensor_energy_j_m2[i];
      SensorLight& par = out.sensor_par_j_m2[i];
      sw.sun_w_m2 += e.sun_w_m2 * dt;
      sw.sky_w_m2 += e.sky_w_m2 * dt;
      sw.ground_w_m2 += e.ground_w_m2 * dt;
      sw.sky_open_w_m2 += e.sky_open_w_m2 * dt;
      sw.sun_seen_w_m2 += e.sun_seen_w_m2 * dt;
      par.sun_w_m2 += e.sun_w_m2 * f.sun * dt;
      par.sky_w_m2 += e.sky_w_m2 * f.sky * dt;
      par.ground_w_m2 += e.ground_w_m2 * f.ground * dt;
    }
  }
}

std::vector<LeafFlux> receiving_leaves(const Mesh& mesh, const std::vector<uint8_t>& receiver) {
  FluxResult zero;
  zero.triangles.assign(mesh.triangle_count(), TriangleFlux{});
  return leaf_fluxes(mesh, zero, receiver);
}

std::vector<std::size_t> weather_window(const WeatherSeries& w, const std::optional<UtcTime>& from,
                                        const std::optional<UtcTime>& to) {
  if (from && to && !(to->unix_seconds > from->unix_seconds))
    throw InputError("--to (" + format_utc_time(*to) + ") must be after --from (" + format_utc_time(*from) + ")");
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < w.steps.size(); ++i) {
    const WeatherStep& s = w.steps[i];
    if (from && s.end.unix_seconds <= from->unix_seconds) continue;
    if (to && s.start.unix_seconds >= to->unix_seconds) continue;
    out.push_back(i);
  }
  if (out.empty())
    throw InputError(w.source + ": no weather step lies in " + (from ? format_utc_time(*from) : "the start") + " … " +
                     (to ? format_utc_time(*to) : "the end"));
  // A typical-year file keeps file order, not time order, across its months: runs are
  // in file order, which is time order within each month.
  return out;
}

WeatherScore score_weather(const PreparedPlant& plant, const std::vector<uint8_t>& receiver,
                           const WeatherSeries& weather, const std::vector<std::size_t>& steps,
                           const WeatherScoreOptions& options, const WeatherChunkSink& sink) {
  SKYLEAF_CHECK_MSG(plant.scene, "score_weather needs the plant's scene built");
  const Mesh& mesh = plant.mesh;
  WeatherScore out;
  out.steps = steps;
  out.layout = plant.layout;
  if (const PeriodicTile* tile = plant.scene->periodic_tile()) out.periodic_tile = *tile;
  const uint64_t segments_before = plant.scene->periodic_segments();
  out.leaves = receiving_leaves(mesh, receiver);
  for (const LeafFlux& l : out.leaves) out.leaf_ids.push_back(leaf_output_id(mesh, l.leaf));
  const std::size_t leaves = out.leaves.size();
  clear_energies(out, leaves);

  const SkyBasis basis = sky_basis(options.sky.faces, options.sky.quadrature_sub_levels);
  out.skies.resize(steps.size());

  // The geometry against the p faces and the ground, once.
  auto t0 = std::chrono::steady_clock::now();
  std::vector<Vec3> directions = basis.directions;
  for (const Vec3& d : ground_directions(basis, options.sky.ground)) directions.push_back(d);
  const DaylightCoefficients sky_c = daylight_coefficients(mesh, receiver, directions, *plant.scene, options.flux);
  out.rays += sky_c.rays;
  const std::size_t p = basis.faces;
  // The ground is uniform: its coefficients fold into one number per leaf, the flux of
  // a ground whose downward plane gets 1 W m-2.
  const std::vector<Vec3> ground_moments = unit_ground_moments(basis, options.sky.ground);
  std::vector<double> unit_ground_w(leaves, 0.0);
  for (std::size_t l = 0; l < leaves; ++l)
    for (std::size_t k = 0; k < ground_moments.size(); ++k)
      unit_ground_w[l] += glm::dot(ground_moments[k], sky_c.at(out.leaves[l].leaf, p + k));
  for (double& g : unit_ground_w) g = std::max(0.0, g);
  out.coefficient_seconds = seconds_since(t0);
  // The scattering's coefficients (--optics): its own trace of every face, so that the
  // leaves' direct numbers stay exactly what they are without.
  // The scattering's traces walk a periodic tile too: kept out of the leaves' segments
  // (the summary's per ray), as the sensors' are.
  uint64_t scatter_segments = plant.scene->periodic_segments();
  if (options.scatter) {
    std::vector<std::size_t> reported;
    for (const LeafFlux& l : out.leaves) reported.push_back(l.leaf);
    out.scatter.emplace();
    out.scatter->model =
        weather_scatter_model(plant, reported, directions, p, ground_moments, options.flux, *options.scatter);
    out.scatter->energy_j.assign(out.scatter->model.width(), 0.0);
    out.scatter->group_energy_j.assign(out.scatter->model.group_width(), 0.0);
    out.scatter->worst_step_balance_error.assign(out.scatter->model.shares.size(), 0.0);
  }
  scatter_segments = plant.scene->periodic_segments() - scatter_segments;
  // The sensors against the same directions, traced apart so the leaves' numbers stay.
  t0 = std::chrono::steady_clock::now();
  const std::vector<SensorPoint>& sensor_points = options.sensor_points;
  const double sensor_offset_m = shadow_ray_geometry(mesh, options.flux.ray_offset_m, *plant.scene).offset_m;
  WeatherSensorCoefficients sensor_c;
  // The sensors' periodic segments are kept out of the leaves' (the summary's per ray).
  uint64_t sensor_segments = plant.scene->periodic_segments();
  if (!sensor_points.empty())
    sensor_c = weather_sensor_coefficients(sensor_points, directions, p, ground_moments, *plant.scene, sensor_offset_m);
  out.sensor_energy_j_m2.assign(sensor_points.size(), SensorLight{});
  out.sensor_par_j_m2.assign(sensor_points.size(), SensorLight{});
  sensor_segments = plant.scene->periodic_segments() - sensor_segments;
  out.sensor_seconds += seconds_since(t0);
  // The suns' coefficients, cluster-major (clusters × receiving leaves): kept for the
  // run, since a later step may fall into any earlier cluster.
  SunClusters clusters(options.sun_merge_deg);
  std::vector<Vec3> sun_c;
  std::size_t traced_suns = 0;

  for (std::size_t first = 0; first < steps.size(); first += options.chunk_steps) {
    const std::size_t count = std::min(options.chunk_steps, steps.size() - first);
    WeatherChunk chunk;
    chunk.first = first;
    chunk.count = count;
    chunk.sun_w.assign(count * leaves, 0.0);
    chunk.sky_w.assign(count * leaves, 0.0);
    chunk.ground_w.assign(count * leaves, 0.0);
    // The chunk's skies (the expensive part under Perez), in parallel: only a chunk's
    // face moments are ever held, p × chunk_steps of them.
    t0 = std::chrono::steady_clock::now();
    tbb::parallel_for(first, first + count,
                      [&](std::size_t i) { out.skies[i] = weather_step_sky(weather, steps[i], basis, options.sky); });
    for (std::size_t i = first; i < first + count; ++i)
      if (std::abs(out.skies[i].horizontal_error) > out.worst_horizontal_error) {
        out.worst_horizontal_error = std::abs(out.skies[i].horizontal_error);
        out.worst_step = i;
      }
    out.sky_seconds += seconds_since(t0);
    // The chunk's suns into clusters, in step order; the new clusters traced together.
    t0 = std::chrono::steady_clock::now();
    std::vector<Vec3> new_suns;
    std::vector<std::size_t> sun_of_step(count, SIZE_MAX);
    for (std::size_t s = 0; s < count; ++s)
      if (out.skies[first + s].sun_excitance_w_m2 > 0.0) {
        sun_of_step[s] = clusters.assign(out.skies[first + s].sun);
        if (sun_of_step[s] == traced_suns + new_suns.size()) new_suns.push_back(clusters.representative(sun_of_step[s]));
      }
    if (!new_suns.empty()) {
      const DaylightCoefficients c = daylight_coefficients(mesh, receiver, new_suns, *plant.scene, options.flux);
      out.rays += c.rays;
      for (std::size_t k = 0; k < new_suns.size(); ++k)
        for (std::size_t l = 0; l < leaves; ++l) sun_c.push_back(c.at(out.leaves[l].leaf, k));
      traced_suns += new_suns.size();
    }
    out.sun_seconds += seconds_since(t0);
    if (out.scatter) {
      const uint64_t at = plant.scene->periodic_segments();
      add_weather_scatter_suns(out.scatter->model, plant, new_suns, options.flux);
      scatter_segments += plant.scene->periodic_segments() - at;
    }
    t0 = std::chrono::steady_clock::now();
    const uint64_t segments_at = plant.scene->periodic_segments();
    add_sensor_suns(sensor_c, new_suns, *plant.scene, sensor_offset_m);
    sensor_segments += plant.scene->periodic_segments() - segments_at;
    chunk.sensors.assign(count * sensor_points.size(), SensorLight{});
    tbb::parallel_for(std::size_t{0}, count, [&](std::size_t s) {
      for (std::size_t i = 0; i < sensor_points.size(); ++i)
        chunk.sensors[s * sensor_points.size() + i] = sensor_step_light(sensor_c, i, out.skies[first + s], sun_of_step[s]);
    });
    out.sensor_seconds += seconds_since(t0);
    const std::size_t scatter_width = out.scatter ? out.scatter->model.width() : 0;
    const std::size_t group_width = out.scatter ? out.scatter->model.group_width() : 0;
    chunk.scatter_w.assign(count * scatter_width, 0.0);
    chunk.scatter_group_w.assign(count * group_width, 0.0);
    tbb::parallel_for(std::size_t{0}, count, [&](std::size_t s) {
      StepSky& sky = out.skies[first + s];
      if (out.scatter) {
        const std::vector<double> v = weather_scatter_step(out.scatter->model, sky, sun_of_step[s]);
        const auto tail = v.begin() + static_cast<std::ptrdiff_t>(scatter_width);
        std::copy(v.begin(), tail, chunk.scatter_w.begin() + static_cast<std::ptrdiff_t>(s * scatter_width));
        std::copy(tail, v.end(), chunk.scatter_group_w.begin() + static_cast<std::ptrdiff_t>(s * group_width));
      }
      for (std::size_t l = 0; l < leaves; ++l) {
        const std::size_t leaf = out.leaves[l].leaf;
        double diffuse = 0.0;
        for (std::size_t k = 0; k < sky.face_moment_w_m2.size(); ++k)
          diffuse += glm::dot(sky.face_moment_w_m2[k], sky_c.at(leaf, k));
        chunk.sky_w[s * leaves + l] = std::max(0.0, diffuse);
        chunk.ground_w[s * leaves + l] = sky.ground_excitance_w_m2 * unit_ground_w[l];
        if (sun_of_step[s] != SIZE_MAX)  // along the step's own sun: see score_weather's note
          chunk.sun_w[s * leaves + l] =
              sky.sun_excitance_w_m2 * std::max(0.0, glm::dot(sky.sun, sun_c[sun_of_step[s] * leaves + l]));
      }
      sky.face_moment_w_m2.clear();
      sky.face_moment_w_m2.shrink_to_fit();
    });
    std::vector<double>& seconds = chunk.seconds;
    for (std::size_t s = 0; s < count; ++s) {
      const WeatherStep& step = weather.steps[steps[first + s]];
      const StepSky& sky = out.skies[first + s];
      seconds.push_back(step.end.unix_seconds - step.start.unix_seconds);
      chunk.par.push_back(
          step_par_factors(step.dhi_w_m2, sky.sun_excitance_w_m2 * std::max(0.0, sky.sun.z), sky.sun_zenith_rad));
    }
    add_chunk_energies(out, chunk, seconds);
    add_chunk_sensor_energies(out, chunk);
    if (out.scatter) add_chunk_scatter_energies(*out.scatter, chunk);
    for (std::size_t s = 0; s < count; ++s)
      out.sun_excitance_j_m2 += out.skies[first + s].sun_excitance_w_m2 * seconds[s];
    if (sink) sink(chunk);
  }
  out.sun_directions = clusters.size();
  out.sun_grid_faces = clusters.grid_faces();
  out.sun_cell_radius_deg = clusters.cell_radius_deg();
  out.periodic_segments = plant.scene->periodic_segments() - segments_before - sensor_segments - scatter_segments;
  out.sensor_rays = sensor_c.rays;
  if (out.scatter) {  // the coefficients are of no use once the steps are done
    WeatherScatterModel& m = out.scatter->model;
    m.weights = {};
    m.sky.values = {};
    m.suns = {};
  }
  return out;
}

}  // namespace skyleaf
