#include "skyleaf/score/weather_daily.h"

#include "skyleaf/core/csv_format.h"

#include <cstdio>
#include <sstream>

namespace skyleaf {

WeatherDays::WeatherDays(const WeatherSeries& w, const std::vector<std::size_t>& steps, std::size_t leaves)
    : weather_(w), steps_(steps), leaves_(leaves) {
  for (std::size_t s : steps) {
    // The local standard day the step's interval starts in.
    const CivilTime c = to_civil(UtcTime{w.steps[s].start.unix_seconds + w.utc_offset_hours * 3600.0});
    char date[16];
    std::snprintf(date, sizeof date, "%04d-%02d-%02d", c.year, c.month, c.day);
    step_day_.push_back(date);
    if (days_.find(date) == days_.end()) {
      days_[date] = Day{std::vector<double>(leaves, 0.0), std::vector<double>(leaves, 0.0), std::vector<double>(leaves, 0.0)};
      order_.push_back(date);
    }
  }
}

void WeatherDays::add(const WeatherChunk& c) {
  for (std::size_t s = 0; s < c.count; ++s) {
    const std::size_t step = steps_[c.first + s];
    const double dt = weather_.steps[step].end.unix_seconds - weather_.steps[step].start.unix_seconds;
    Day& d = days_.at(step_day_[c.first + s]);
    for (std::size_t l = 0; l < leaves_; ++l) {
      d.sun_j[l] += c.sun_w[s * leaves_ + l] * dt;
      d.sky_j[l] += c.sky_w[s * leaves_ + l] * dt;
      d.ground_j[l] += c.ground_w[s * leaves_ + l] * dt;
    }
  }
}

std::string WeatherDays::csv(const WeatherScore& score) const {
  std::ostringstream os;
  os << "# PAR = " << kParFractionOfShortwave << " x shortwave (Szeicz 1974); " << kMicromolPerJoulePar
     << " umol per J of PAR (McCree 1972); days in local standard time\n";
  os << "date,leaf_id,name,energy_mj,energy_sun_mj,energy_sky_mj,energy_ground_mj,par_mol,dli_mol_m2_d\n";
  for (const std::string& date : order_) {
    const Day& d = days_.at(date);
    for (std::size_t l = 0; l < leaves_; ++l) {
      const double total = d.sun_j[l] + d.sky_j[l] + d.ground_j[l];
      const double par_mol = total * kParFractionOfShortwave * kMicromolPerJoulePar * 1e-6;
      const double area = score.leaves[l].leaf_area_m2;
      os << date << ',' << score.leaf_ids[l] << ',' << csv_text(score.leaves[l].name) << ',' << csv_number(total * 1e-6)
         << ',' << csv_number(d.sun_j[l] * 1e-6) << ',' << csv_number(d.sky_j[l] * 1e-6) << ','
         << csv_number(d.ground_j[l] * 1e-6) << ',' << csv_number(par_mol) << ','
         << csv_number(area > 0.0 ? par_mol / area : 0.0) << '\n';
    }
  }
  return os.str();
}

}  // namespace skyleaf
