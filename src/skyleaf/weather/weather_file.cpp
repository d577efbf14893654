#include "skyleaf/weather/weather_file.h"

#include "skyleaf/core/error.h"
#include "skyleaf/weather/weather_year.h"

#include <cctype>

namespace skyleaf {
namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

bool is_csv_weather_path(const std::string& path, const std::string& flag) {
  std::string lower = path;
  for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  const bool csv = ends_with(lower, ".csv");
  if (!csv && !ends_with(lower, ".epw"))
    throw InputError(flag + " " + path + ": expected an EnergyPlus .epw file or a .csv table (time,ghi,dni,dhi)");
  return csv;
}

WeatherSeries read_weather_file(const WeatherFileRequest& r) {
  WeatherSeries w = r.csv ? read_csv_weather(r.path, r.csv_options) : read_epw(r.path, r.epw_options);
  if (r.year) place_in_year(w, *r.year);
  return w;
}

}  // namespace skyleaf
