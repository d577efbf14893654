#pragma once
/// Sky → parallel lights (model.md §5, §6; the paper's §4.2–4.3, eqs. 7 and 9).
#include "skyleaf/sky/hemisphere.h"
#include "skyleaf/sky/light.h"
#include "skyleaf/sky/sky_radiance.h"
#include "skyleaf/sky/sky_timeline.h"

#include <string>
#include <vector>

namespace skyleaf {

/// How a face's radiance becomes a light's excitance.
enum class ExcitanceRule {
  kMoment,   ///< d = M/|M|, E = |M|, M = ∫_F L ω dω (default; exact for unshaded planes)
  kCorners,  ///< E = Ω (L0 + L1 + L2) / 3, d = the normalised centroid
  kPaper,    ///< the literal eq. 7: E = (L0 + L1 + L2) / 3 (a radiance, not an irradiance)
};

/// How the ground light is set.
enum class GroundRule {
  kPhysical,  ///< E = b · E_h, global horizontal irradiance (sun included): Lambertian ground
  kPaper,     ///< the literal eq. 9: E = b · Σ_k E_k over the sky lights
  /// A Lambertian lower hemisphere of radiance b · E_h / π, one light per mirrored sky
  /// face (weather runs only, weather/weather_sky.h): a plane of tilt β gets
  /// b · E_h · (1 − cos β) / 2 where the single light gives b · E_h · max(0, −cos β).
  kHemisphere,
  kNone,
};

const char* excitance_rule_name(ExcitanceRule r);
ExcitanceRule parse_excitance_rule(const std::string& s);  ///< throws InputError
const char* ground_rule_name(GroundRule g);
GroundRule parse_ground_rule(const std::string& s);  ///< throws InputError

/// Default albedo: 0.2, the usual broadband value of grass and bare soil (and of the
/// Bird clear-sky model's ground); the paper's own ad hoc value was 0.1.
inline constexpr double kDefaultAlbedo = 0.2;

/// One light per face of the p-face subdivision (p a power of 4, 4 … 65536), in
/// face order; faces whose excitance is 0 are left out. `sub_levels` < 0 means
/// moment_sub_levels(p). Parallel over faces.
std::vector<Light> sky_face_lights(const SkyRadiance& radiance, int p, ExcitanceRule rule,
                                   int sub_levels = -1);

/// The sun's direct beam over the timeline as parallel lights (absolute mode): one per
/// instant with the sun up and DNI > 0, E = w_i·DNI_i; consecutive instants within
/// `merge_deg` of the first of their group merge into one light along their
/// excitance-weighted mean direction with E = |Σ E_i d_i|, which keeps every unshaded
/// plane's irradiance. Ids start at `first_id`.
std::vector<Light> sun_path_lights(const std::vector<SkyInstant>& instants, double merge_deg, int first_id);

/// Σ E·max(0, d·z) over lights of one kind.
double horizontal_irradiance(const std::vector<Light>& lights, LightKind kind);

}  // namespace skyleaf
