#include "skyleaf/sky/baseline_sky.h"

#include "skyleaf/core/error.h"

#include <array>
#include <cmath>

namespace skyleaf {
namespace {

// den Dulk's turtle as published in OpenAlea's CARIBU, copied verbatim from
//   repository openalea-incubator/caribu, path src/alinea/caribu/sky_tools/turtle.py
//   (commit 00c46bc4e23dace0c2d904c0c444cf13ba9e7323): `elevations`, `azimuths`,
//   `weights_soc`, `weights_uoc`, `elevations16`, `azimuths16`, `weights16_soc`,
//   `weights16_uoc`.
// The same 46 directions are in openalea/plantgl src/openalea/plantgl/light/sunDome.py
// and in CARIBU's data files Turtle46soc.light / Turtle46uoc.light (as rounded vectors,
// same weights). Turtle16soc.light in src/alinea/caribu_wralea/data/ differs from
// turtle.py in the last digits (zenith 0.1478 vs 0.1468, lowest band 0.0177 vs
// 0.01777); we follow turtle.py, the code CARIBU's turtle() runs. Neither weight set
// sums to exactly 1 (soc46 1.0006, uoc46 0.9999, soc16 0.99965, uoc16 0.9998), which is
// why baseline_lights renormalises.
constexpr std::array<double, 46> kElevation46 = {
    9.23,  9.23,  9.23,  9.23,  9.23,  9.23,  9.23,  9.23,  9.23,  9.23,  10.81, 10.81, 10.81, 10.81, 10.81, 26.57,
    26.57, 26.57, 26.57, 26.57, 31.08, 31.08, 31.08, 31.08, 31.08, 31.08, 31.08, 31.08, 31.08, 31.08, 47.41, 47.41,
    47.41, 47.41, 47.41, 52.62, 52.62, 52.62, 52.62, 52.62, 69.16, 69.16, 69.16, 69.16, 69.16, 90};
constexpr std::array<double, 46> kAzimuth46 = {
    12.23, 59.77,  84.23, 131.77, 156.23, 203.77, 228.23, 275.77, 300.23, 347.77, 36,  108, 180, 252, 324, 0,
    72,    144,    216,   288,    23.27,  48.73,  95.27,  120.73, 167.27, 192.73, 239.27, 264.73, 311.27, 336.73,
    0,     72,     144,   216,    288,    36,     108,    180,    252,    324,    0,      72,     144,    216,    288,
    180};
constexpr std::array<double, 46> kSoc46 = {
    0.0043, 0.0043, 0.0043, 0.0043, 0.0043, 0.0043, 0.0043, 0.0043, 0.0043, 0.0043, 0.0055, 0.0055,
    0.0055, 0.0055, 0.0055, 0.014,  0.014,  0.014,  0.014,  0.014,  0.0197, 0.0197, 0.0197, 0.0197,
    0.0197, 0.0197, 0.0197, 0.0197, 0.0197, 0.0197, 0.0336, 0.0336, 0.0336, 0.0336, 0.0336, 0.0399,
    0.0399, 0.0399, 0.0399, 0.0399, 0.0495, 0.0495, 0.0495, 0.0495, 0.0495, 0.0481};
constexpr std::array<double, 46> kUoc46 = {
    0.007,  0.007,  0.007,  0.007,  0.007,  0.007,  0.007,  0.007,  0.007,  0.007,  0.0086, 0.0086,
    0.0086, 0.0086, 0.0086, 0.017,  0.017,  0.017,  0.017,  0.017,  0.0224, 0.0224, 0.0224, 0.0224,
    0.0224, 0.0224, 0.0224, 0.0224, 0.0224, 0.0224, 0.0317, 0.0317, 0.0317, 0.0317, 0.0317, 0.036,
    0.036,  0.036,  0.036,  0.036,  0.0405, 0.0405, 0.0405, 0.0405, 0.0405, 0.0377};
constexpr std::array<double, 16> kElevation16 = {90,    26.57, 26.57, 26.57, 26.57, 26.57, 52.62, 52.62,
                                                 52.62, 52.62, 52.62, 10.81, 10.81, 10.81, 10.81, 10.81};
constexpr std::array<double, 16> kAzimuth16 = {180, 0, 72, 144, 216, 288, 36, 108, 180, 252, 324, 36, 108, 180, 252, 324};
constexpr std::array<double, 16> kSoc16 = {0.1468, 0.0448, 0.0448, 0.0448,  0.0448,  0.0448,  0.108,   0.108,
                                           0.108,  0.108,  0.108,  0.01777, 0.01777, 0.01777, 0.01777, 0.01777};
constexpr std::array<double, 16> kUoc16 = {0.1173, 0.0533, 0.0533, 0.0533, 0.0533, 0.0533, 0.0981, 0.0981,
                                           0.0981, 0.0981, 0.0981, 0.0251, 0.0251, 0.0251, 0.0251, 0.0251};

[[noreturn]] void bad_baseline(const std::string& text, const std::string& why) {
  throw InputError("--baseline '" + text + "': " + why +
                   "; expected uniform:N (N = 1 … " + std::to_string(kMaxUniformLights) +
                   " equal lights), turtle:16 or turtle:46 (optionally followed by :soc or :uoc)");
}

// Strict decimal: std::stoi would accept "9x", " 9" and "+9", which hide typos.
int parse_count(const std::string& text, const std::string& digits) {
  if (digits.empty() || digits.size() > 6) bad_baseline(text, "the light count must be a whole number");
  int n = 0;
  for (char c : digits) {
    if (c < '0' || c > '9') bad_baseline(text, "the light count must be a whole number");
    n = n * 10 + (c - '0');
  }
  return n;
}

}  // namespace

std::string BaselineSpec::name() const {
  if (kind == BaselineKind::kUniform) return "uniform:" + std::to_string(lights);
  return "turtle:" + std::to_string(lights) + (weights == TurtleWeights::kUniformOvercast ? ":uoc" : "");
}

std::string BaselineSpec::label() const {
  if (kind == BaselineKind::kUniform) return "uniform-" + std::to_string(lights) + " (reconstruction)";
  return "turtle-" + std::to_string(lights) + (weights == TurtleWeights::kUniformOvercast ? " UOC" : " SOC") +
         " (CARIBU)";
}

std::string BaselineSpec::key() const {
  if (kind == BaselineKind::kUniform) return "uniform_" + std::to_string(lights);
  return "turtle_" + std::to_string(lights) + (weights == TurtleWeights::kUniformOvercast ? "_uoc" : "_soc");
}

BaselineSpec parse_baseline(const std::string& text) {
  BaselineSpec s;
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos) bad_baseline(text, "unknown baseline sky");
  const std::string family = text.substr(0, colon);
  std::string rest = text.substr(colon + 1);
  if (family == "uniform") {
    s.kind = BaselineKind::kUniform;
    s.lights = parse_count(text, rest);
    if (s.lights < 1 || s.lights > kMaxUniformLights) bad_baseline(text, "the light count is out of range");
    return s;
  }
  if (family != "turtle") bad_baseline(text, "unknown baseline sky");
  s.kind = BaselineKind::kTurtle;
  const std::size_t second = rest.find(':');
  if (second != std::string::npos) {
    const std::string w = rest.substr(second + 1);
    if (w == "soc")
      s.weights = TurtleWeights::kStandardOvercast;
    else if (w == "uoc")
      s.weights = TurtleWeights::kUniformOvercast;
    else
      bad_baseline(text, "turtle weights must be soc or uoc");
    rest = rest.substr(0, second);
  }
  s.lights = parse_count(text, rest);
  if (s.lights != 16 && s.lights != 46) bad_baseline(text, "CARIBU publishes turtles of 16 and 46 sectors only");
  return s;
}

std::vector<Vec3> uniform_directions(int n) {
  SKYLEAF_CHECK(n >= 1);
  // 180°(3 − √5): consecutive lights turn by the golden angle, so no two bands line up
  // in azimuth and the points fill the hemisphere without rings or gaps.
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  std::vector<Vec3> d;
  d.reserve(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    // Band k holds cos θ ∈ (1 − (k+1)/N, 1 − k/N]; its middle in cos θ splits the band's
    // solid angle in halves, so every light stands for 2π/N sr.
    const double z = 1.0 - (k + 0.5) / n;
    const double azimuth = std::fmod(golden * k, kTwoPi);
    d.push_back(direction_from_zenith_azimuth(safe_acos(z), azimuth));
  }
  return d;
}

std::vector<TurtleSector> turtle_sectors(int sectors, TurtleWeights weights) {
  const double* el = nullptr;
  const double* az = nullptr;
  const double* w = nullptr;
  const bool soc = weights == TurtleWeights::kStandardOvercast;
  if (sectors == 46) {
    el = kElevation46.data();
    az = kAzimuth46.data();
    w = soc ? kSoc46.data() : kUoc46.data();
  } else if (sectors == 16) {
    el = kElevation16.data();
    az = kAzimuth16.data();
    w = soc ? kSoc16.data() : kUoc16.data();
  } else {
    throw InputError("a turtle sky has 16 or 46 sectors, not " + std::to_string(sectors));
  }
  std::vector<TurtleSector> out(static_cast<std::size_t>(sectors));
  for (std::size_t i = 0; i < out.size(); ++i) {
    TurtleSector& s = out[i];
    s.elevation_deg = el[i];
    s.azimuth_deg = az[i];
    s.weight = w[i];
    // CARIBU's _vecteur_direction gives the propagation direction
    // (cos h cos φ, cos h sin φ, −sin h); the light comes from its opposite.
    const double h = deg_to_rad(el[i]), phi = deg_to_rad(az[i]);
    s.direction = Vec3{-std::cos(h) * std::cos(phi), -std::cos(h) * std::sin(phi), std::sin(h)};
  }
  return out;
}

std::vector<Light> baseline_lights(const BaselineSpec& spec, double diffuse_horizontal) {
  SKYLEAF_CHECK_MSG(std::isfinite(diffuse_horizontal) && diffuse_horizontal >= 0.0,
                    "baseline horizontal irradiance " << diffuse_horizontal);
  std::vector<Light> lights;
  if (spec.kind == BaselineKind::kUniform) {
    const std::vector<Vec3> dirs = uniform_directions(spec.lights);
    double cos_sum = 0.0;
    for (const Vec3& d : dirs) cos_sum += d.z;
    // Identical intensity is the point of these skies: one E for all, chosen so the
    // horizontal irradiance matches, rather than L·Ω with L from the uniform integral
    // (which a finite layout meets only approximately).
    const double e = diffuse_horizontal / cos_sum;
    for (std::size_t k = 0; k < dirs.size(); ++k) {
      Light l;
      l.id = static_cast<int>(k);
      l.kind = LightKind::kSky;
      l.direction = dirs[k];
      l.excitance = e;
      l.solid_angle_sr = kTwoPi / spec.lights;
      lights.push_back(l);
    }
    return lights;
  }
  const std::vector<TurtleSector> sectors = turtle_sectors(spec.lights, spec.weights);
  double weight_sum = 0.0;
  for (const TurtleSector& s : sectors) weight_sum += s.weight;
  for (std::size_t k = 0; k < sectors.size(); ++k) {
    Light l;
    l.id = static_cast<int>(k);
    l.kind = LightKind::kSky;
    l.direction = sectors[k].direction;
    // The weight is the sector's share of the horizontal irradiance; CARIBU emits
    // w / |d_z| along the sector so that a horizontal plane receives w.
    l.excitance = diffuse_horizontal * (sectors[k].weight / weight_sum) / l.direction.z;
    l.solid_angle_sr = kTwoPi / static_cast<double>(sectors.size());
    lights.push_back(l);
  }
  return lights;
}

}  // namespace skyleaf
