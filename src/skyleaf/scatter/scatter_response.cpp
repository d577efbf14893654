#include "skyleaf/scatter/scatter_response.h"

#include "skyleaf/core/error.h"
#include "skyleaf/scatter/node_optics.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <cmath>
#include <string>

namespace skyleaf {

namespace {

/// The working columns: the reported leaves' two, then (from `extra`) the incident
/// (never iterated), the absorption of other faces, the rays' three kinds of end beyond
/// the nodes (another surface, the ground below, the sky: each counted on the light
/// that leaves, bounces 0 … N − 1) and what is left in flight after bounce N.
enum Extra { kIncident, kAbsorbedOther, kBeyondOther, kBeyondGround, kBeyondSky, kInFlight, kExtras };

/// The scattered response of every reported leaf through the rays k ≡ group (mod groups)
/// of each emitter alone, `bounces` bounces: node-major [node × L + i]. The same
/// iteration as the full run's scattered columns, on a thinner ray set.
std::vector<double> group_scattered_response(const ScatterRays& rays, const NodeOptics& o,
                                             const std::vector<long>& leaf_of_node, std::size_t L, uint64_t groups,
                                             uint64_t group, int bounces) {
  const std::size_t nodes = rays.node_count();
  std::vector<double> x(nodes * L, 0.0), y(nodes * L, 0.0), g(nodes * L, 0.0);
  for (std::size_t n = 0; n < nodes; ++n)
    if (leaf_of_node[n] >= 0) x[n * L + static_cast<std::size_t>(leaf_of_node[n])] = 1.0;
  for (int bounce = 1; bounce <= bounces; ++bounce) {
    for (std::size_t e = 0; e < rays.emitters.size(); ++e) {
      double* ye = &y[rays.emitters[e] * L];
      std::fill(ye, ye + L, 0.0);
      const uint64_t k_all = rays.first_ray[e + 1] - rays.first_ray[e];
      if (k_all <= group) continue;
      for (uint64_t k = group; k < k_all; k += groups) {
        const uint32_t d = rays.destination[rays.first_ray[e] + k];
        if (d >= nodes) continue;
        const double* xd = &x[static_cast<std::size_t>(d) * L];
        for (std::size_t i = 0; i < L; ++i) ye[i] += xd[i];
      }
      const double in_use = static_cast<double>((k_all - group + groups - 1) / groups);
      for (std::size_t i = 0; i < L; ++i) ye[i] /= in_use;
    }
    for (std::size_t n = 0; n < nodes; ++n) {
      const double rho = o.reflectance[n], tau = o.transmittance[n];
      const double* yn = &y[n * L];
      const double* yo = &y[(n ^ 1u) * L];
      double* xn = &x[n * L];
      double* gn = &g[n * L];
      for (std::size_t i = 0; i < L; ++i) {
        xn[i] = rho * yn[i] + tau * yo[i];
        gn[i] += xn[i];
      }
    }
  }
  return g;
}

}  // namespace

ScatterResponse scatter_response(const Mesh& mesh, const ScatterRays& rays, const BandOptics& optics,
                                 const std::vector<std::size_t>& leaves, const ScatterOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  SKYLEAF_CHECK_MSG(rays.triangle_count == mesh.triangle_count(), "the ray set is of another mesh");
  if (rays.ground)
    throw InputError("the scattering's response per unit source takes no ground grid: its ground is the black ground "
                     "below the scene");
  if (options.max_bounces < 0) throw InputError("--bounces " + std::to_string(options.max_bounces) + ": expected >= 0");
  if (!(options.tolerance >= 0.0 && std::isfinite(options.tolerance)))
    throw InputError("--scatter-tol " + std::to_string(options.tolerance) + ": expected a finite value >= 0");
  check_rays_cover(mesh, rays, optics);

  const std::size_t nodes = rays.node_count(), L = leaves.size(), x0 = 2 * L, F = 2 * L + kExtras;
  std::vector<long> column_of_leaf(mesh.leaves.size(), -1);
  for (std::size_t i = 0; i < L; ++i) {
    SKYLEAF_CHECK(leaves[i] < mesh.leaves.size() && column_of_leaf[leaves[i]] < 0);
    column_of_leaf[leaves[i]] = static_cast<long>(i);
  }
  const NodeOptics o = node_optics(rays, optics);
  const auto leaf_of_node = [&](std::size_t n) { return column_of_leaf[mesh.triangle_leaf[n / 2]]; };

  // The seeds: the functionals as weights on what the nodes receive (bounce 0 = direct).
  std::vector<double> x(nodes * F, 0.0), g(nodes * F, 0.0), y(nodes * F, 0.0);
  std::vector<double> beyond(nodes * 3, 0.0);  // per emitter: share of its rays to another surface, the ground, the sky
  for (std::size_t e = 0; e < rays.emitters.size(); ++e) {
    const uint64_t k = rays.first_ray[e + 1] - rays.first_ray[e];
    double* b = &beyond[rays.emitters[e] * 3];
    for (uint64_t j = rays.first_ray[e]; j < rays.first_ray[e + 1]; ++j) {
      const uint32_t d = rays.destination[j];
      if (d < nodes) continue;
      b[d == kToSky ? 2 : d == kToOther ? 0 : 1] += 1.0;  // kToDown, kToGroundOutside: the ground
    }
    for (int i = 0; i < 3; ++i) b[i] /= static_cast<double>(k);
  }
  for (std::size_t n = 0; n < nodes; ++n) {
    double* xn = &x[n * F];
    const long li = leaf_of_node(n);
    if (li >= 0) {
      xn[ResponseColumns::leaf_scattered(static_cast<std::size_t>(li))] = 1.0;
      xn[ResponseColumns::leaf_absorbed(static_cast<std::size_t>(li))] = o.absorptance[n];
    } else {
      xn[x0 + kAbsorbedOther] = o.absorptance[n];
    }
    // What leaves because node n received a watt: ρ from n, τ from its other face.
    const double* bn = &beyond[n * 3];
    const double* bo = &beyond[(n ^ 1u) * 3];
    for (int i = 0; i < 3; ++i) xn[x0 + kBeyondOther + i] = o.reflectance[n] * bn[i] + o.transmittance[n] * bo[i];
    xn[x0 + kInFlight] = o.reflectance[n] + o.transmittance[n];
  }
  const auto accumulate = [&](bool leaves_and_absorbed, bool beyond_nodes) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nodes, 1024), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t n = r.begin(); n < r.end(); ++n) {
        double* gn = &g[n * F];
        const double* xn = &x[n * F];
        if (leaves_and_absorbed)
          for (std::size_t f = 0; f <= x0 + kAbsorbedOther; ++f) gn[f] += xn[f];
        if (beyond_nodes)
          for (std::size_t f = x0 + kBeyondOther; f <= x0 + kBeyondSky; ++f) gn[f] += xn[f];
      }
    });
  };
  // Bounce 0: the direct light's own absorption, and what it sends out.
  for (std::size_t n = 0; n < nodes; ++n)
    for (std::size_t i = 0; i < L; ++i) x[n * F + ResponseColumns::leaf_scattered(i)] = 0.0;
  accumulate(true, true);
  // The scattered columns start from the leaves' faces again for bounce 1 on.
  for (std::size_t n = 0; n < nodes; ++n)
    if (const long li = leaf_of_node(n); li >= 0) x[n * F + ResponseColumns::leaf_scattered(static_cast<std::size_t>(li))] = 1.0;

  ScatterResponse out;
  out.band = optics.band;
  out.columns.leaves = L;
  for (int bounce = 1; bounce <= options.max_bounces; ++bounce) {
    // y = Pᵀ x: an emitter's share of what its rays' destinations are worth.
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rays.emitters.size(), 256),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t e = r.begin(); e < r.end(); ++e) {
                          double* ye = &y[rays.emitters[e] * F];
                          for (std::size_t f = 0; f < F; ++f) ye[f] = 0.0;
                          for (uint64_t j = rays.first_ray[e]; j < rays.first_ray[e + 1]; ++j) {
                            const uint32_t d = rays.destination[j];
                            if (d >= nodes) continue;
                            const double* xd = &x[static_cast<std::size_t>(d) * F];
                            for (std::size_t f = 0; f < F; ++f) ye[f] += xd[f];
                          }
                          const double k = static_cast<double>(rays.first_ray[e + 1] - rays.first_ray[e]);
                          for (std::size_t f = 0; f < F; ++f) ye[f] /= k;
                        }
                      });
    // x = Rᵀ y: a watt received at n leaves as ρ from n and τ from its other face.
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nodes, 1024), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t n = r.begin(); n < r.end(); ++n) {
        const double rho = o.reflectance[n], tau = o.transmittance[n];
        const double* yn = &y[n * F];
        const double* yo = &y[(n ^ 1u) * F];
        double* xn = &x[n * F];
        for (std::size_t f = 0; f < F; ++f) xn[f] = rho * yn[f] + tau * yo[f];
      }
    });
    accumulate(true, false);
    out.bounces = bounce;
    bool converged = true;
    for (std::size_t n = 0; n < nodes && converged; ++n) {
      const long own = leaf_of_node(n);
      for (std::size_t i = 0; i < L; ++i) {
        const std::size_t c = n * F + ResponseColumns::leaf_scattered(i);
        const double incident = g[c] + (own == static_cast<long>(i) ? 1.0 : 0.0);
        if (x[c] > options.tolerance * incident) {
          converged = false;
          break;
        }
      }
    }
    if (converged) {
      out.converged = true;
      break;
    }
    if (bounce < options.max_bounces) accumulate(false, true);
  }
  if (options.max_bounces == 0) out.converged = false;

  const ResponseColumns& c = out.columns;
  out.weights.assign(nodes * c.count(), 0.0);
  for (std::size_t n = 0; n < nodes; ++n) {
    const double* gn = &g[n * F];
    double* w = &out.weights[n * c.count()];
    for (std::size_t f = 0; f < 2 * L; ++f) w[f] = gn[f];
    w[c.incident()] = 1.0;
    w[c.absorbed_other()] = gn[x0 + kAbsorbedOther] + gn[x0 + kBeyondOther];
    w[c.absorbed_ground()] = gn[x0 + kBeyondGround];
    w[c.escaped()] = gn[x0 + kBeyondSky];
    w[c.in_flight()] = x[n * F + x0 + kInFlight];
  }

  // The error's groups: the full run's bounces on each group's rays, so that their
  // spread is sampling alone (as scatter_band's). One task per group: the same bits for
  // any thread count.
  uint64_t k_min = std::numeric_limits<uint64_t>::max();
  for (std::size_t e = 0; e < rays.emitters.size(); ++e) k_min = std::min(k_min, rays.first_ray[e + 1] - rays.first_ray[e]);
  const uint64_t G = options.error_groups > 1 ? static_cast<uint64_t>(options.error_groups) : 0;
  if (G > 1 && L > 0 && !rays.emitters.empty() && k_min >= 2 * G && out.bounces > 0) {
    std::vector<long> leaf_of(nodes);
    for (std::size_t n = 0; n < nodes; ++n) leaf_of[n] = leaf_of_node(n);
    std::vector<std::vector<double>> per_group(G);
    tbb::parallel_for(uint64_t{0}, G, [&](uint64_t gi) {
      per_group[gi] = group_scattered_response(rays, o, leaf_of, L, G, gi, out.bounces);
    });
    out.groups = static_cast<int>(G);
    out.group_scattered.assign(nodes * G * L, 0.0);
    for (std::size_t n = 0; n < nodes; ++n)
      for (uint64_t gi = 0; gi < G; ++gi)
        std::copy_n(&per_group[gi][n * L], L, &out.group_scattered[(n * G + gi) * L]);
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace skyleaf
