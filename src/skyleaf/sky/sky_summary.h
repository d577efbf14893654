#pragma once
/// `sky.json`: every input of a sky, its units, its error budget (lights against the
/// exact horizontal irradiance), the sun path and the energy over the span.
#include "skyleaf/core/version.h"
#include "skyleaf/sky/sky.h"

#include <string>

namespace skyleaf {

/// The JSON text of the summary, pretty-printed. Every number in it is finite.
std::string sky_summary_json(const Sky& sky);

/// The "inputs" object of sky.json on one line: every resolved input of a sky. Two
/// skies with equal texts are the same sky, so it serves as a canonical key.
std::string sky_inputs_json(const SkyConditions& conditions, const DiscretizeOptions& options);

}  // namespace skyleaf
