#pragma once
/// The sky a plant is scored under: lights read from a `skyleaf sky` directory, or a
/// Sky computed inline from the same flags.
#include "skyleaf/sky/light.h"
#include "skyleaf/sky/sky.h"

#include <string>
#include <vector>

namespace skyleaf {

struct SkySource {
  std::vector<Light> lights;
  bool relative = false;      ///< excitances in units of Lz
  double span_seconds = 0.0;  ///< length of the span the lights average (0: an instant)
  /// The p of the subdivision the sky lights are faces of, as the sky declared it;
  /// 0 where nobody said (a lights.csv without sky.json): see sky_face_count.
  int face_count = 0;
  std::string origin;         ///< the directory read, or "inline"
  std::string summary_json;   ///< the sky's sky.json text (read or made), for the run summary
};

/// Reads DIR/lights.csv and DIR/sky.json (the latter optional: without it the span is
/// unknown and no energy is reported). Throws InputError naming the file.
SkySource read_sky_directory(const std::string& dir);

/// Wraps a computed sky.
SkySource sky_source(const Sky& sky);

/// What a scoring command asks for before any work: the lights of a `skyleaf sky`
/// directory, or a sky to compute from resolved (validated) conditions.
struct SkyRequest {
  std::string directory;  ///< non-empty: read this directory; the rest is unused
  SkyConditions conditions;
  DiscretizeOptions discretize;
};

/// Reads (read_sky_directory) or computes (make_sky) the requested sky.
SkySource load_sky(const SkyRequest& request);

/// A text equal for two requests exactly when they ask for the same sky: "dir:" and
/// the directory as given, or "inline:" and sky_inputs_json of the resolved inputs.
std::string sky_request_key(const SkyRequest& request);

}  // namespace skyleaf
