#include "skyleaf/score/weather_periods.h"

#include "skyleaf/core/csv_format.h"
#include "skyleaf/core/error.h"
#include "skyleaf/score/scatter_weather_output.h"
#include "skyleaf/score/scene_columns.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace skyleaf {

WeatherPeriod parse_weather_period(const std::string& text) {
  if (text == "day") return WeatherPeriod::kDay;
  if (text == "month") return WeatherPeriod::kMonth;
  if (text == "year") return WeatherPeriod::kYear;
  throw InputError("--every '" + text + "': expected day, month or year");
}

const char* weather_period_name(WeatherPeriod p) {
  switch (p) {
    case WeatherPeriod::kDay: return "date";
    case WeatherPeriod::kMonth: return "month";
    case WeatherPeriod::kYear: return "year";
  }
  return "?";
}

const char* weather_period_file(WeatherPeriod p) {
  switch (p) {
    case WeatherPeriod::kDay: return "daily.csv";
    case WeatherPeriod::kMonth: return "monthly.csv";
    case WeatherPeriod::kYear: return "yearly.csv";
  }
  return "?";
}

std::string weather_period_key(const WeatherSeries& w, std::size_t step, WeatherPeriod period) {
  // The local standard day the step's interval starts in, and its month and year.
  const CivilTime c = to_civil(UtcTime{w.steps[step].start.unix_seconds + w.utc_offset_hours * 3600.0});
  char date[16];
  std::snprintf(date, sizeof date, "%04d-%02d-%02d", c.year, c.month, c.day);
  return std::string(date).substr(0, period == WeatherPeriod::kDay ? 10 : period == WeatherPeriod::kMonth ? 7 : 4);
}

WeatherPeriods::WeatherPeriods(const WeatherSeries& w, const std::vector<std::size_t>& steps, std::size_t leaves,
                               WeatherPeriod period)
    : weather_(w), steps_(steps), leaves_(leaves), period_(period) {
  for (std::size_t s : steps) {
    const std::string date = weather_period_key(w, s, WeatherPeriod::kDay);
    const std::string key = weather_period_key(w, s, period);
    step_period_.push_back(key);
    auto it = sums_.find(key);
    if (it == sums_.end()) {
      const std::vector<double> zero(leaves, 0.0);
      it = sums_.emplace(key, Sums{zero, zero, zero, zero, {}, {}, {}}).first;
      order_.push_back(key);
    }
    if (std::find(it->second.days.begin(), it->second.days.end(), date) == it->second.days.end())
      it->second.days.push_back(date);
  }
}

void WeatherPeriods::add(const WeatherChunk& c) {
  SKYLEAF_CHECK(c.par.size() == c.count && (c.count == 0 || c.scatter_w.size() % c.count == 0));
  const std::size_t width = c.count == 0 ? 0 : c.scatter_w.size() / c.count;
  const std::size_t gw = c.count == 0 ? 0 : c.scatter_group_w.size() / c.count;
  SKYLEAF_CHECK(c.scatter_group_w.size() == c.count * gw);
  for (std::size_t s = 0; s < c.count; ++s) {
    const std::size_t step = steps_[c.first + s];
    const double dt = weather_.steps[step].end.unix_seconds - weather_.steps[step].start.unix_seconds;
    const ParFactors& f = c.par[s];
    Sums& d = sums_.at(step_period_[c.first + s]);
    for (std::size_t l = 0; l < leaves_; ++l) {
      const std::size_t i = s * leaves_ + l;
      d.sun_j[l] += c.sun_w[i] * dt;
      d.sky_j[l] += c.sky_w[i] * dt;
      d.ground_j[l] += c.ground_w[i] * dt;
      d.par_j[l] += (c.sun_w[i] * f.sun + c.sky_w[i] * f.sky + c.ground_w[i] * f.ground) * dt;
    }
    if (width == 0) continue;
    // The same products as the run's sums (add_chunk_scatter_energies), in step order.
    if (d.scatter_j.empty()) d.scatter_j.assign(width, 0.0);
    SKYLEAF_CHECK(d.scatter_j.size() == width);
    for (std::size_t k = 0; k < width; ++k) d.scatter_j[k] += c.scatter_w[s * width + k] * dt;
    if (d.group_j.empty()) d.group_j.assign(gw, 0.0);
    for (std::size_t k = 0; k < gw; ++k) d.group_j[k] += c.scatter_group_w[s * gw + k] * dt;
  }
}

std::string WeatherPeriods::csv(const WeatherScore& score) const {
  std::ostringstream os;
  os << "# PAR = " << kParFractionOfShortwave << " x shortwave (Szeicz 1974), split between sky and sun by "
     << "Spitters et al. 1986; " << kMicromolPerJoulePar << " umol per J of PAR (McCree 1972); local standard time";
  if (period_ != WeatherPeriod::kDay) os << "; DLI the mean over the period's days";
  os << "\n" << weather_period_name(period_) << (period_ == WeatherPeriod::kDay ? "" : ",days")
     << ',' << scene_column_names(score.layout.get()) << "leaf_id,name,energy_mj,energy_sun_mj,energy_sky_mj,energy_ground_mj,par_mol,dli_mol_m2_d"
     << (score.scatter ? scatter_weather_header(*score.scatter) : "") << '\n';
  for (const std::string& key : order_) {
    const Sums& d = sums_.at(key);
    for (std::size_t l = 0; l < leaves_; ++l) {
      const double total = d.sun_j[l] + d.sky_j[l] + d.ground_j[l];
      const double par_mol = d.par_j[l] * kMicromolPerJoulePar * 1e-6;
      const double area = score.leaves[l].leaf_area_m2;
      const double days = static_cast<double>(d.days.size());
      os << key;
      if (period_ != WeatherPeriod::kDay) os << ',' << d.days.size();
      os << ',' << scene_leaf_cells(score.layout.get(), score.leaves[l].leaf) << score.leaf_ids[l] << ','
         << csv_text(score.leaves[l].name) << ',' << csv_number(total * 1e-6)
         << ',' << csv_number(d.sun_j[l] * 1e-6) << ',' << csv_number(d.sky_j[l] * 1e-6) << ','
         << csv_number(d.ground_j[l] * 1e-6) << ',' << csv_number(par_mol) << ','
         << csv_number(area > 0.0 ? par_mol / area / days : 0.0);
      if (score.scatter) {
        // A period without a step of the run cannot be: every period is some step's.
        const WeatherScatterModel& m = score.scatter->model;
        const std::vector<double> none(m.width(), 0.0), no_groups(m.group_width(), 0.0);
        os << scatter_weather_cells(m, d.scatter_j.empty() ? none : d.scatter_j,
                                    d.scatter_j.empty() ? no_groups : d.group_j, l, total);
      }
      os << '\n';
    }
  }
  return os.str();
}

}  // namespace skyleaf
