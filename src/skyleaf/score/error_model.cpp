#include "skyleaf/score/error_model.h"

#include "skyleaf/core/error.h"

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

ErrorEstimate estimate_error(const ErrorModel& model, const SkyShare& share, int lights, int samples, int steps) {
  const double fd = share.diffuse_fraction, fs = 1.0 - share.diffuse_fraction;
  const double p = static_cast<double>(lights) / 16.0;
  const double points = static_cast<double>(samples) * std::max(share.triangles_per_leaf, 1.0) / 100.0;
  ErrorEstimate e;
  e.median = fd * term(model.diffuse_median, p) + term(model.samples_median, points);
  e.p95 = fd * term(model.diffuse_p95, p) + term(model.samples_p95, points);
  if (share.span && steps > 0) {
    const double n = static_cast<double>(steps) / 100.0;
    e.median += fs * term(model.sun_median, n);
    e.p95 += fs * term(model.sun_p95, n);
  }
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
        if (c.estimate.p95 < finest.estimate.p95 ||
            (c.estimate.p95 == finest.estimate.p95 && c.rays_per_triangle < finest.rays_per_triangle))
          finest = c;
      }
  if (std::isfinite(best.rays_per_triangle)) return best;
  finest.met = false;
  return finest;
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
