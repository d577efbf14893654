#include "skyleaf/scatter/scatter_transport.h"

#include "skyleaf/core/error.h"
#include "skyleaf/scatter/node_optics.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

namespace skyleaf {
namespace {

enum Special { kSky, kDown, kOutside, kOther, kSpecials };

Special special_of(uint32_t destination) {
  switch (destination) {
    case kToSky: return kSky;
    case kToDown: return kDown;
    case kToGroundOutside: return kOutside;
    default: return kOther;
  }
}

/// One bounce as a sparse matrix, stored by destination: node d receives
/// Σ_j weight[j] · L[source[j]] (sources ascending), weight = rays from the source to d
/// over the source's rays in use. The destinations beyond the nodes are kept per emitter.
struct Operator {
  std::vector<uint64_t> first;  // per node, one more at the end
  std::vector<uint32_t> source;
  std::vector<double> weight;
  std::vector<std::array<double, kSpecials>> special;  // per emitter
};

/// The operator of the rays k ≡ group (mod groups) of every emitter (groups = 1: all).
Operator build_operator(const ScatterRays& r, uint64_t groups, uint64_t group) {
  const std::size_t nodes = r.node_count();
  Operator op;
  std::vector<uint64_t> count(nodes + 1, 0);
  // Pass 1: distinct (source, destination) pairs per destination. A source's rays to one
  // destination are counted once: the source's own marks reset for every emitter.
  std::vector<uint32_t> last_source(nodes, kToSky);
  for (std::size_t e = 0; e < r.emitters.size(); ++e)
    for (uint64_t k = group; k < r.first_ray[e + 1] - r.first_ray[e]; k += groups) {
      const uint32_t d = r.destination[r.first_ray[e] + k];
      if (d >= nodes || last_source[d] == r.emitters[e]) continue;
      last_source[d] = r.emitters[e];
      ++count[d + 1];
    }
  op.first.assign(nodes + 1, 0);
  for (std::size_t d = 0; d < nodes; ++d) op.first[d + 1] = op.first[d] + count[d + 1];
  op.source.assign(op.first[nodes], 0);
  op.weight.assign(op.first[nodes], 0.0);
  op.special.assign(r.emitters.size(), {});
  std::vector<uint64_t> end(op.first.begin(), op.first.end() - 1);
  std::vector<uint32_t> hits(nodes, 0);
  std::vector<uint32_t> touched;
  for (std::size_t e = 0; e < r.emitters.size(); ++e) {
    const uint64_t k_all = r.first_ray[e + 1] - r.first_ray[e];
    if (k_all <= group) continue;
    const double in_use = static_cast<double>((k_all - group + groups - 1) / groups);
    std::array<uint32_t, kSpecials> specials{};
    touched.clear();
    for (uint64_t k = group; k < k_all; k += groups) {
      const uint32_t d = r.destination[r.first_ray[e] + k];
      if (d >= nodes) {
        ++specials[special_of(d)];
        continue;
      }
      if (hits[d]++ == 0) touched.push_back(d);
    }
    for (uint32_t d : touched) {
      op.source[end[d]] = r.emitters[e];
      op.weight[end[d]++] = static_cast<double>(hits[d]) / in_use;
      hits[d] = 0;
    }
    for (int s = 0; s < kSpecials; ++s) op.special[e][static_cast<std::size_t>(s)] = specials[static_cast<std::size_t>(s)] / in_use;
  }
  return op;
}

struct Run {
  std::vector<double> scattered, absorbed;  // per node
  std::array<double, kSpecials> special{};
  std::vector<BounceShare> bounces;
  std::vector<double> leaf_scattered;
  bool converged = false;
  double in_flight_w = 0.0;
};

struct LeafMap {
  const Mesh& mesh;
  std::vector<double> sum(const std::vector<double>& node_values) const {
    std::vector<double> out(mesh.leaves.size(), 0.0);
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
      out[mesh.triangle_leaf[t]] += node_values[2 * t] + node_values[2 * t + 1];
    return out;
  }
};

Run run_bounces(const ScatterRays& r, const Operator& op, const NodeOptics& optics, const std::vector<double>& direct,
                const LeafMap& leaves, double tolerance, int max_bounces) {
  const std::size_t nodes = r.node_count(), t_nodes = 2 * r.triangle_count;
  Run run;
  run.scattered.assign(nodes, 0.0);
  run.absorbed.assign(nodes, 0.0);
  std::vector<double> leaving(nodes, 0.0), received = direct;
  std::vector<double> leaf_total = leaves.sum(direct);
  const auto absorb_and_leave = [&]() {
    for (std::size_t n = 0; n < nodes; ++n) run.absorbed[n] += optics.absorptance[n] * received[n];
    for (std::size_t n = 0; n < nodes; ++n) {
      double l = optics.reflectance[n] * received[n];
      if (n < t_nodes) l += optics.transmittance[n ^ 1u] * received[n ^ 1u];
      leaving[n] = l;
    }
  };
  const auto sum = [](const std::vector<double>& v, std::size_t from, std::size_t to) {
    double s = 0.0;
    for (std::size_t i = from; i < to; ++i) s += v[i];
    return s;
  };
  absorb_and_leave();
  for (int bounce = 1; bounce <= max_bounces; ++bounce) {
    BounceShare b;
    b.shot_w = sum(leaving, 0, nodes);
    if (!(b.shot_w > 0.0)) {
      run.converged = true;
      break;
    }
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nodes, 1024), [&](const tbb::blocked_range<std::size_t>& range) {
      for (std::size_t d = range.begin(); d < range.end(); ++d) {
        double s = 0.0;
        for (uint64_t j = op.first[d]; j < op.first[d + 1]; ++j) s += op.weight[j] * leaving[op.source[j]];
        received[d] = s;
      }
    });
    std::array<double, kSpecials> special{};
    for (std::size_t e = 0; e < r.emitters.size(); ++e)
      for (std::size_t s = 0; s < kSpecials; ++s) special[s] += op.special[e][s] * leaving[r.emitters[e]];
    for (std::size_t s = 0; s < kSpecials; ++s) run.special[s] += special[s];
    for (std::size_t n = 0; n < nodes; ++n) run.scattered[n] += received[n];
    b.to_triangles_w = sum(received, 0, t_nodes);
    b.to_ground_w = sum(received, t_nodes, nodes) + special[kOutside] + special[kDown];
    b.to_other_w = special[kOther];
    b.escaped_w = special[kSky];
    const std::vector<double> leaf_bounce = leaves.sum(received);
    for (std::size_t l = 0; l < leaf_total.size(); ++l) {
      leaf_total[l] += leaf_bounce[l];
      if (leaf_total[l] > 0.0) b.max_leaf_change = std::max(b.max_leaf_change, leaf_bounce[l] / leaf_total[l]);
    }
    absorb_and_leave();
    run.bounces.push_back(b);
    if (b.max_leaf_change <= tolerance) {
      run.converged = true;
      break;
    }
  }
  run.in_flight_w = sum(leaving, 0, nodes);
  run.leaf_scattered = leaves.sum(run.scattered);
  return run;
}

void check_power(double w, const std::string& what) {
  if (!(std::isfinite(w) && w >= 0.0)) throw InputError(what + ": direct power " + std::to_string(w) + " W: expected a finite value >= 0");
}

}  // namespace

double EnergyBalance::balance_error() const {
  if (!(incident_w > 0.0)) return 0.0;
  const double out = absorbed_leaves_w + absorbed_other_w + absorbed_ground_w + escaped_sky_w + in_flight_w;
  return std::abs(incident_w - out) / incident_w;
}

DirectLight direct_light(const FluxResult& flux, double share, const GroundMap* ground) {
  DirectLight d;
  d.triangles.reserve(flux.triangles.size());
  for (const TriangleFlux& f : flux.triangles) d.triangles.push_back({share * f.front_w, share * f.back_w});
  if (ground != nullptr) {
    const double area = ground->grid.cell_x_m * ground->grid.cell_y_m;
    for (const SensorLight& c : ground->cells) d.ground_cells_w.push_back(share * (c.sun_w_m2 + c.sky_w_m2) * area);
  }
  return d;
}

BandTransport scatter_band(const Mesh& mesh, const ScatterRays& rays, const BandOptics& optics, const DirectLight& direct,
                           const ScatterOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  SKYLEAF_CHECK_MSG(rays.triangle_count == mesh.triangle_count(), "the ray set is of another mesh");
  SKYLEAF_CHECK(mesh.triangle_leaf.size() == mesh.triangle_count());
  check_rays_cover(mesh, rays, optics);
  if (direct.triangles.size() != mesh.triangle_count())
    throw InputError("direct light: " + std::to_string(direct.triangles.size()) + " triangles, the mesh has " +
                     std::to_string(mesh.triangle_count()));
  const std::size_t cells = rays.ground ? rays.ground->cell_count() : 0;
  if (!direct.ground_cells_w.empty() && direct.ground_cells_w.size() != cells)
    throw InputError("direct light: " + std::to_string(direct.ground_cells_w.size()) + " ground cells, the grid has " +
                     std::to_string(cells));
  if (options.max_bounces < 0) throw InputError("--bounces " + std::to_string(options.max_bounces) + ": expected >= 0");
  if (!(options.tolerance >= 0.0 && std::isfinite(options.tolerance)))
    throw InputError("--scatter-tol " + std::to_string(options.tolerance) + ": expected a finite value >= 0");

  std::vector<double> direct_nodes(rays.node_count(), 0.0);
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    check_power(direct.triangles[t].front_w, "triangle " + std::to_string(t) + " front");
    check_power(direct.triangles[t].back_w, "triangle " + std::to_string(t) + " back");
    if (!(triangle_area(mesh, t) > 0.0) && direct.triangles[t].front_w + direct.triangles[t].back_w > 0.0)
      throw InputError("direct light: triangle " + std::to_string(t) + " has no area but receives power");
    direct_nodes[2 * t] = direct.triangles[t].front_w;
    direct_nodes[2 * t + 1] = direct.triangles[t].back_w;
  }
  for (std::size_t c = 0; c < direct.ground_cells_w.size(); ++c) {
    check_power(direct.ground_cells_w[c], "ground cell " + std::to_string(c));
    direct_nodes[2 * mesh.triangle_count() + c] = direct.ground_cells_w[c];
  }

  const NodeOptics node = node_optics(rays, optics);
  const LeafMap leaves{mesh};
  const Run full = run_bounces(rays, build_operator(rays, 1, 0), node, direct_nodes, leaves, options.tolerance,
                               options.max_bounces);

  BandTransport out;
  out.band = optics.band;
  out.rays = rays.rays;
  out.bounces = full.bounces;
  out.converged = full.converged;
  out.triangles.resize(mesh.triangle_count());
  EnergyBalance& e = out.energy;
  for (std::size_t n = 0; n < direct_nodes.size(); ++n) e.incident_w += direct_nodes[n];
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    FaceTransport* faces[2] = {&out.triangles[t].front, &out.triangles[t].back};
    for (std::size_t s = 0; s < 2; ++s) {
      faces[s]->direct_w = direct_nodes[2 * t + s];
      faces[s]->scattered_w = full.scattered[2 * t + s];
      faces[s]->absorbed_w = full.absorbed[2 * t + s];
      (mesh.leaves[mesh.triangle_leaf[t]].receiver ? e.absorbed_leaves_w : e.absorbed_other_w) += faces[s]->absorbed_w;
    }
  }
  for (std::size_t c = 0; c < cells; ++c) {
    const std::size_t n = 2 * mesh.triangle_count() + c;
    out.ground_cells.push_back({direct_nodes[n], full.scattered[n], full.absorbed[n]});
    e.absorbed_ground_w += full.absorbed[n];
  }
  e.absorbed_ground_w += full.special[kOutside] + full.special[kDown];
  e.ground_unmodelled_w = full.special[kDown];
  e.absorbed_other_w += full.special[kOther];
  e.escaped_sky_w = full.special[kSky];
  e.in_flight_w = full.in_flight_w;
  out.residual_rel = e.incident_w > 0.0 ? e.in_flight_w / e.incident_w : 0.0;
  for (BounceShare& b : out.bounces) b.share_of_incident = e.incident_w > 0.0 ? b.shot_w / e.incident_w : 0.0;

  const std::vector<double> leaf_direct = leaves.sum(direct_nodes), leaf_absorbed = leaves.sum(full.absorbed);
  out.leaves.resize(mesh.leaves.size());
  for (std::size_t l = 0; l < mesh.leaves.size(); ++l)
    out.leaves[l] = {leaf_direct[l], full.leaf_scattered[l], leaf_absorbed[l], 0.0, 0.0, 0.0};
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    LeafScatter& leaf = out.leaves[mesh.triangle_leaf[t]];
    leaf.scattered_front_w += full.scattered[2 * t];
    leaf.scattered_back_w += full.scattered[2 * t + 1];
  }

  // The groups run exactly the full run's bounces, so their spread is sampling alone.
  uint64_t k_min = std::numeric_limits<uint64_t>::max();
  for (std::size_t i = 0; i < rays.emitters.size(); ++i) k_min = std::min(k_min, rays.first_ray[i + 1] - rays.first_ray[i]);
  const uint64_t groups = options.error_groups > 1 ? static_cast<uint64_t>(options.error_groups) : 0;
  if (groups > 1 && !rays.emitters.empty() && k_min >= 2 * groups && !full.bounces.empty()) {
    out.error_estimated = true;
    // Each group is built and run on its own task: independent runs, so the same bits
    // for any thread count.
    std::vector<std::vector<double>> per_group(groups);
    tbb::parallel_for(uint64_t{0}, groups, [&](uint64_t g) {
      per_group[g] = run_bounces(rays, build_operator(rays, groups, g), node, direct_nodes, leaves, 0.0,
                                 static_cast<int>(full.bounces.size()))
                         .leaf_scattered;
    });
    const double gd = static_cast<double>(groups);
    for (std::size_t l = 0; l < mesh.leaves.size(); ++l) {
      double mean = 0.0, var = 0.0;
      for (const auto& s : per_group) mean += s[l];
      mean /= gd;
      for (const auto& s : per_group) var += (s[l] - mean) * (s[l] - mean);
      out.leaves[l].error_w = std::sqrt(var / (gd - 1.0) / gd);
    }
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace skyleaf
