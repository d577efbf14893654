#pragma once
/// The files of `skyleaf sky -o DIR`: lights.csv, sky.json, sky_radiance.exr,
/// sky_lights.exr and their PNG previews. Each is written atomically.
#include "skyleaf/sky/sky.h"

#include <string>
#include <vector>

namespace skyleaf {

/// Writes every output of `sky` into `dir` (created if missing) with sky maps of
/// map_size × map_size pixels; returns the paths written. Throws IoError.
std::vector<std::string> write_sky_outputs(const Sky& sky, const std::string& dir, int map_size);

}  // namespace skyleaf
