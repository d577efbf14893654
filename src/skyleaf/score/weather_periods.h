#pragma once
/// Per-period sums of a weather run (local standard days, months or years of the
/// weather file; EPW has no daylight saving) in the units plant modellers use: energy
/// (MJ of shortwave, split into sun, sky and ground), PAR (mol of photons, each part
/// by its own factor, weather/light_quantity.h) and the daily light integral (DLI,
/// mol m⁻² d⁻¹ of one-sided leaf area; over a month or a year, the mean of its days).
#include "skyleaf/score/weather_score.h"

#include <map>
#include <string>
#include <vector>

namespace skyleaf {

enum class WeatherPeriod { kDay, kMonth, kYear };
WeatherPeriod parse_weather_period(const std::string& text);  ///< day|month|year; InputError otherwise
const char* weather_period_name(WeatherPeriod p);
/// The file a period table is written to: "daily.csv", "monthly.csv", "yearly.csv".
const char* weather_period_file(WeatherPeriod p);

/// The local standard day (YYYY-MM-DD), month (YYYY-MM) or year of the start of
/// `weather` step `step`.
std::string weather_period_key(const WeatherSeries& weather, std::size_t step, WeatherPeriod period);

/// Adds up the chunks of a run per period and leaf.
class WeatherPeriods {
 public:
  WeatherPeriods(const WeatherSeries& weather, const std::vector<std::size_t>& steps, std::size_t leaves,
                 WeatherPeriod period);
  void add(const WeatherChunk& chunk);
  /// date|month|year,[days,]leaf_id,name,energy_mj,energy_sun_mj,energy_sky_mj,
  /// energy_ground_mj,par_mol,dli_mol_m2_d (days: the local days the period's steps touch);
  /// with --optics (score.scatter) weather.csv's per-band cells after them
  /// (scatter_weather_output.h), each the sum of the period's steps.
  std::string csv(const WeatherScore& score) const;

 private:
  struct Sums {
    std::vector<double> sun_j, sky_j, ground_j, par_j;
    std::vector<std::string> days;  // the distinct local dates met
    std::vector<double> scatter_j;  // with --optics: the functionals (WeatherChunk::scatter_w) × step length
    std::vector<double> group_j;    // and their groups' (WeatherChunk::scatter_group_w)
  };
  const WeatherSeries& weather_;
  const std::vector<std::size_t>& steps_;
  std::size_t leaves_;
  WeatherPeriod period_;
  std::vector<std::string> step_period_;  // the period of each step of the run
  std::map<std::string, Sums> sums_;
  std::vector<std::string> order_;        // periods in the order first met (file order)
};

}  // namespace skyleaf
