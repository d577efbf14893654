#pragma once
/// Measured weather as skyleaf uses it: a site and a run of intervals, each with the
/// irradiances measured over it. Readers (epw_reader.h) fill it; the sky of each step
/// is built from it. Irradiances are means over the interval, W m⁻² (an EPW hour's Wh
/// m⁻² is the same number).
#include "skyleaf/core/utc_time.h"
#include "skyleaf/sky/solar_position.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace skyleaf {

/// The largest irradiance a step may carry: above the solar constant (1361 W m⁻²) by a
/// margin for cloud-edge bursts in sub-hourly data; anything higher is a unit error.
inline constexpr double kMaxIrradianceWm2 = 2000.0;

struct WeatherStep {
  UtcTime start, end;  ///< the interval the irradiances are means over, [start, end)
  /// Where the sun is placed for the step: the middle of the interval.
  UtcTime sun_at() const { return UtcTime{0.5 * (start.unix_seconds + end.unix_seconds)}; }
  double ghi_w_m2 = 0.0;  ///< global horizontal
  double dni_w_m2 = 0.0;  ///< direct normal
  double dhi_w_m2 = 0.0;  ///< diffuse horizontal
  /// Air temperature and pressure for the refraction of the sun's position, where the
  /// file has them (missing values stay empty: SPA then uses its standard atmosphere).
  std::optional<double> dry_bulb_c, pressure_mbar;
  std::size_t line = 0;  ///< 1-based line of the file, for messages
};

/// What a reader changed or left out, each counted: never a silent change.
struct WeatherRepairs {
  std::size_t skipped_missing = 0;  ///< steps dropped for a missing irradiance (--skip-missing)
  std::size_t first_skipped_line = 0;
  std::size_t closed_ghi = 0, closed_dni = 0, closed_dhi = 0;  ///< steps whose value came by closure
  std::size_t decomposed_erbs = 0;  ///< steps whose DNI and DHI were split from GHI (Erbs et al. 1982)
  std::size_t decomposed_dirint = 0;  ///< … by DIRINT (Perez et al. 1992)
};

struct WeatherSeries {
  std::string source;   ///< the file read
  std::string station;  ///< e.g. "Chicago Ohare Intl Ap, IL, USA (WMO 725300)"
  Site site;
  /// Hours the file's local standard time is ahead of UTC (−6 for Chicago).
  double utc_offset_hours = 0.0;
  std::vector<WeatherStep> steps;  ///< in file order
  WeatherRepairs repairs;
};

}  // namespace skyleaf
