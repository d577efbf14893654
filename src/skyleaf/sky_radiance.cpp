#include "skyleaf/sky_radiance.h"

namespace skyleaf {

SkyRadiance::SkyRadiance(const SkyModel& model, const std::vector<SunTerm>& terms) : model_(model) {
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
  for (const SunTerm& t : terms_) {
    const double cg = std::clamp(glm::dot(d, t.sun), -1.0, 1.0);
    sum += t.coefficient * model_.indicatrix(std::acos(cg), cg);
  }
  return gradation * sum;
}

}  // namespace skyleaf
