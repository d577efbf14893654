#include "skyleaf/sky/discretize.h"

#include "skyleaf/core/error.h"
#include "skyleaf/sky/face_quadrature.h"

#include <tbb/parallel_for.h>

namespace skyleaf {

const char* excitance_rule_name(ExcitanceRule r) {
  switch (r) {
    case ExcitanceRule::kMoment: return "moment";
    case ExcitanceRule::kCorners: return "corners";
    case ExcitanceRule::kPaper: return "paper";
  }
  return "?";
}

ExcitanceRule parse_excitance_rule(const std::string& s) {
  if (s == "moment") return ExcitanceRule::kMoment;
  if (s == "corners") return ExcitanceRule::kCorners;
  if (s == "paper") return ExcitanceRule::kPaper;
  throw InputError("unknown excitance rule '" + s + "' (expected moment, corners or paper)");
}

const char* ground_rule_name(GroundRule g) {
  switch (g) {
    case GroundRule::kPhysical: return "physical";
    case GroundRule::kPaper: return "paper";
    case GroundRule::kHemisphere: return "hemisphere";
    case GroundRule::kNone: return "none";
  }
  return "?";
}

GroundRule parse_ground_rule(const std::string& s) {
  if (s == "physical") return GroundRule::kPhysical;
  if (s == "paper") return GroundRule::kPaper;
  if (s == "hemisphere") return GroundRule::kHemisphere;
  if (s == "none") return GroundRule::kNone;
  throw InputError("unknown ground rule '" + s + "' (expected physical, paper, hemisphere or none)");
}

std::vector<Light> sky_face_lights(const SkyRadiance& radiance, int p, ExcitanceRule rule, int sub_levels) {
  const std::vector<SphericalTriangle> faces = hemisphere_faces(p);
  const int levels = sub_levels >= 0 ? sub_levels : moment_sub_levels(p);
  std::vector<Light> all(faces.size());
  tbb::parallel_for(std::size_t{0}, faces.size(), [&](std::size_t k) {
    const SphericalTriangle& f = faces[k];
    Light& light = all[k];
    light.id = static_cast<int>(k);
    light.kind = LightKind::kSky;
    light.solid_angle_sr = solid_angle(f);
    if (rule == ExcitanceRule::kMoment) {
      std::vector<QuadratureNode> nodes;
      nodes.reserve(static_cast<std::size_t>(nodes_per_face(levels)));
      append_face_nodes(f, levels, nodes);
      Vec3 m{0.0};
      for (const QuadratureNode& n : nodes) m += (n.weight_sr * radiance.radiance(n.direction)) * n.direction;
      const double e = glm::length(m);
      light.excitance = e;
      light.direction = e > 0.0 ? m / e : centroid_direction(f);
    } else {
      double mean = 0.0;
      for (const Vec3& c : f.corner) mean += radiance.radiance(c) / 3.0;
      light.excitance = rule == ExcitanceRule::kPaper ? mean : light.solid_angle_sr * mean;
      light.direction = centroid_direction(f);
    }
    SKYLEAF_CHECK_MSG(std::isfinite(light.excitance) && light.excitance >= 0.0,
                      "face " << k << " excitance " << light.excitance);
  });
  std::vector<Light> out;
  out.reserve(all.size());
  for (const Light& l : all)
    if (l.excitance > 0.0) out.push_back(l);
  return out;
}

std::vector<Light> sun_path_lights(const std::vector<SkyInstant>& instants, double merge_deg, int first_id) {
  const double cos_merge = std::cos(deg_to_rad(std::max(0.0, merge_deg)));
  std::vector<Light> out;
  Vec3 group_first{0.0}, sum{0.0};
  bool open = false;
  auto close = [&] {
    if (!open) return;
    const double e = glm::length(sum);
    if (e > 0.0) {
      Light l;
      l.id = first_id + static_cast<int>(out.size());
      l.kind = LightKind::kSun;
      l.direction = sum / e;
      l.excitance = e;
      l.solid_angle_sr = kSunDiskSolidAngleSr;
      out.push_back(l);
    }
    open = false;
    sum = Vec3{0.0};
  };
  for (const SkyInstant& s : instants) {
    const double e = s.weight * s.dni_w_m2;
    if (!(e > 0.0) || s.sun.z <= 0.0) {
      close();
      continue;
    }
    if (open && glm::dot(group_first, s.sun) < cos_merge) close();
    if (!open) {
      group_first = s.sun;
      open = true;
    }
    sum += e * s.sun;
  }
  close();
  return out;
}

double horizontal_irradiance(const std::vector<Light>& lights, LightKind kind) {
  double sum = 0.0;
  for (const Light& l : lights)
    if (l.kind == kind) sum += l.excitance * std::max(0.0, l.direction.z);
  return sum;
}

}  // namespace skyleaf
