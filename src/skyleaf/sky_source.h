#pragma once
/// The sky a plant is scored under: lights read from a `skyleaf sky` directory, or a
/// Sky computed inline from the same flags.
#include "skyleaf/light.h"
#include "skyleaf/sky.h"

#include <string>
#include <vector>

namespace skyleaf {

struct SkySource {
  std::vector<Light> lights;
  bool relative = false;      ///< excitances in units of Lz
  double span_seconds = 0.0;  ///< length of the span the lights average (0: an instant)
  std::string origin;         ///< the directory read, or "inline"
  std::string summary_json;   ///< the sky's sky.json text (read or made), for the run summary
};

/// Reads DIR/lights.csv and DIR/sky.json (the latter optional: without it the span is
/// unknown and no energy is reported). Throws InputError naming the file.
SkySource read_sky_directory(const std::string& dir);

/// Wraps a computed sky.
SkySource sky_source(const Sky& sky);

}  // namespace skyleaf
