#include "skyleaf/weather/weather_summary_json.h"

namespace skyleaf {

nlohmann::json weather_file_json(const WeatherSeries& w) {
  return {{"file", w.source},
          {"station", w.station},
          {"latitude_deg", w.site.latitude_deg},
          {"longitude_deg", w.site.longitude_deg},
          {"elevation_m", w.site.elevation_m},
          {"utc_offset_hours", w.utc_offset_hours},
          {"skipped_missing", w.repairs.skipped_missing},
          {"ghi_by_closure", w.repairs.closed_ghi},
          {"dni_by_closure", w.repairs.closed_dni},
          {"dhi_by_closure", w.repairs.closed_dhi},
          {"split_by_erbs_1982", w.repairs.decomposed_erbs},
          {"split_by_dirint_1992", w.repairs.decomposed_dirint}};
}

}  // namespace skyleaf
