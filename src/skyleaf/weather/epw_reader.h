#pragma once
/// EnergyPlus weather files (EPW; EnergyPlus "Auxiliary Programs", Weather Converter:
/// EPW CSV format). The LOCATION header gives the site and the time zone; DATA PERIODS
/// the rows to expect; each row's GHI, DNI and DHI (fields 14–16, Wh m⁻²) integrate
/// the interval ending at its hour in local standard time (no daylight saving), and
/// each row keeps its own year (a typical-year file mixes months of different years).
#include "skyleaf/weather/weather_series.h"

#include <string>

namespace skyleaf {

struct EpwOptions {
  /// Drop rows whose GHI, DNI or DHI is missing (9999) and count them, instead of
  /// refusing the file at the first one.
  bool skip_missing = false;
};

/// Parses EPW text; `name` is used in messages. Throws InputError "<name>:<line>: …"
/// naming what was expected for: a header that is missing or out of range, a row of
/// the wrong field count or with a non-number, a missing irradiance (unless
/// skip_missing), a negative irradiance, DHI above GHI, rows out of order or with a gap,
/// or fewer or more rows than DATA PERIODS declares.
WeatherSeries parse_epw(const std::string& text, const std::string& name, const EpwOptions& options = {});

/// Reads and parses the file at `path` (InputError if it cannot be opened).
WeatherSeries read_epw(const std::string& path, const EpwOptions& options = {});

}  // namespace skyleaf
