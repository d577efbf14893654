#pragma once
/// The folder `skyleaf sky --weather FILE -o DIR` writes, read back by
/// `skyleaf score --sky DIR` like any sky folder (sky/sky_source.h), each file atomic:
///   DIR/lights.csv  the cumulative sky's lights (excitances: means over the run)
///   DIR/sky.json    p, the run's length (energy.seconds), the weather file and window,
///                   steps by how the sun was placed, the worst step's horizontal error
///   DIR/steps.csv   per step: its interval, GHI, DNI, DHI, where the sun was placed, and
///                   the Perez sky's ε, Δ where the model is perez
#include "skyleaf/weather/cumulative_sky.h"

#include <string>
#include <vector>

namespace skyleaf {

/// Writes the three files into `dir` (which must exist) and returns their paths.
std::vector<std::string> write_cumulative_sky(const CumulativeSky& sky, const WeatherSeries& weather,
                                              const std::vector<std::size_t>& steps,
                                              const CumulativeSkyOptions& options, const std::string& dir);

}  // namespace skyleaf
