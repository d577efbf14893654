#pragma once
/// Weather from a CSV table: a `time` column of ISO 8601 times (with their UTC offset,
/// or local times in an IANA zone) and any of `ghi`, `dni`, `dhi` (W m⁻², means over
/// each row's interval). Two of the three give the third by closure (GHI = DHI + DNI
/// cos z, with the sun at the middle of the interval); GHI alone is split by Erbs et
/// al. (1982) or DIRINT (decomposition.h). Every repair is counted in WeatherRepairs, and each
/// row's source is kept: nothing is changed silently.
#include "skyleaf/weather/decomposition.h"
#include "skyleaf/weather/weather_series.h"

#include <optional>
#include <string>

namespace skyleaf {

/// What a row's time stands for.
enum class IntervalLabel { kEnding, kStarting, kMiddle };
IntervalLabel parse_interval_label(const std::string& text);  ///< ending|starting|middle; InputError otherwise

struct CsvWeatherOptions {
  Site site;                 ///< a CSV file names no place: the caller's --lat/--lon/--elevation
  std::string time_zone;     ///< IANA zone of times given without an offset ("" = such times are refused)
  IntervalLabel label = IntervalLabel::kEnding;
  std::optional<double> interval_s;  ///< each row's length; default the spacing of the first two rows
  bool skip_missing = false;         ///< drop rows with an empty or NaN irradiance, counted
  /// How GHI alone is split: Erbs et al. (1982) row by row, or DIRINT (Perez et al.
  /// 1992), which also looks at the rows before and after and at a `dew_point_c`
  /// column where the table has one.
  DecompositionModel decomposition = DecompositionModel::kErbs;
};

/// Parses CSV weather text; `name` is used in messages. InputError "<name>:<line>: …"
/// for: no `time` column or none of ghi/dni/dhi, or only dni or only dhi; a time that
/// does not parse or has no offset without a zone; rows whose intervals overlap or go
/// back in time; a negative irradiance; DHI above GHI; a missing value (unless
/// skip_missing); and light at night: GHI > 0 with the sun more than 6° below the
/// horizon all interval (a wrong zone or label, most often).
WeatherSeries parse_csv_weather(const std::string& text, const std::string& name, const CsvWeatherOptions& options);

WeatherSeries read_csv_weather(const std::string& path, const CsvWeatherOptions& options);

}  // namespace skyleaf
