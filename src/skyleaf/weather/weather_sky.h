#pragma once
/// The sky of each weather step on one fixed subdivision, so that the geometry can be
/// traced once for a whole season (daylight coefficients): p sky faces, each with a
/// fixed direction to trace along (the moment direction of a uniform sky over the
/// face) and, per step, its moment M_k = ∫_F L ω dω, which carries both the face's
/// excitance |M_k| and where in the face the light comes from; the sun along its own
/// direction; and the ground. M_k·n is what face k gives an unshaded plane of normal
/// n, so a leaf's flux is linear in the moments. Each step's moments are scaled so
/// that their horizontal irradiance Σ M_k·z equals the step's DHI exactly; the scale's
/// distance from 1 is the step's quadrature error, reported.
#include "skyleaf/sky/discretize.h"
#include "skyleaf/sky/sky_model.h"
#include "skyleaf/weather/face_nodes.h"
#include "skyleaf/weather/weather_series.h"

#include <optional>
#include <string>
#include <vector>

namespace skyleaf {

/// The fixed directions: face k of the p-face hemisphere along d_k, solid angle Ω_k.
struct SkyBasis {
  int faces = 0;
  std::vector<Vec3> directions;
  std::vector<double> solid_angles_sr;
  /// M_k of a uniform sky of radiance 1: the shape every isotropic step scales.
  std::vector<Vec3> uniform_moment;
  /// The faces' quadrature nodes at the level of the step skies' moments.
  FaceNodes nodes;
};

/// The sub-levels of the step skies' moment quadrature: `requested` if ≥ 0, otherwise
/// two fewer than a single sky's moment_sub_levels(p), at least 0 (WeatherSkyOptions).
int step_quadrature_sub_levels(int faces, int requested);

/// The basis of the p-face hemisphere (p = 4^k, 4 … 65536; InputError otherwise), its
/// nodes at step_quadrature_sub_levels(p, quadrature_sub_levels): the steps it serves
/// must ask for the same levels.
SkyBasis sky_basis(int faces, int quadrature_sub_levels = -1);

/// How a step whose sun is not up all of its interval is lit (docs/weather.md).
enum class StepSun {
  kUp,         ///< the sun is above the horizon at the middle of the step
  kMoved,      ///< it is up for part of the step only: placed at the middle of that part
  kBelow,      ///< it stays below the horizon all step: diffuse light only, isotropic
  kDark,       ///< nothing measured (GHI = DNI = DHI = 0)
};
const char* step_sun_name(StepSun s);

struct WeatherSkyOptions {
  SkyModel model = SkyModel{SkyKind::kPerez, 0};
  int faces = 256;
  double albedo = kDefaultAlbedo;  ///< of a Lambertian ground lit by DHI + DNI cos z
  /// kHemisphere (default): the ground as a lower hemisphere on the mirrored basis;
  /// kPhysical: one light toward −z (today's single sky); kNone. kPaper is refused.
  GroundRule ground = GroundRule::kHemisphere;
  /// Levels each face is split into for its moment quadrature; < 0: two fewer than a
  /// single sky's moment_sub_levels(p) (at least 0). Each step is scaled to its DHI, so
  /// the quadrature only has to place the light within the faces: at p = 256 one
  /// level keeps the horizontal error below 1e-4 (docs/weather.md).
  int quadrature_sub_levels = -1;
  /// Every how many lit steps the faces' horizontal irradiance is checked against the
  /// independent hemisphere integral (the step's horizontal_error); 1 checks all.
  std::size_t check_every = 8;
};

struct StepSky {
  std::size_t step = 0;
  StepSun sun_state = StepSun::kDark;
  UtcTime sun_at;                       ///< where the sun was placed
  double sun_zenith_rad = 0.0, sun_azimuth_rad = 0.0;
  Vec3 sun{0.0, 0.0, 1.0};
  std::vector<Vec3> face_moment_w_m2;  ///< M_k over the basis; empty when no diffuse light
  double sun_excitance_w_m2 = 0.0;          ///< DNI along `sun` (0 when the sun is not up)
  /// albedo × (DHI + DNI cos z): what a downward plane gets from the ground, spread
  /// over ground_moments(basis, ground) (0 under GroundRule::kNone).
  double ground_excitance_w_m2 = 0.0;
  GroundRule ground = GroundRule::kHemisphere;
  double beam_dropped_w_m2 = 0.0;           ///< DNI of a step whose sun never rose
  /// (Σ M_k·z − exact) / exact before scaling, exact the hemisphere integral of the
  /// step's radiance; 0 when not checked (see check_every) or without diffuse.
  double horizontal_error = 0.0;
  bool checked = false;
  std::optional<PerezSky> perez;
};

/// The sky of step `i` of `weather` over `basis`. The model must not be relative;
/// kPerez, kUniform, kPaperOvercast, kPaperClear and kCie are accepted.
StepSky weather_step_sky(const WeatherSeries& weather, std::size_t i, const SkyBasis& basis,
                         const WeatherSkyOptions& options);

/// The ground's directions to trace: the basis mirrored below the horizon
/// (kHemisphere), −z alone (kPhysical) or none; kPaper is an InputError.
std::vector<Vec3> ground_directions(const SkyBasis& basis, GroundRule ground);

/// The moments along ground_directions of a ground whose downward plane gets 1 W m-2:
/// the mirrored uniform moments scaled so that Σ M·(−z) = 1 exactly, or −z itself.
std::vector<Vec3> unit_ground_moments(const SkyBasis& basis, GroundRule ground);

/// The lights of a step sky by the moment rule (sky face k along M_k/|M_k| with
/// excitance |M_k| and id k; the sun with id p; the ground's lights with ids p + 1 …),
/// leaving out lights that carry nothing.
std::vector<Light> step_lights(const StepSky& sky, const SkyBasis& basis);

}  // namespace skyleaf
