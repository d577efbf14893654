#pragma once
/// The simplified skies that plant models have long lit leaves with, as parallel
/// lights, so that `skyleaf compare` can score a plant under them and under a real sky:
///
/// - `uniform:N` (N ≥ 1): N lights of identical excitance spread evenly over the upper
///   hemisphere, as Měch & Prusinkiewicz (9 lights) and Chiba et al. (32 lights)
///   describe theirs. Their layouts were never published, so skyleaf reconstructs one
///   (a golden-spiral layout in equal-solid-angle bands, see uniform_directions) and
///   labels it "uniform-N (reconstruction)".
/// - `turtle:16`, `turtle:46` (optionally `:soc` or `:uoc`): den Dulk's turtle sectors
///   with the standard-overcast (default, as CARIBU's `turtle()`) or uniform-overcast
///   weights published in OpenAlea's CARIBU sources.
///
/// Every baseline is scaled to a given diffuse horizontal irradiance, Σ E_k d_k·z.
#include "skyleaf/sky/light.h"

#include <string>
#include <vector>

namespace skyleaf {

/// Which family a baseline sky belongs to.
enum class BaselineKind {
  kUniform,  ///< N equal lights, reconstructed layout
  kTurtle,   ///< den Dulk's turtle, CARIBU's directions and weights
};

/// The published turtle weights: a sector's share of the horizontal irradiance.
enum class TurtleWeights {
  kStandardOvercast,  ///< "soc": the CIE standard overcast sky (CARIBU's default)
  kUniformOvercast,   ///< "uoc": a sky of uniform radiance
};

/// One baseline, as parsed from its name.
struct BaselineSpec {
  BaselineKind kind = BaselineKind::kUniform;
  int lights = 9;  ///< N for uniform; 16 or 46 for turtle
  TurtleWeights weights = TurtleWeights::kStandardOvercast;  ///< turtle only

  /// The canonical name: "uniform:9", "turtle:46" (soc), "turtle:46:uoc".
  std::string name() const;
  /// The label every output carries: "uniform-9 (reconstruction)",
  /// "turtle-46 SOC (CARIBU)", "turtle-16 UOC (CARIBU)".
  std::string label() const;
  /// A name made of [a-z0-9_] only, for PLY property names and CSV headers:
  /// "uniform_9", "turtle_46_soc".
  std::string key() const;
};

/// The largest N accepted by `uniform:N` (far more than a study needs; it bounds the
/// cost of a mistyped count).
inline constexpr int kMaxUniformLights = 65536;

/// Parses "uniform:N" (1 ≤ N ≤ kMaxUniformLights, decimal digits only), "turtle:16",
/// "turtle:46", each turtle optionally followed by ":soc" or ":uoc". Throws InputError
/// naming the accepted forms for anything else ("uniform:0", "turtle:17", "foo").
BaselineSpec parse_baseline(const std::string& text);

/// The N unit directions of the uniform reconstruction (ENU, toward the light), k = 0…N−1:
///   cos θ_k = 1 − (k + ½)/N      (N bands of equal solid angle 2π/N, one light each)
///   φ_k     = k · 180°(3 − √5)   (the golden angle, 137.507…°, clockwise from north)
/// so k = 0 is nearest the zenith and successive lights spiral down to the horizon.
/// Requires n ≥ 1.
std::vector<Vec3> uniform_directions(int n);

/// The turtle's sectors in CARIBU's order: direction toward the light (ENU, with the
/// CARIBU scene's x axis east and y axis north) and the published weight (share of the
/// horizontal irradiance, not renormalised). `sectors` is 16 or 46 (else InputError).
struct TurtleSector {
  double elevation_deg = 0.0;
  double azimuth_deg = 0.0;  ///< CARIBU's: counter-clockwise from +x, of the propagation direction
  double weight = 0.0;
  Vec3 direction{0, 0, 1};
};
std::vector<TurtleSector> turtle_sectors(int sectors, TurtleWeights weights);

/// The baseline's lights (LightKind::kSky, ids 0…n−1), scaled so that their horizontal
/// irradiance Σ E_k d_k·z equals `diffuse_horizontal` (W m⁻², or Lz sr in relative
/// mode). Uniform: every light has E = diffuse_horizontal / Σ_k cos θ_k and solid
/// angle 2π/N. Turtle: E_k = diffuse_horizontal · w_k / (Σ w · cos θ_k), i.e. the
/// published weights renormalised to sum to 1 (CARIBU's own emission, w/cos θ), solid
/// angle 2π/n (den Dulk's sectors are of about equal solid angle).
/// `diffuse_horizontal` must be finite and ≥ 0 (a bug otherwise).
std::vector<Light> baseline_lights(const BaselineSpec& spec, double diffuse_horizontal);

}  // namespace skyleaf
