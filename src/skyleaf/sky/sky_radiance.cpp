#include "skyleaf/sky/sky_radiance.h"

#include <algorithm>
#include <cmath>

namespace skyleaf {

namespace {

// Two tables over [0, 1/√2]: u = sin(γ/2) for γ ≤ π/2 and v = cos(γ/2) beyond, so
// that neither meets the square-root singularity of asin at 1.
constexpr int kTableSize = 8193;
constexpr double kHalfSqrt2 = 0.70710678118654752;

// γ at the tables' nodes, the same for every sky: 2·asin(u) on the first table and
// π − 2·asin(v) on the second, made once rather than for each of a year's skies.
const std::vector<double>& table_gamma() {
  static const std::vector<double> gamma = [] {
    std::vector<double> g(2 * kTableSize);
    for (int i = 0; i < kTableSize; ++i) {
      const double x = kHalfSqrt2 * static_cast<double>(i) / (kTableSize - 1);
      g[static_cast<std::size_t>(i)] = 2.0 * std::asin(x);
      g[static_cast<std::size_t>(kTableSize + i)] = kPi - 2.0 * std::asin(x);
    }
    return g;
  }();
  return gamma;
}

}  // namespace

SkyRadiance::SkyRadiance(const SkyModel& model, const std::vector<SunTerm>& terms, SharpTable table)
    : model_(model) {
  if (model.depends_on_sun()) {
    // Split f into its constant, its cos² term and the sharp exponential g.
    double d = -3.0, c = 10.0;
    if (model.kind == SkyKind::kPaperClear) {
      constant_ = 0.91;
      cos2_ = 0.45;
    } else if (model.kind == SkyKind::kPerez) {
      d = model.perez.d;
      c = model.perez.c;
      constant_ = 1.0;
      cos2_ = model.perez.e;
    } else {
      const CieCoefficients& k = cie_coefficients(model.cie_type);
      d = k.d;
      c = k.c;
      constant_ = 1.0 - c * std::exp(d * kHalfPi);
      cos2_ = k.e;
    }
    sharp_c_ = c;
    sharp_d_ = d;
    gamma_ = table_gamma().data();
    on_demand_ = table == SharpTable::kOnDemand;
    if (!on_demand_) {
      sharp_.resize(table_gamma().size());
      for (std::size_t i = 0; i < sharp_.size(); ++i) sharp_[i] = c * std::exp(d * gamma_[i]);
    }
  }
  if (!model.depends_on_sun()) {
    double sum = 0.0;
    for (const SunTerm& t : terms) sum += t.coefficient;
    if (sum > 0.0) terms_.push_back({Vec3{0.0, 0.0, 1.0}, sum});
    return;
  }
  for (const SunTerm& t : terms)
    if (t.coefficient > 0.0) terms_.push_back(t);
}

SunTerm SkyRadiance::term(const SkyModel& model, const Vec3& sun, double weight_times_scale) {
  return {sun, weight_times_scale / model.zenith_normalisation(sun)};
}

double SkyRadiance::radiance(const Vec3& d) const {
  if (d.z < 0.0 || terms_.empty()) return 0.0;
  return radiance_with_gradation(d, model_.gradation(d.z));
}

double SkyRadiance::radiance_with_gradation(const Vec3& d, double gradation) const {
  if (!model_.depends_on_sun()) return terms_.empty() ? 0.0 : gradation * terms_[0].coefficient;
  double sum = 0.0;
  for (const SunTerm& t : terms_) sum += t.coefficient * indicatrix(glm::dot(d, t.sun));
  return gradation * sum;
}

double SkyRadiance::indicatrix(double cos_gamma) const {
  const double cg = std::clamp(cos_gamma, -1.0, 1.0);
  const bool near = cg >= 0.0;
  const double x = std::sqrt(0.5 * (near ? 1.0 - cg : 1.0 + cg)) * ((kTableSize - 1) / kHalfSqrt2);
  const std::size_t i = std::min(static_cast<std::size_t>(x), static_cast<std::size_t>(kTableSize - 2));
  const double w = x - static_cast<double>(i);
  const std::size_t j = i + (near ? 0 : kTableSize);
  double g0, g1;
  if (on_demand_) {
    g0 = sharp_c_ * std::exp(sharp_d_ * gamma_[j]);
    g1 = sharp_c_ * std::exp(sharp_d_ * gamma_[j + 1]);
  } else {
    g0 = sharp_[j];
    g1 = sharp_[j + 1];
  }
  // Held at 0 as SkyModel::indicatrix is: only a Perez fit ever goes below.
  return std::max(0.0, constant_ + (1.0 - w) * g0 + w * g1 + cos2_ * cg * cg);
}

}  // namespace skyleaf
