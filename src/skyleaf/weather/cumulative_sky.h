#pragma once
/// The cumulative sky of a run of weather steps (what Radiance's gencumulativesky makes):
/// one set of parallel lights whose excitances are means over the run, so that one
/// `skyleaf score --sky DIR` gives each leaf's mean light and energy over a season.
/// It is built from the very step skies of weather_sky.h: face k's light carries the
/// mean of the steps' moments M_k (along their sum), each step's sun is a light of its
/// DNI weighted by the step's share (merged within `sun_merge_deg`, as a span's sun
/// path is), and the ground the mean of the steps' albedo × GHI over the same lights as
/// a step's ground. Summing a time series over the run gives the same numbers where
/// the traced directions are the same (the uniform model; docs/weather.md).
#include "skyleaf/sky/light.h"
#include "skyleaf/weather/weather_sky.h"

#include <vector>

namespace skyleaf {

struct CumulativeSkyOptions {
  WeatherSkyOptions sky;
  double sun_merge_deg = 0.25;  ///< suns of consecutive steps closer than this are one light
};

struct CumulativeSky {
  std::vector<Light> lights;  ///< sky faces (ids 0 … p−1), suns (p …), then the ground's
  double seconds = 0.0;       ///< the run's length: the lights' excitances are means over it
  int sun_lights = 0, ground_lights = 0;
  std::vector<StepSky> skies;  ///< per step of the run, their face moments dropped
  double worst_horizontal_error = 0.0;
  std::size_t worst_step = 0;  ///< a position in the run
  /// Means over the run, W m⁻²: the file's GHI, the DHI and the beam on the horizontal.
  double ghi_w_m2 = 0.0, dhi_w_m2 = 0.0, direct_horizontal_w_m2 = 0.0;
};

/// The cumulative sky of `steps` (positions in `weather`, in run order; not empty).
CumulativeSky cumulative_weather_sky(const WeatherSeries& weather, const std::vector<std::size_t>& steps,
                                     const CumulativeSkyOptions& options);

}  // namespace skyleaf
