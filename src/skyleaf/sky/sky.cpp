#include "skyleaf/sky/sky.h"

#include "skyleaf/core/error.h"

#include <cmath>
#include <sstream>

namespace skyleaf {

void validate(const DiscretizeOptions& o) {
  if (!is_valid_light_count(o.lights)) {
    std::ostringstream os;
    os << "--lights " << o.lights << " is not a light count of the subdivided hemisphere "
       << "(p = 4^(s+1): 4, 16, 64, 256, 1024, 4096, 16384, 65536); nearest valid:";
    for (int v : nearest_valid_light_counts(o.lights)) os << " " << v;
    throw InputError(os.str());
  }
  if (!(o.albedo >= 0.0 && o.albedo <= 1.0)) {
    std::ostringstream os;
    os << "--albedo " << o.albedo << " is outside [0, 1]";
    throw InputError(os.str());
  }
  if (o.ground == GroundRule::kHemisphere)
    throw InputError("--ground hemisphere is for weather runs (--weather); a single sky keeps one ground light "
                     "(physical, paper or none)");
  if (!(o.sun_merge_deg >= 0.0 && o.sun_merge_deg <= 10.0)) {
    std::ostringstream os;
    os << "sun merge angle " << o.sun_merge_deg << " degrees is outside [0, 10]";
    throw InputError(os.str());
  }
}

Sky make_sky(const SkyConditions& conditions, const DiscretizeOptions& options) {
  validate(conditions);
  validate(options);
  Sky sky;
  sky.conditions = conditions;
  sky.options = options;
  sky.instants = sky_timeline(conditions);
  sky.radiance = averaged_radiance(conditions.model, sky.instants);
  SkyBudget& b = sky.budget;
  b.faces = options.lights;
  for (const SkyInstant& s : sky.instants) b.steps_lit += s.radiance_scale > 0.0 || s.dni_w_m2 > 0.0;

  if (!sky.radiance.empty())
    sky.lights = sky_face_lights(sky.radiance, options.lights, options.rule, options.quadrature_sub_levels);
  b.faces_dark = options.lights - static_cast<int>(sky.lights.size());
  b.lights_horizontal = horizontal_irradiance(sky.lights, LightKind::kSky);
  b.exact_horizontal = exact_diffuse_horizontal(sky.instants);
  b.relative_difference =
      b.exact_horizontal > 0.0 ? (b.lights_horizontal - b.exact_horizontal) / b.exact_horizontal : 0.0;

  if (!conditions.relative) {
    const std::vector<Light> sun = sun_path_lights(sky.instants, options.sun_merge_deg, options.lights);
    sky.lights.insert(sky.lights.end(), sun.begin(), sun.end());
    b.sun_lights = static_cast<int>(sun.size());
    b.sun_horizontal = horizontal_irradiance(sun, LightKind::kSun);
  }
  b.global_horizontal = b.exact_horizontal + b.sun_horizontal;

  double ground = 0.0;
  if (options.ground == GroundRule::kPhysical) {
    ground = options.albedo * b.global_horizontal;
  } else if (options.ground == GroundRule::kPaper) {
    for (const Light& l : sky.lights)
      if (l.kind == LightKind::kSky) ground += l.excitance;
    ground *= options.albedo;
  }
  if (ground > 0.0) {
    Light g;
    g.id = options.lights + b.sun_lights;
    g.kind = LightKind::kGround;
    g.direction = Vec3{0.0, 0.0, -1.0};
    g.excitance = ground;
    g.solid_angle_sr = kTwoPi;
    sky.lights.push_back(g);
    b.ground_excitance = ground;
  }
  for (const Light& l : sky.lights)
    SKYLEAF_CHECK_MSG(std::isfinite(l.excitance) && std::isfinite(l.direction.x) &&
                          std::isfinite(l.direction.y) && std::isfinite(l.direction.z),
                      "light " << l.id << " is not finite");
  return sky;
}

}  // namespace skyleaf
