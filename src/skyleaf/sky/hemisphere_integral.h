#pragma once
/// The independent reference for a sky's horizontal irradiance ∫ L(ω) cos θ dω
/// (model.md §5: "next to the true value"). It shares nothing with the geodesic
/// faces: a product Gauss–Legendre rule in (θ, φ − φ_sun), with panels graded
/// geometrically toward the sun, where the sky models have their cusp (the
/// indicatrix at γ = 0).
#include "skyleaf/core/math.h"

#include <functional>

namespace skyleaf {

/// ∫_{z ≥ 0} radiance(ω) cos θ dω for a radiance symmetric about the vertical plane
/// through `sun` (true of every model in sky_model.h). `sun` may be below the
/// horizon. `order` (≥ 1) scales the panel count; 1 is converged to ~1e-9 for
/// every model (tested against order 2 and the analytic uniform/overcast values).
double horizontal_integral(const std::function<double(const Vec3&)>& radiance, const Vec3& sun,
                           int order = 1);

}  // namespace skyleaf
