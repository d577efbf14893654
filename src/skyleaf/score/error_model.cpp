#include "skyleaf/score/error_model.h"

#include "skyleaf/core/error.h"
#include "skyleaf/score/leaf_table.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace skyleaf {

const ErrorModel& fitted_error_model() {
  // Printed by scripts/fit_error_model.py over the six studies of scripts/speed_accuracy.sh
  // (maize, sorghum, wheat × clear day, overcast; docs/speed_accuracy.md, "Error model").
  static const ErrorModel model = [] {
    ErrorModel m;
    m.diffuse_median = {0.05739, 0.9577};
    m.sun_median = {0.002143, 1.0};
    m.samples_median = {0.01057, 0.5931};
    m.diffuse_p95 = {0.1661, 0.985};
    m.sun_p95 = {0.001344, 1.868};
    m.samples_p95 = {0.02156, 0.7243};
    return m;
  }();
  return model;
}

namespace {

double term(const ErrorModelTerm& t, double x_over_ref) { return t.amplitude * std::pow(x_over_ref, -t.exponent); }

}  // namespace

namespace {

// The sky's terms (p, and n for a span) without the sampling term.
ErrorEstimate sky_terms(const ErrorModel& model, const SkyShare& share, int lights, int steps) {
  const double fd = share.diffuse_fraction, fs = 1.0 - share.diffuse_fraction;
  const double p = static_cast<double>(lights) / 16.0;
  ErrorEstimate e;
  e.median = fd * term(model.diffuse_median, p);
  e.p95 = fd * term(model.diffuse_p95, p);
  if (share.span && steps > 0) {
    const double n = static_cast<double>(steps) / 100.0;
    e.median += fs * term(model.sun_median, n);
    e.p95 += fs * term(model.sun_p95, n);
  }
  return e;
}

}  // namespace

ErrorEstimate estimate_error(const ErrorModel& model, const SkyShare& share, int lights, int samples, int steps) {
  const double points = static_cast<double>(samples) * std::max(share.triangles_per_leaf, 1.0) / 100.0;
  ErrorEstimate e = sky_terms(model, share, lights, steps);
  e.median += term(model.samples_median, points);
  e.p95 += term(model.samples_p95, points);
  return e;
}

double triangles_per_leaf(const Mesh& mesh, const std::vector<uint8_t>& receiver) {
  std::vector<uint8_t> receiving(mesh.leaves.size(), 0);
  std::size_t triangles = 0;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    if (receiver.empty() || receiver[t]) {
      ++triangles;
      receiving[mesh.triangle_leaf[t]] = 1;
    }
  std::size_t leaves = 0;
  for (uint8_t r : receiving) leaves += r;
  return leaves > 0 ? static_cast<double>(triangles) / static_cast<double>(leaves) : 1.0;
}

namespace {

// Receiver triangles of every leaf of the mesh (0 for a leaf that does not receive).
std::vector<double> receivers_per_leaf(const Mesh& mesh, const std::vector<uint8_t>& receiver) {
  std::vector<double> per_leaf(mesh.leaves.size(), 0.0);
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    if (receiver.empty() || receiver[t]) per_leaf[mesh.triangle_leaf[t]] += 1.0;
  return per_leaf;
}

}  // namespace

std::vector<double> leaf_triangle_counts(const Mesh& mesh, const std::vector<uint8_t>& receiver) {
  const std::vector<double> per_leaf = receivers_per_leaf(mesh, receiver);
  std::vector<double> out;
  for (double n : per_leaf)
    if (n > 0.0) out.push_back(n);
  return out;
}

int sky_thinning_log4(double leaf_triangles, int lights) {
  int v = 0;
  while (v < 8 && leaf_triangles / std::pow(4.0, v + 1) >= kThinTrianglesPerFace &&
         lights / std::pow(4.0, v + 1) >= kThinFacesPerTriangle)
    ++v;
  return v;
}

bool choose_penumbra(const ErrorModel& model, const std::vector<double>& leaf_triangles, double sample_budget,
                     double sun_lights, DiscretizationChoice& c, int cap) {
  static const int kMax[] = {16, 64, 256};
  auto sampling = [&](int m, double t) { return term(model.samples_p95, m * std::max(t, 1.0) / 100.0); };
  auto sampling_median = [&](int m, double t) { return term(model.samples_median, m * std::max(t, 1.0) / 100.0); };
  // T_L from which the centroid meets the budget: g·(T/100)^−γ ≤ budget.
  const double from = sample_budget > 0.0
                          ? 100.0 * std::pow(model.samples_p95.amplitude / sample_budget, 1.0 / model.samples_p95.exponent)
                          : std::numeric_limits<double>::infinity();
  double smallest_adaptive = std::numeric_limits<double>::infinity(), worst = 0.0, worst_median = 0.0;
  for (double t : leaf_triangles) {
    if (t >= from) {
      worst = std::max(worst, sampling(1, t));
      worst_median = std::max(worst_median, sampling_median(1, t));
    } else {
      smallest_adaptive = std::min(smallest_adaptive, t);
    }
  }
  c.samples = 1;
  c.centroid_from_triangles = from;
  c.penumbra_max = std::min(kMax[0], std::max(cap, 4));
  bool met = true;
  if (std::isfinite(smallest_adaptive)) {
    met = false;
    for (int m : kMax) {
      if (m > cap && m != kMax[0]) break;
      c.penumbra_max = std::min(m, std::max(cap, 4));
      if (sampling(c.penumbra_max, smallest_adaptive) <= sample_budget) {
        met = true;
        break;
      }
    }
    worst = std::max(worst, sampling(c.penumbra_max, smallest_adaptive));
    worst_median = std::max(worst_median, sampling_median(c.penumbra_max, smallest_adaptive));
  }
  c.estimate.p95 += worst;
  c.estimate.median += worst_median;
  // Rays per receiver triangle: per pair 1 (centroid) or 4 + share·M, over p / 4^v sky
  // lights (the leaf's thinning), the sun lights and the ground light.
  double rays = 0.0, all = 0.0;
  for (double t : leaf_triangles) {
    const double per_pair = t >= from ? 1.0 : 4.0 + kAssumedPenumbraShare * c.penumbra_max;
    const double lights = c.lights / std::pow(4.0, sky_thinning_log4(t, c.lights)) + sun_lights + 1.0;
    rays += t * per_pair * lights;
    all += t;
  }
  c.rays_per_triangle = all > 0.0 ? rays / all : 0.0;
  return met;
}

std::vector<uint8_t> penumbra_centroid_triangles(const Mesh& mesh, const std::vector<uint8_t>& receiver,
                                                 const DiscretizationChoice& c) {
  const std::vector<double> per_leaf = receivers_per_leaf(mesh, receiver);
  std::vector<uint8_t> out(mesh.triangle_count(), 0);
  for (std::size_t t = 0; t < out.size(); ++t) out[t] = per_leaf[mesh.triangle_leaf[t]] >= c.centroid_from_triangles;
  return out;
}

std::vector<uint8_t> sky_thinning_triangles(const Mesh& mesh, const std::vector<uint8_t>& receiver,
                                            const DiscretizationChoice& c) {
  const std::vector<double> per_leaf = receivers_per_leaf(mesh, receiver);
  std::vector<uint8_t> out(mesh.triangle_count(), 0);
  for (std::size_t t = 0; t < out.size(); ++t)
    out[t] = static_cast<uint8_t>(sky_thinning_log4(per_leaf[mesh.triangle_leaf[t]], c.lights));
  return out;
}

DiscretizationChoice choose_discretization(const ErrorModel& model, const SkyShare& share, double tolerance) {
  if (!(tolerance > 0.0 && tolerance <= 1.0))
    throw InputError("tolerance " + std::to_string(100.0 * tolerance) + " % is outside (0, 100] %");
  static const int kLights[] = {16, 64, 256, 1024, 4096, 16384, 65536};
  static const int kSamples[] = {1, 4, 9, 16, 25, 36, 49, 64, 100, 144, 196, 256};
  // Beyond 3000 steps the sky itself (one integral per step) costs minutes.
  static const int kSteps[] = {10, 20, 30, 50, 100, 200, 300, 500, 1000, 2000, 3000};
  DiscretizationChoice best, finest;
  best.rays_per_triangle = std::numeric_limits<double>::infinity();
  finest.estimate.p95 = std::numeric_limits<double>::infinity();
  const bool span = share.span;
  for (int p : kLights)
    for (int m : kSamples)
      for (int n : kSteps) {
        if (!span && n != kSteps[0]) continue;  // n does not apply: one pass
        const int steps = span ? n : 0;
        DiscretizationChoice c;
        c.tolerance = tolerance;
        c.lights = p;
        c.samples = m;
        c.steps = steps;
        c.share = share;
        c.estimate = estimate_error(model, share, p, m, steps);
        const double sun_lights = span ? share.lit_fraction * n : (share.diffuse_fraction < 1.0 ? 1.0 : 0.0);
        c.rays_per_triangle = m * (p + sun_lights + 1.0);
        if (c.estimate.p95 <= tolerance && c.rays_per_triangle < best.rays_per_triangle) best = c;
        if (m == 1 && !share.leaf_triangles.empty()) {
          // The same sky with adaptive penumbrae and the per-leaf budget instead of one m.
          DiscretizationChoice a = c;
          a.estimate = sky_terms(model, share, p, steps);
          if (choose_penumbra(model, share.leaf_triangles, tolerance - a.estimate.p95, sun_lights, a,
                              share.penumbra_cap)) {
            if (a.estimate.p95 <= tolerance && a.rays_per_triangle < best.rays_per_triangle) best = a;
          }
        }
        if (c.estimate.p95 < finest.estimate.p95 ||
            (c.estimate.p95 == finest.estimate.p95 && c.rays_per_triangle < finest.rays_per_triangle))
          finest = c;
      }
  if (std::isfinite(best.rays_per_triangle)) return best;
  finest.met = false;
  return finest;
}

std::vector<std::string> tolerance_caveats(const SkyShare& share, const Mesh& mesh, const std::vector<uint8_t>& receiver) {
  std::vector<uint8_t> receiving(mesh.leaves.size(), 0);
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    if (receiver.empty() || receiver[t]) receiving[mesh.triangle_leaf[t]] = 1;
  const std::vector<uint8_t> shell = closed_shell_leaves(mesh);
  std::size_t receiving_leaves = 0, closed_shell_leaves = 0;
  for (std::size_t l = 0; l < mesh.leaves.size(); ++l) {
    receiving_leaves += receiving[l];
    closed_shell_leaves += receiving[l] && shell[l];
  }
  std::vector<std::string> out;
  if (!share.span && share.diffuse_fraction < 1.0)
    out.push_back("one instant with a sun: the error model was fitted on day-long spans, and at one instant the "
                  "p95 exceeded the target on the sorghum, the wheat and a synthetic maize; check it with skyleaf "
                  "study, or score a span (docs/speed_accuracy.md)");
  if (closed_shell_leaves > 0)
    out.push_back(std::to_string(closed_shell_leaves) + " of " + std::to_string(receiving_leaves) +
                  " receiving leaves are closed shells: the model's sampling term assumes open leaf surfaces and "
                  "missed the target two- to fivefold on shell leaves; give --samples 16 or more for them "
                  "(docs/speed_accuracy.md)");
  return out;
}

SkyShare sky_share(const SkyConditions& conditions, const DiscretizeOptions& options) {
  DiscretizeOptions coarse = options;
  coarse.lights = 4;
  const Sky sky = make_sky(conditions, coarse);
  SkyShare s;
  const double global = sky.budget.global_horizontal;
  s.diffuse_fraction = global > 0.0 ? std::min(1.0, std::max(0.0, sky.budget.exact_horizontal / global)) : 1.0;
  s.span = conditions.timing == SunTiming::kSpan && sky.budget.sun_lights > 0;
  const int steps = conditions.timing == SunTiming::kSpan ? conditions.steps : 1;
  s.lit_fraction = steps > 0 ? static_cast<double>(sky.budget.steps_lit) / steps : 1.0;
  return s;
}

}  // namespace skyleaf
