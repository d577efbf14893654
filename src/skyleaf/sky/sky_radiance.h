#pragma once
/// A sky's radiance as a function of direction: a relative model (sky_model.h) summed
/// over the sun positions of a time span with per-instant weights (model.md §7):
///   L̄(ω) = φ(θ) · Σ_i c_i · f(γ_i(ω)),   c_i = w_i · s_i / (f(z0_i) · φ(0)),
/// with w_i the instant's share of the span and s_i its radiance scale (Lz, or the
/// factor that makes the diffuse horizontal irradiance equal DHI).
#include "skyleaf/sky/sky_model.h"

#include <vector>

namespace skyleaf {

/// One instant's contribution: the sun direction and its coefficient c_i.
struct SunTerm {
  Vec3 sun{0.0, 0.0, 1.0};
  double coefficient = 0.0;
};

/// How the sharp part of the indicatrix is held (see SkyRadiance::indicatrix): the
/// same numbers either way.
enum class SharpTable {
  kFilled,    ///< all 16 386 entries made up front: for skies evaluated many times
  kOnDemand,  ///< the two entries an evaluation needs, made by it: for a sky evaluated
              ///< at fewer points than the table has (a weather step's face nodes)
};

class SkyRadiance {
 public:
  SkyRadiance() = default;
  /// `terms` with a zero coefficient are dropped; for a model without indicatrix the
  /// terms collapse into one, so evaluation costs O(1) instead of O(steps).
  SkyRadiance(const SkyModel& model, const std::vector<SunTerm>& terms, SharpTable table = SharpTable::kFilled);

  /// Adds an instant: weight × scale × L/Lz of the model for that sun.
  static SunTerm term(const SkyModel& model, const Vec3& sun, double weight_times_scale);

  /// Radiance toward unit direction `d` (z < 0 gives 0). Units: W m⁻² sr⁻¹, or Lz.
  double radiance(const Vec3& d) const;

  /// Radiance for a direction whose gradation φ(θ) is already known.
  double radiance_with_gradation(const Vec3& d, double gradation) const;

  /// The indicatrix this evaluator uses: f(γ) = k + g(sin(γ/2)) + e·cos²γ with the
  /// sharp part g tabulated in sin(γ/2) up to γ = π/2 and cos(γ/2) beyond (smooth in
  /// both, unlike in cos γ) and interpolated linearly: within 2e-7 of the closed form (tested), five times
  /// cheaper than its acos and exp, which dominate every sky with many time steps.
  double indicatrix(double cos_gamma) const;

  const SkyModel& model() const { return model_; }
  const std::vector<SunTerm>& terms() const { return terms_; }
  bool empty() const { return terms_.empty(); }

 private:
  SkyModel model_;
  std::vector<SunTerm> terms_;
  double constant_ = 1.0, cos2_ = 0.0;  // k and e of the indicatrix
  double sharp_c_ = 0.0, sharp_d_ = 0.0;  // g = c·exp(d·γ)
  const double* gamma_ = nullptr;         // γ at the tables' nodes, shared by all skies
  bool on_demand_ = false;
  std::vector<double> sharp_;           // g on the two tables, see indicatrix(); empty on demand
};

}  // namespace skyleaf
