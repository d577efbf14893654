#include "skyleaf/sky/sky_hierarchy.h"

#include "skyleaf/core/error.h"
#include "skyleaf/sky/hemisphere.h"


#include <algorithm>
#include <cmath>

namespace skyleaf {

int SkyHierarchy::level_of(int faces) const {
  const int level = subdivision_level(faces);
  SKYLEAF_CHECK_MSG(level < static_cast<int>(levels.size()), "faces " << faces << " above " << fine_faces());
  return level;
}

SkyHierarchy build_sky_hierarchy(const std::vector<Light>& lights, int p) {
  if (!is_valid_light_count(p)) throw InputError("sky hierarchy: p = " + std::to_string(p) + " is not 4^k, 4 … 65536");
  const int top = subdivision_level(p);
  SkyHierarchy h;
  h.levels.resize(static_cast<std::size_t>(top) + 1);
  std::vector<SkyNode>& fine = h.levels.back();
  fine.assign(static_cast<std::size_t>(p), SkyNode{});
  h.fine_light_index.assign(static_cast<std::size_t>(p), -1);
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const Light& l = lights[i];
    if (l.kind != LightKind::kSky) continue;
    if (l.id < 0 || l.id >= p)
      throw InputError("sky light " + std::to_string(i) + " has face id " + std::to_string(l.id) + " outside [0, " +
                       std::to_string(p) + ")");
    if (!(std::isfinite(l.excitance) && l.excitance >= 0.0))
      throw InputError("sky light " + std::to_string(l.id) + " has excitance " + std::to_string(l.excitance) +
                       " (expected finite, ≥ 0)");
    int32_t& slot = h.fine_light_index[static_cast<std::size_t>(l.id)];
    if (slot >= 0) throw InputError("sky face " + std::to_string(l.id) + " is given twice");
    slot = static_cast<int32_t>(i);
    if (!(l.excitance > 0.0)) continue;
    // The finest level is the input itself, bit for bit: an adaptive pass that descends
    // everywhere must cast and weigh exactly the rays of the fixed-p pass.
    SkyNode& n = fine[static_cast<std::size_t>(l.id)];
    n.excitance = l.excitance;
    n.direction = l.direction;
    n.moment = l.excitance * l.direction;
    n.excitance_sum = l.excitance;
    n.solid_angle_sr = l.solid_angle_sr;
    n.lights = 1;
  }
  for (int level = top - 1; level >= 0; --level) {
    const std::vector<SkyNode>& below = h.levels[static_cast<std::size_t>(level) + 1];
    std::vector<SkyNode>& here = h.levels[static_cast<std::size_t>(level)];
    here.assign(below.size() / 4, SkyNode{});
    for (std::size_t k = 0; k < here.size(); ++k) {
      SkyNode& n = here[k];
      for (std::size_t c = 4 * k; c < 4 * k + 4; ++c) {
        n.moment += below[c].moment;
        n.excitance_sum += below[c].excitance_sum;
        n.solid_angle_sr += below[c].solid_angle_sr;
        n.lights += below[c].lights;
      }
      n.excitance = glm::length(n.moment);
      if (!(n.excitance > 0.0)) {
        n = SkyNode{};
        continue;
      }
      n.direction = n.moment / n.excitance;
      for (std::size_t c = 4 * k; c < 4 * k + 4; ++c)
        if (below[c].lights > 0)
          n.cone_rad = std::max(n.cone_rad, safe_acos(glm::dot(n.direction, below[c].direction)) + below[c].cone_rad);
      const double slack = std::min(kPi, n.cone_rad + 1e-9);
      n.cone_cos = std::cos(slack);
      n.cone_sin = std::sin(slack);
    }
  }
  return h;
}

CosineRange cosine_range(const SkyNode& node, const Vec3& n) {
  if (node.cone_rad == 0.0) {
    const double c = glm::dot(n, node.direction);
    return {c, c};
  }
  // With c = cos α (α the angle from the axis to n) and the cone's half-angle β:
  // max = cos(max(0, α − β)), min = cos(min(π, α + β)), by the angle-sum rule.
  const double c = std::clamp(glm::dot(n, node.direction), -1.0, 1.0);
  const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
  const double hi = c >= node.cone_cos ? 1.0 : c * node.cone_cos + s * node.cone_sin;
  const double lo = c <= -node.cone_cos ? -1.0 : c * node.cone_cos - s * node.cone_sin;
  return {lo, hi};
}

double unshadowed_irradiance(const SkyHierarchy& h, int level, uint32_t node, const Vec3& n) {
  const SkyNode& k = h.levels[static_cast<std::size_t>(level)][node];
  if (k.lights == 0) return 0.0;
  if (static_cast<std::size_t>(level) + 1 == h.levels.size()) return k.excitance * std::max(0.0, glm::dot(n, k.direction));
  const CosineRange cr = cosine_range(k, n);
  if (cr.max <= 0.0) return 0.0;
  if (cr.min >= 0.0) return std::max(0.0, glm::dot(n, k.moment));
  double sum = 0.0;
  for (uint32_t c = 4 * node; c < 4 * node + 4; ++c) sum += unshadowed_irradiance(h, level + 1, c, n);
  return sum;
}

int sky_face_count(const std::vector<Light>& lights, int declared_p) {
  int largest_id = -1;
  for (const Light& l : lights)
    if (l.kind == LightKind::kSky) largest_id = std::max(largest_id, l.id);
  int p = declared_p;
  if (p != 0 && !is_valid_light_count(p))
    throw InputError("sky p = " + std::to_string(p) + " is not 4^k, 4 … 65536");
  if (p == 0) {
    // Without the file's word, the smallest subdivision that holds every face id.
    p = 4;
    while (p <= largest_id && p < kMaxLightCount) p *= 4;
  }
  if (largest_id >= p)
    throw InputError("sky light face id " + std::to_string(largest_id) + " does not exist in a sky of p = " +
                     std::to_string(p) + " faces");
  return p;
}

}  // namespace skyleaf
