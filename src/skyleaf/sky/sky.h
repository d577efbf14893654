#pragma once
/// A discretized sky: conditions in, parallel lights and their error budget out.
/// This is what `skyleaf sky` computes and what plant scoring consumes.
#include "skyleaf/sky/discretize.h"
#include "skyleaf/sky/sky_conditions.h"
#include "skyleaf/sky/sky_radiance.h"
#include "skyleaf/sky/sky_timeline.h"

#include <vector>

namespace skyleaf {

struct DiscretizeOptions {
  int lights = 256;  ///< p: 4^(s+1), 4 … 65536
  ExcitanceRule rule = ExcitanceRule::kMoment;
  GroundRule ground = GroundRule::kPhysical;
  double albedo = kDefaultAlbedo;  ///< b in [0, 1]
  /// Consecutive sun positions closer than this merge into one light (degrees).
  /// 0.25° is about the sun's angular radius: finer positions cannot change a shadow.
  double sun_merge_deg = 0.25;
  int quadrature_sub_levels = -1;  ///< < 0: moment_sub_levels(p)
};

/// Throws InputError for p not a power of 4 in range (naming the nearest valid ones),
/// albedo outside [0, 1], or a negative merge angle.
void validate(const DiscretizeOptions& options);

/// Figures every run reports about its sky (model.md §5: "the error visible").
struct SkyBudget {
  double lights_horizontal = 0.0;  ///< Σ_k E_k max(0, d_k·z) over the sky lights
  double exact_horizontal = 0.0;   ///< ∫ L̄ cos θ dω by hemisphere_integral
  double relative_difference = 0.0;  ///< (lights − exact) / exact, 0 when exact is 0
  double sun_horizontal = 0.0;     ///< Σ E cos z over the sun lights
  double global_horizontal = 0.0;  ///< exact diffuse + sun
  double ground_excitance = 0.0;   ///< E_{p+1}, 0 when there is no ground light
  int faces = 0;                   ///< p
  int faces_dark = 0;              ///< faces left out because they carry nothing
  int sun_lights = 0;
  int steps_lit = 0;               ///< instants that carry light
};

struct Sky {
  SkyConditions conditions;
  DiscretizeOptions options;
  std::vector<SkyInstant> instants;
  SkyRadiance radiance;       ///< time-averaged diffuse radiance
  std::vector<Light> lights;  ///< sky faces, then sun lights, then the ground light
  SkyBudget budget;
};

/// Validates both inputs, builds the timeline, averages, discretizes and adds the sun
/// and the ground. Lights that carry nothing are not emitted.
Sky make_sky(const SkyConditions& conditions, const DiscretizeOptions& options);

}  // namespace skyleaf
