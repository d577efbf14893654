#pragma once
// Checks shared by the stability tests (docs/stability.md): every number a result holds
// is finite, and a discretized per-leaf flux agrees with the Monte Carlo reference.
#include "skyleaf/score/leaf_table.h"
#include "skyleaf/study/reference_flux.h"
#include "skyleaf/sky/sky.h"

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <string>
#include <vector>

namespace skyleaf::test {

// Fails the test for the first non-finite value in `values`, naming `what`.
inline void expect_finite(const std::string& what, std::initializer_list<double> values) {
  for (double v : values)
    if (!std::isfinite(v)) {
      ADD_FAILURE() << what << " holds " << v;
      return;
    }
}

inline void expect_finite(const Vec3& v, const std::string& what) { expect_finite(what, {v.x, v.y, v.z}); }

inline void expect_finite(const Sky& sky) {
  for (const Light& l : sky.lights) {
    expect_finite("light " + std::to_string(l.id), {l.excitance, l.solid_angle_sr});
    expect_finite(l.direction, "light " + std::to_string(l.id) + " direction");
    EXPECT_GE(l.excitance, 0.0) << "light " << l.id;
  }
  const SkyBudget& b = sky.budget;
  expect_finite("sky budget", {b.lights_horizontal, b.exact_horizontal, b.relative_difference, b.sun_horizontal,
                               b.global_horizontal, b.ground_excitance});
  for (const SkyInstant& s : sky.instants) {
    expect_finite("sky instant", {s.weight, s.sun_zenith_rad, s.sun_azimuth_rad, s.dhi_w_m2, s.dni_w_m2,
                                  s.relative_horizontal, s.radiance_scale});
    expect_finite(s.sun, "sky instant sun");
  }
}

// Also checks that nothing is negative: light only adds.
inline void expect_finite(const FluxResult& r) {
  expect_finite("flux result", {r.sun_excitance_w_m2, r.ray_offset_m});
  for (std::size_t t = 0; t < r.triangles.size(); ++t) {
    const TriangleFlux& f = r.triangles[t];
    const std::string what = "triangle " + std::to_string(t) + " flux";
    expect_finite(what, {f.front_w, f.back_w, f.sun_w, f.sky_w, f.ground_w, f.sun_seen_w_m2});
    for (double v : {f.front_w, f.back_w, f.sun_w, f.sky_w, f.ground_w, f.sun_seen_w_m2}) EXPECT_GE(v, 0.0) << what;
  }
}

inline void expect_finite(const std::vector<LeafFlux>& leaves) {
  for (const LeafFlux& l : leaves) {
    expect_finite("leaf " + l.name, {l.triangle_area_m2, l.leaf_area_m2, l.flux_w, l.flux_sun_w, l.flux_sky_w,
                                     l.flux_ground_w, l.flux_front_w, l.flux_back_w, l.irradiance_w_m2,
                                     l.sunlit_fraction});
    EXPECT_GE(l.flux_w, 0.0) << l.name;
  }
}

inline void expect_finite(const ReferenceResult& r) {
  expect_finite("reference", {r.max_relative_se, r.ray_offset_m, r.ground_radiance, r.ground_excitance});
  for (std::size_t t = 0; t < r.triangles.size(); ++t) {
    const TriangleReference& f = r.triangles[t];
    expect_finite("reference triangle " + std::to_string(t),
                  {f.front_w, f.back_w, f.front_se_w, f.back_se_w, f.sky_w, f.sun_w, f.ground_w, f.sky_se_w,
                   f.sun_se_w, f.ground_se_w});
  }
  for (const LeafReference& l : r.leaves)
    expect_finite("reference leaf " + l.name, {l.flux_w, l.se_w, l.front_w, l.back_w, l.sky_w, l.sun_w, l.ground_w,
                                               l.sky_se_w, l.sun_se_w, l.ground_se_w});
}

// The tolerance every comparison with the reference uses (docs/stability.md):
// |Φ − Φ_ref| ≤ 4·se + rel_disc·Φ_ref + abs_w, per leaf and per component (sky, sun,
// ground), with se the reference's standard error of that component and rel_disc the
// discretization's known relative error for the case at hand.
struct Tolerance {
  double rel_disc = 0.0;
  double abs_w = 0.0;
};

// Compares each leaf's sky, sun and ground flux with the reference's. Returns the largest
// |Φ − Φ_ref| / (4·se + ε_disc) over leaves and components (≤ 1 passes), for the log.
inline double expect_matches_reference(const std::vector<LeafFlux>& disc, const ReferenceResult& ref,
                                       const Tolerance& tol, const std::string& what) {
  EXPECT_EQ(disc.size(), ref.leaves.size()) << what;
  double worst = 0.0;
  for (std::size_t l = 0; l < disc.size() && l < ref.leaves.size(); ++l) {
    const LeafReference& r = ref.leaves[l];
    const struct {
      const char* name;
      double value, reference, se;
    } parts[] = {{"sky", disc[l].flux_sky_w, r.sky_w, r.sky_se_w},
                 {"sun", disc[l].flux_sun_w, r.sun_w, r.sun_se_w},
                 {"ground", disc[l].flux_ground_w, r.ground_w, r.ground_se_w}};
    for (const auto& p : parts) {
      const double allowed = 4.0 * p.se + tol.rel_disc * std::abs(p.reference) + tol.abs_w;
      const double diff = std::abs(p.value - p.reference);
      worst = std::max(worst, diff == 0.0 ? 0.0 : diff / allowed);
      EXPECT_LE(diff, allowed) << what << ", " << r.name << " " << p.name << ": discretized " << p.value
                               << " W, reference " << p.reference << " ± " << p.se << " W (allowed " << allowed
                               << " W)";
    }
  }
  return worst;
}

// The reference with the integrator's own ground (one upward light), so that a comparison
// isolates the sky faces and the sample points (docs/score_accuracy.md).
inline ReferenceOptions single_light_reference(int samples_per_side) {
  ReferenceOptions o;
  o.samples_per_side = samples_per_side;
  o.ground = ReferenceGround::kSingleLight;  // the ground the integrator uses
  return o;
}

// compute_flux's options with m sample points per triangle.
inline FluxOptions samples(int m) {
  FluxOptions o;
  o.samples = m;
  return o;
}

// What compare_with_reference computed.
struct Compared {
  FluxResult flux;
  std::vector<LeafFlux> leaves;
  ReferenceResult reference;
  double worst = 0.0;  ///< of expect_matches_reference
};

// Scores `receiver` (empty: all) with m sample points and the reference with N samples
// per side (the integrator's ground), checks every number is finite and that each leaf's
// components agree within `tol`.
inline Compared compare_with_reference(const Mesh& mesh, const std::vector<uint8_t>& receiver, const Sky& sky,
                                       const VisibilityQuery& visibility, int m, int n, const Tolerance& tol,
                                       const std::string& what) {
  Compared c;
  c.flux = compute_flux(mesh, receiver, sky.lights, visibility, samples(m));
  expect_finite(c.flux);
  c.leaves = leaf_fluxes(mesh, c.flux, receiver);
  expect_finite(c.leaves);
  c.reference = compute_reference_flux(mesh, receiver, sky, visibility, single_light_reference(n));
  expect_finite(c.reference);
  c.worst = expect_matches_reference(c.leaves, c.reference, tol, what);
  return c;
}

// A_side · Σ_k E_k max(0, n·d_k) over `lights` of one kind: what eq. 6 gives a side of
// normal n that sees every light (nothing in the way, no self-shadowing).
inline double unshaded_flux(const std::vector<Light>& lights, LightKind kind, const Vec3& normal, double area_m2) {
  double sum = 0.0;
  for (const Light& l : lights)
    if (l.kind == kind) sum += l.excitance * std::max(0.0, glm::dot(normal, l.direction));
  return area_m2 * sum;
}

}  // namespace skyleaf::test
