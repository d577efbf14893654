#pragma once
/// A typical-year file (TMY, IWEC, the EPW files of climate.onebuilding.org) stitches
/// its months from different years, so its times go back and forth across month
/// boundaries. place_in_year restamps every step into one calendar year of the file's
/// local standard time, so that the run is one monotonic year: --from/--to windows
/// across months work, and xarray can resample the time series.
#include "skyleaf/weather/weather_series.h"

namespace skyleaf {

/// Moves each step of `weather` to the same local month, day and hour in `year`. A
/// February 29 when `year` is not a leap year, or steps that no longer go forward
/// without overlapping, are an InputError naming the file's line.
void place_in_year(WeatherSeries& weather, int year);

/// True when the steps go forward in time without overlapping.
bool in_time_order(const WeatherSeries& weather);

}  // namespace skyleaf
