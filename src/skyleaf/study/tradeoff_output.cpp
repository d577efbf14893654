#include "skyleaf/study/tradeoff_output.h"

#include "skyleaf/core/atomic_file.h"
#include "skyleaf/report/colormap.h"
#include "skyleaf/core/csv_format.h"
#include "skyleaf/report/plot.h"
#include "skyleaf/sky/sky_summary.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <sstream>

namespace skyleaf {
namespace {

using json = nlohmann::ordered_json;

std::string percent(double x) {
  char buf[32];
  const double p = 100.0 * x;
  std::snprintf(buf, sizeof buf, std::abs(p) >= 10.0 ? "%.1f %%" : std::abs(p) >= 1.0 ? "%.2f %%" : "%.3f %%", p);
  return buf;
}

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, s >= 10.0 ? "%.1f" : s >= 0.1 ? "%.2f" : "%.3f", s);
  return buf;
}

std::string plant_name(const TradeoffStudy& s) { return std::filesystem::path(s.plant_path).filename().string(); }

}  // namespace

std::string tradeoff_csv(const TradeoffStudy& study) {
  std::ostringstream os;
  os << "family,label,lights,samples,steps,traced_lights,rays,sky_s,trace_s,seconds,median,p95,max,total,"
        "leaves_compared,leaves_excluded,pareto_median,pareto_p95\n";
  for (const TradeoffPoint& p : study.points)
    os << p.family << ',' << csv_text(p.label) << ',' << p.lights << ',' << p.samples << ',' << p.steps << ','
       << p.traced_lights << ',' << p.rays << ',' << csv_number(p.sky_seconds) << ',' << csv_number(p.trace_seconds)
       << ',' << csv_number(p.seconds()) << ',' << csv_number(p.error.median) << ',' << csv_number(p.error.p95) << ','
       << csv_number(p.error.max) << ',' << csv_number(p.error.total) << ',' << p.error.compared << ','
       << p.error.excluded << ',' << (p.pareto_median ? 1 : 0) << ',' << (p.pareto_p95 ? 1 : 0) << '\n';
  return os.str();
}

std::string tradeoff_markdown(const TradeoffStudy& s) {
  std::ostringstream os;
  os << "### " << plant_name(s) << " — " << s.sky_label << "\n\n";
  if (!s.sky_description.empty()) os << "Sky: " << s.sky_description << ".\n";
  os << s.triangles << " triangles, " << s.receiver_triangles << " receiver triangles in " << s.leaves
     << " receiving leaves";
  if (s.leaf_subset) os << " (a fixed random subset of the plant's " << s.leaves_in_plant << "; all triangles cast shadows)";
  os << ". E_h = " << seconds_text(s.global_horizontal_w_m2) << " W/m², diffuse share "
     << percent(s.diffuse_fraction) << ". Reference: " << s.reference.rays << " rays, "
     << seconds_text(s.reference_seconds) << " s, largest per-leaf relative standard error "
     << percent(s.reference.max_relative_se) << (s.reference.converged ? "" : " (target not reached)") << ".\n\n";
  os << "| point | rays | sky s | trace s | median | p95 | max | total canopy |\n";
  os << "|---|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const TradeoffPoint& p : s.points) {
    const bool front = p.pareto_median || p.pareto_p95;
    os << "| " << (front ? "**" + p.label + "**" : p.label) << " | " << p.rays << " | " << seconds_text(p.sky_seconds)
       << " | " << seconds_text(p.trace_seconds) << " | " << percent(p.error.median) << " | " << percent(p.error.p95)
       << " | " << percent(p.error.max) << " | " << percent(p.error.total) << " |\n";
  }
  os << "\nBold: on the Pareto front of time against median or p95 error.";
  if (!s.skipped.empty()) {
    os << " Not run (p·m above the rays-per-triangle cap):";
    for (std::size_t i = 0; i < s.skipped.size(); ++i) os << (i ? ", " : " ") << s.skipped[i];
    os << ".";
  }
  os << "\n";
  return os.str();
}

std::string tradeoff_json(const TradeoffStudy& s) {
  json j;
  j["skyleaf_version"] = skyleaf_version();
  j["plant"] = s.plant_path;
  j["sky"] = s.sky_label;
  j["sky_description"] = s.sky_description;
  j["triangles"] = s.triangles;
  j["receiver_triangles"] = s.receiver_triangles;
  j["leaves"] = s.leaves;
  j["leaves_in_plant"] = s.leaves_in_plant;
  j["span"] = s.span;
  j["base_steps"] = s.base_steps;
  j["global_horizontal_w_m2"] = s.global_horizontal_w_m2;
  j["diffuse_horizontal_w_m2"] = s.diffuse_horizontal_w_m2;
  j["diffuse_fraction"] = s.diffuse_fraction;
  j["reference"] = {{"rays", s.reference.rays},
                    {"seconds", s.reference_seconds},
                    {"max_relative_se", s.reference.max_relative_se},
                    {"converged", s.reference.converged},
                    {"ground", reference_ground_name(s.reference.ground)}};
  json points = json::array();
  for (const TradeoffPoint& p : s.points)
    points.push_back({{"family", p.family},
                      {"label", p.label},
                      {"lights", p.lights},
                      {"samples", p.samples},
                      {"steps", p.steps},
                      {"traced_lights", p.traced_lights},
                      {"rays", p.rays},
                      {"sky_seconds", p.sky_seconds},
                      {"trace_seconds", p.trace_seconds},
                      {"median", p.error.median},
                      {"p95", p.error.p95},
                      {"max", p.error.max},
                      {"total", p.error.total},
                      {"pareto_median", p.pareto_median},
                      {"pareto_p95", p.pareto_p95}});
  j["points"] = points;
  j["skipped"] = s.skipped;
  return j.dump(2) + "\n";
}

Canvas tradeoff_plot(const TradeoffStudy& s) {
  struct Panel {
    const char* name;
    std::function<double(const TradeoffPoint&)> error;
    std::function<bool(const TradeoffPoint&)> front;
  };
  const std::vector<Panel> panels{
      {"median per-leaf error", [](const TradeoffPoint& p) { return p.error.median; },
       [](const TradeoffPoint& p) { return p.pareto_median; }},
      {"95th-percentile per-leaf error", [](const TradeoffPoint& p) { return p.error.p95; },
       [](const TradeoffPoint& p) { return p.pareto_p95; }},
      {"|total canopy error|", [](const TradeoffPoint& p) { return std::abs(p.error.total); },
       [](const TradeoffPoint&) { return false; }},
  };
  std::vector<Canvas> panels_drawn;
  for (const Panel& panel : panels) {
    std::vector<PlotSeries> series;
    // One series per m (the grid), one for the n sweep, one per baseline.
    auto series_for = [&](const std::string& label, Rgb colour) -> PlotSeries& {
      for (PlotSeries& x : series)
        if (x.label == label) return x;
      PlotSeries x;
      x.label = label;
      x.color = colour;
      series.push_back(x);
      return series.back();
    };
    int colour = 0;
    for (const TradeoffPoint& p : s.points) {
      std::string label;
      if (p.family == "baseline" || p.family == "tolerance") label = p.label;
      else if (p.family == "penumbra") label = "penumbra M=" + std::to_string(p.samples);
      else if (s.span && p.steps != s.base_steps) label = "n sweep (p=" + std::to_string(p.lights) + ")";
      else label = "m=" + std::to_string(p.samples) + (s.span ? ", n=" + std::to_string(s.base_steps) : "");
      const bool is_new = std::none_of(series.begin(), series.end(), [&](const PlotSeries& x) { return x.label == label; });
      PlotSeries& x = series_for(label, palette_color(is_new ? colour++ : 0));
      x.x.push_back(p.seconds());
      x.y.push_back(panel.error(p));
    }
    PlotSeries front;
    front.label = "Pareto front";
    front.color = Rgb{0, 0, 0};
    front.points = false;
    front.lines = true;
    std::vector<const TradeoffPoint*> on;
    for (const TradeoffPoint& p : s.points)
      if (panel.front(p)) on.push_back(&p);
    std::sort(on.begin(), on.end(), [](auto* a, auto* b) { return a->seconds() < b->seconds(); });
    for (const TradeoffPoint* p : on) {
      front.x.push_back(p->seconds());
      front.y.push_back(panel.error(*p));
    }
    if (!on.empty()) series.push_back(front);
    PlotStyle style;
    style.title = plant_name(s) + ", " + s.sky_label + ": " + panel.name;
    style.x_label = "seconds (sky + trace, 2 threads)";
    style.y_label = "relative error";
    style.log_x = style.log_y = true;
    style.width = 640;
    style.height = 520;
    panels_drawn.push_back(render_plot(series, style));
  }
  int width = 0, height = 0;
  for (const Canvas& c : panels_drawn) {
    width += c.width();
    height = std::max(height, c.height());
  }
  Canvas page(width, height);
  int x = 0;
  for (const Canvas& c : panels_drawn) {
    page.paste(c, x, 0);
    x += c.width();
  }
  return page;
}

std::vector<std::string> write_tradeoff_outputs(const TradeoffStudy& study, const std::string& dir,
                                                const std::string& stem, PictureFormat picture_format) {
  make_directories(dir);
  const std::filesystem::path base(dir);
  std::vector<std::string> written;
  const std::string csv = (base / (stem + "_study.csv")).string();
  write_text_atomically(csv, tradeoff_csv(study));
  written.push_back(csv);
  const std::string md = (base / (stem + "_study.md")).string();
  write_text_atomically(md, tradeoff_markdown(study));
  written.push_back(md);
  const std::string picture = (base / (stem + "_study." + picture_extension(picture_format))).string();
  tradeoff_plot(study).save(picture, picture_format);
  written.push_back(picture);
  // The JSON last: its presence says the other files are complete.
  const std::string js = (base / (stem + "_study.json")).string();
  write_text_atomically(js, tradeoff_json(study));
  written.push_back(js);
  return written;
}

}  // namespace skyleaf
