#pragma once
/// `sky.json`: every input of a sky, its units, its error budget (lights against the
/// exact horizontal irradiance), the sun path and the energy over the span.
#include "skyleaf/sky.h"

#include <string>

namespace skyleaf {

/// The program version (CMake's project version).
const char* skyleaf_version();

/// The JSON text of the summary, pretty-printed. Every number in it is finite.
std::string sky_summary_json(const Sky& sky);

}  // namespace skyleaf
