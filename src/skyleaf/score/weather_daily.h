#pragma once
/// Per-day sums of a weather run and the units plant modellers use: energy (MJ), PAR
/// (mol) and the daily light integral (DLI, mol m⁻² d⁻¹ of one-sided leaf area).
/// Days are the weather file's local standard days (EPW has no daylight saving).
///
/// PAR is taken as 0.50 of global shortwave (Szeicz 1974, J. Appl. Ecol. 11:617–636;
/// the value of SUCROS/WOFOST) and 4.57 µmol per joule of PAR (McCree 1972, Agric.
/// Meteorol. 10:443–453, for daylight). Diffuse light is richer in PAR than the direct
/// beam (Spitters et al. 1986, Agric. For. Meteorol. 38:217–229), but an EPW file
/// carries no spectral information to choose per-step fractions from, so one fraction
/// serves both; both constants are written into every output that uses them.
#include "skyleaf/score/weather_score.h"

#include <map>
#include <string>
#include <vector>

namespace skyleaf {

inline constexpr double kParFractionOfShortwave = 0.50;
inline constexpr double kMicromolPerJoulePar = 4.57;

/// Adds up the chunks of a run per local day and leaf.
class WeatherDays {
 public:
  WeatherDays(const WeatherSeries& weather, const std::vector<std::size_t>& steps, std::size_t leaves);
  void add(const WeatherChunk& chunk);
  /// date,leaf_id,name,energy_mj,energy_sun_mj,energy_sky_mj,energy_ground_mj,par_mol,dli_mol_m2_d.
  std::string csv(const WeatherScore& score) const;

 private:
  struct Day {
    std::vector<double> sun_j, sky_j, ground_j;
  };
  const WeatherSeries& weather_;
  const std::vector<std::size_t>& steps_;
  std::size_t leaves_;
  std::vector<std::string> step_day_;  // the local date of each step of the run
  std::map<std::string, Day> days_;
  std::vector<std::string> order_;     // dates in the order first met (file order)
};

}  // namespace skyleaf
