#pragma once
/// Joining the parts of a weather run (docs/batch.md, "Splitting a weather run"): rows
/// of one plant and weather file whose windows split one run (a year into months, for
/// Slurm array tasks) become the four files that one row over the whole run writes.
/// The time series are concatenated in the parts' order; weather.csv and daily.csv are
/// then made from the joined series by the very code of a run (weather_output.h,
/// weather_periods.h), summing each leaf's steps in the same order, so a day cut by a part
/// boundary is one day and the tables are the one run's, byte for byte; weather.json
/// sums the parts' counts, energies, rays and seconds, takes the worst error, and spans
/// the first part's start to the last part's end.
#include <string>
#include <vector>

namespace skyleaf {

/// One part: its files are `<prefix>.timeseries.nc`, `.weather.csv`, `.daily.csv`,
/// `.weather.json` (OUT/rows/<id>/<stem>).
struct WeatherPart {
  std::string id;
  std::string prefix;
};

/// Writes `<out_prefix>.timeseries.nc`, `.weather.csv`, `.daily.csv` and
/// `.weather.json` from `parts`, which are in time order (jobs-file order). Throws
/// InputError naming the file for a missing or unreadable part, parts that are not of
/// one run (another plant, weather file, sky, samples or leaves), and parts whose steps
/// overlap.
void merge_weather_parts(const std::vector<WeatherPart>& parts, const std::string& out_prefix);

}  // namespace skyleaf
