#include "skyleaf/error_model.h"

#include "skyleaf/error.h"

#include <cmath>
#include <limits>

namespace skyleaf {

const ErrorModel& fitted_error_model() {
  // FIT: coefficients from scripts/fit_error_model.py over out/study (docs/speed_accuracy.md).
  static const ErrorModel model = [] {
    ErrorModel m;
    m.diffuse_median = {0.05, 1.0};
    m.diffuse_p95 = {0.10, 1.0};
    m.samples_median = 0.0;
    m.samples_p95 = 0.0;
    m.sun_median = {0.01, 1.0};
    m.sun_p95 = {0.03, 1.0};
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
  const double root_m = std::sqrt(static_cast<double>(samples));
  ErrorEstimate e;
  e.median = fd * term(model.diffuse_median, p) * (1.0 + model.samples_median / root_m);
  e.p95 = fd * term(model.diffuse_p95, p) * (1.0 + model.samples_p95 / root_m);
  if (share.span && steps > 0) {
    const double n = static_cast<double>(steps) / 100.0;
    e.median += fs * term(model.sun_median, n);
    e.p95 += fs * term(model.sun_p95, n);
  }
  return e;
}

DiscretizationChoice choose_discretization(const ErrorModel& model, const SkyShare& share, double tolerance) {
  if (!(tolerance > 0.0 && tolerance <= 1.0))
    throw InputError("tolerance " + std::to_string(100.0 * tolerance) + " % is outside (0, 100] %");
  static const int kLights[] = {16, 64, 256, 1024, 4096, 16384, 65536};
  static const int kSamples[] = {1, 4, 9, 16};
  static const int kSteps[] = {10, 20, 30, 50, 100, 200, 300, 500, 1000, 2000, 3000, 5000, 10000};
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
