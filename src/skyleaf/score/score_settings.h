#pragma once
/// How to score a plant, in the user's own terms (the sides and up axis by name, the
/// unit as "m", "cm" or "mm"): what `skyleaf score`'s scoring and mesh flags and the
/// Python package's Scene.from_file() and score() hold, resolved into ScoreOptions by
/// one function so that both check the same things and give the same messages.
#include "skyleaf/score/score.h"

#include <optional>
#include <string>

namespace skyleaf {

struct ScoreSettings {
  int samples = 1;
  std::string sides = "two";
  std::string receivers;
  std::string up = "z";
  std::string unit = "m";
  double north_deg = 0.0;
  std::optional<double> refine;  ///< --refine TOL: the adaptive sky
  std::optional<int> penumbra;   ///< --penumbra MAX: adaptive penumbra sampling (penumbra_flux.h)
  bool periodic = false;         ///< --periodic: one tile of an infinite field
  std::optional<std::string> plot;  ///< --plot X,Y (m), with --periodic
};

/// --optics FILE and the transport's knobs as the user gave them (`skyleaf score`'s
/// flags, skyleaf.score()'s arguments); unset: not given.
struct ScatterRequest {
  std::optional<std::string> optics;  ///< --optics FILE
  std::optional<int> bounces;         ///< --bounces N
  std::optional<double> tolerance;    ///< --scatter-tol X
  std::optional<int> rays;            ///< --scatter-rays K
};

/// The setting (the optics file read) with an optics file; none without. Throws
/// InputError when a knob is given without --optics, or the file is missing or bad.
std::optional<ScatterSettings> resolve_scatter_request(const ScatterRequest& request);

/// The library's options from the settings. Throws InputError naming the bad setting
/// by its CLI flag (--samples, --sides, --up, --unit, …).
ScoreOptions resolve_score_settings(const ScoreSettings& settings);

}  // namespace skyleaf
