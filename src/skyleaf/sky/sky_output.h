#pragma once
/// The files of `skyleaf sky -o DIR`: lights.csv, sky.json, sky_radiance.exr,
/// sky_lights.exr and their previews (sky_radiance.png, sky_lights.png, or .svg or
/// .pdf). Each is written atomically.
#include "skyleaf/report/picture_format.h"
#include "skyleaf/sky/sky.h"

#include <string>
#include <vector>

namespace skyleaf {

/// Writes every output of `sky` into `dir` (created if missing) with sky maps of
/// map_size × map_size pixels, the previews in `preview_format`; returns the paths
/// written. Throws IoError.
std::vector<std::string> write_sky_outputs(const Sky& sky, const std::string& dir, int map_size,
                                           PictureFormat preview_format = PictureFormat::kPng);

}  // namespace skyleaf
