#include "skyleaf/score/compare_output.h"

#include "skyleaf/core/atomic_file.h"
#include "skyleaf/core/csv_format.h"
#include "skyleaf/report/colormap.h"
#include "skyleaf/core/error.h"
#include "skyleaf/mesh/mesh_io.h"
#include "skyleaf/report/plot.h"
#include "skyleaf/sky/sky_summary.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numeric>
#include <sstream>

namespace skyleaf {
namespace {

using json = nlohmann::ordered_json;

// JSON has no NaN: an undefined statistic is null, as the header promises.
json value(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

const char* flux_unit(const SkySource& sky) { return sky.relative ? "Lz sr m2" : "W"; }
const char* irradiance_unit(const SkySource& sky) { return sky.relative ? "Lz sr" : "W m-2"; }

json stats_json(const LeafComparisonStats& s) {
  return {{"leaves", s.leaves},
          {"leaves_compared", s.leaves_compared},
          {"reference_total_flux", s.reference_total_w},
          {"baseline_total_flux", s.baseline_total_w},
          {"total_flux_difference", s.baseline_total_w - s.reference_total_w},
          {"total_relative_difference", value(s.total_relative_difference)},
          {"median_abs_relative_difference", value(s.median_abs_relative)},
          {"p95_abs_relative_difference", value(s.p95_abs_relative)},
          {"max_abs_relative_difference", value(s.max_abs_relative)},
          {"share_over_scored", value(s.share_over_scored)},
          {"spearman", value(s.spearman)},
          {"rank_move_threshold", s.rank_move_threshold},
          {"share_rank_moved", s.share_rank_moved},
          {"top_k", s.top_k},
          {"top_overlap", value(s.top_overlap)}};
}

// The leaves a baseline mis-scores most, by |relative difference|: the "which leaves".
json worst_leaves(const PlantComparison& c, const BaselineComparison& b, std::size_t count) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < b.relative.size(); ++i)
    if (!std::isnan(b.relative[i])) order.push_back(i);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t i, std::size_t j) { return std::abs(b.relative[i]) > std::abs(b.relative[j]); });
  if (order.size() > count) order.resize(count);
  json list = json::array();
  for (std::size_t i : order)
    list.push_back({{"leaf_id", leaf_output_id(c.mesh, c.reference[i].leaf)},
                    {"name", c.reference[i].name},
                    {"reference_flux", c.reference[i].flux_w},
                    {"baseline_flux", b.leaves[i].flux_w},
                    {"relative_difference", b.relative[i]},
                    {"reference_rank", c.reference_ranks[i]},
                    {"baseline_rank", b.ranks[i]}});
  return list;
}

json lights_json(const std::vector<Light>& lights) {
  std::size_t n[3] = {0, 0, 0};
  for (const Light& l : lights) ++n[static_cast<int>(l.kind)];
  return {{"sky", n[0]}, {"sun", n[1]}, {"ground", n[2]}};
}

}  // namespace

std::string compare_csv(const PlantComparison& c, const SkySource& sky) {
  std::ostringstream os;
  os << "# skyleaf compare of " << c.plant_path << " under the sky " << sky.origin << "\n";
  os << "# basis " << compare_basis_name(c.basis) << ": " << compare_basis_description(c.basis) << "\n";
  for (const BaselineComparison& b : c.baselines)
    os << "# " << b.spec.key() << " = " << b.spec.label() << " (" << b.spec.name() << ")\n";
  os << "# flux in " << flux_unit(sky) << " over the whole leaf; irradiance = flux / one-sided leaf area, in "
     << irradiance_unit(sky) << "; relative_difference = (baseline - reference) / reference, empty when the reference "
        "flux is 0; rank 1 = highest irradiance, ties share the average rank\n";
  os << "leaf_id,name,area_m2,reference_flux_w,reference_irradiance_w_m2,reference_rank";
  for (const BaselineComparison& b : c.baselines) {
    const std::string k = b.spec.key();
    os << ',' << k << "_flux_w," << k << "_irradiance_w_m2," << k << "_relative_difference," << k << "_rank";
  }
  os << '\n';
  for (std::size_t i = 0; i < c.reference.size(); ++i) {
    const LeafFlux& l = c.reference[i];
    os << leaf_output_id(c.mesh, l.leaf) << ',' << csv_text(l.name) << ',' << csv_number(l.leaf_area_m2) << ',' << csv_number(l.flux_w)
       << ',' << csv_number(l.irradiance_w_m2) << ',' << csv_number(c.reference_ranks[i]);
    for (const BaselineComparison& b : c.baselines)
      os << ',' << csv_number(b.leaves[i].flux_w) << ',' << csv_number(b.leaves[i].irradiance_w_m2) << ',' << csv_number(b.relative[i])
         << ',' << csv_number(b.ranks[i]);
    os << '\n';
  }
  return os.str();
}

std::string compare_json(const PlantComparison& c, const SkySource& sky, const CompareOptions& o) {
  json j;
  j["program"] = "skyleaf compare";
  j["version"] = skyleaf_version();
  j["plant"] = c.plant_path;
  j["inputs"] = {{"sky", sky.origin},
                 {"samples_per_triangle", o.score.flux.samples},
                 {"sides", o.score.flux.sides == Sides::kTwo ? "two" : "front"},
                 {"receivers", o.score.receivers.empty() ? std::string("(all leaves)") : o.score.receivers},
                 {"up", o.score.load.up == MeshLoadOptions::Up::kZ ? "z" : "y"},
                 {"unit_to_m", o.score.load.unit_to_m},
                 {"north_deg", o.score.load.north_deg},
                 {"visibility", c.visibility}};
  j["basis"] = {{"name", compare_basis_name(c.basis)}, {"description", compare_basis_description(c.basis)}};
  j["units"] = {{"flux", flux_unit(sky)}, {"irradiance", irradiance_unit(sky)}};
  j["definitions"] = {
      {"relative_difference", "(baseline - reference) / reference per leaf flux; undefined (left out) when the "
                              "reference flux is 0"},
      {"percentile", "linear interpolation between order statistics (Hyndman & Fan type 7, numpy's default) of "
                     "|relative difference| over the compared leaves"},
      {"rank", "by leaf irradiance (flux / one-sided area), 1 = highest, ties share the average rank"},
      {"spearman", "Pearson correlation of the average ranks of leaf irradiance; null when undefined"},
      {"share_rank_moved", "share of leaves whose rank changes by more than rank_move_threshold = " +
                               csv_number(o.rank_move_share) + " x leaves"},
      {"top_overlap", "|top k by reference irradiance and top k by baseline irradiance| / k, k = ceil(" +
                          csv_number(o.top_share) + " x leaves); equal irradiances in leaf order"}};
  double area = 0.0;
  for (const LeafFlux& l : c.reference) area += l.leaf_area_m2;
  json ref;
  ref["whole_sky"] = {{"lights", {{"sky", c.budget.sky_lights}, {"sun", c.budget.sun_lights},
                                  {"ground", c.budget.ground_lights}}},
                      {"diffuse_horizontal", c.budget.diffuse_horizontal},
                      {"direct_horizontal", c.budget.direct_horizontal},
                      {"ground_excitance", c.budget.ground_excitance}};
  ref["compared_lights"] = lights_json(c.reference_lights);
  ref["total_flux"] = c.baselines.empty() ? 0.0 : c.baselines.front().stats.reference_total_w;
  ref["leaf_area_m2"] = area;
  ref["receiving_leaves"] = c.reference.size();
  if (!sky.summary_json.empty()) {
    try {
      ref["sky_summary"] = json::parse(sky.summary_json);
    } catch (const json::exception&) {
      ref["sky_summary"] = "(sky.json could not be parsed)";
    }
  }
  j["reference"] = ref;
  json bases = json::array();
  for (const BaselineComparison& b : c.baselines) {
    json e;
    e["name"] = b.spec.name();
    e["label"] = b.spec.label();
    e["key"] = b.spec.key();
    e["lights"] = lights_json(b.lights);
    e["own_lights_horizontal"] = b.horizontal;
    if (b.spec.kind == BaselineKind::kUniform && !b.lights.empty()) e["excitance_each"] = b.lights.front().excitance;
    e["stats"] = stats_json(b.stats);
    e["most_mis_scored_leaves"] = worst_leaves(c, b, 10);
    bases.push_back(e);
  }
  j["baselines"] = bases;
  j["counts"] = {{"triangles", c.mesh.triangle_count()},
                 {"receiver_triangles", c.receiver_triangles},
                 {"leaves", c.mesh.leaves.size()},
                 {"leaf_source", c.report.leaf_source},
                 {"faces_in_file", c.report.faces_in_file},
                 {"faces_scored", c.report.faces_scored},
                 {"rays", c.rays}};
  if (!c.report.warnings.empty()) j["warnings"] = c.report.warnings;
  j["seconds"] = {{"load", c.seconds.load}, {"bvh", c.seconds.bvh}, {"trace", c.seconds.trace},
                  {"aggregate", c.seconds.aggregate}};
  return j.dump(2) + "\n";
}

Canvas compare_plot(const PlantComparison& c, const SkySource& sky) {
  double lo = 0.0, hi = 0.0;
  auto note = [&](double v) {
    if (!(v > 0.0) || !std::isfinite(v)) return;
    lo = lo > 0.0 ? std::min(lo, v) : v;
    hi = std::max(hi, v);
  };
  for (const LeafFlux& l : c.reference) note(l.irradiance_w_m2);
  for (const BaselineComparison& b : c.baselines)
    for (const LeafFlux& l : b.leaves) note(l.irradiance_w_m2);
  PlotStyle style;
  // Shaded leaves sit decades below sunlit ones; a linear axis would crush them to 0.
  style.log_x = style.log_y = lo > 0.0 && hi / lo > 100.0;
  style.one_to_one_line = true;
  const std::string unit = sky.relative ? "Lz sr" : "W/m\xC2\xB2";
  style.title = std::filesystem::path(c.plant_path).filename().string() + ": leaf irradiance, " +
                compare_basis_name(c.basis);
  style.x_label = "reference sky (" + unit + ")";
  style.y_label = "baseline sky (" + unit + ")";
  std::vector<PlotSeries> series;
  int colour = 0;
  for (const BaselineComparison& b : c.baselines) {
    PlotSeries s;
    s.label = b.spec.label();
    s.color = palette_color(colour++);
    for (std::size_t i = 0; i < c.reference.size(); ++i) {
      s.x.push_back(c.reference[i].irradiance_w_m2);
      s.y.push_back(b.leaves[i].irradiance_w_m2);
    }
    series.push_back(std::move(s));
  }
  return render_plot(series, style);
}

std::vector<std::pair<std::string, std::vector<double>>> compare_face_properties(const PlantComparison& c) {
  const std::size_t n = c.mesh.triangle_count();
  // Leaf index → row of the leaf table (receiving leaves only).
  std::vector<std::size_t> row(c.mesh.leaves.size(), c.reference.size());
  for (std::size_t i = 0; i < c.reference.size(); ++i) row[c.reference[i].leaf] = i;
  std::vector<std::pair<std::string, std::vector<double>>> props;
  std::vector<double> receiver(n), reference(n), defined(n, 0.0);
  for (std::size_t t = 0; t < n; ++t) {
    receiver[t] = c.receiver[t];
    reference[t] = c.reference_flux.triangles[t].total_w();
  }
  props.emplace_back("receiver", receiver);
  props.emplace_back("reference_flux_w", reference);
  for (const BaselineComparison& b : c.baselines) {
    std::vector<double> flux(n), rel(n, 0.0);
    for (std::size_t t = 0; t < n; ++t) {
      flux[t] = b.flux.triangles[t].total_w();
      const std::size_t r = row[c.mesh.triangle_leaf[t]];
      if (c.receiver[t] && r < c.reference.size() && !std::isnan(b.relative[r])) {
        rel[t] = b.relative[r];
        defined[t] = 1.0;
      }
    }
    props.emplace_back(b.spec.key() + "_flux_w", std::move(flux));
    props.emplace_back(b.spec.key() + "_relative_difference", std::move(rel));
  }
  props.emplace_back("relative_defined", std::move(defined));
  return props;
}

std::vector<std::string> write_compare_outputs(const PlantComparison& c, const SkySource& sky,
                                               const CompareOptions& options, const std::string& out_dir,
                                               const std::string& stem, PictureFormat picture_format) {
  make_directories(out_dir);
  const std::filesystem::path base(out_dir);
  std::vector<std::string> written;
  const std::string csv = (base / (stem + ".compare.csv")).string();
  write_text_atomically(csv, compare_csv(c, sky));
  written.push_back(csv);
  const std::string ply = (base / (stem + ".compare.ply")).string();
  write_scored_ply(ply, c.mesh, compare_face_properties(c), true);
  written.push_back(ply);
  const std::string picture = (base / (stem + ".compare." + picture_extension(picture_format))).string();
  compare_plot(c, sky).save(picture, picture_format);
  written.push_back(picture);
  // The JSON last: its presence says the other files are complete.
  const std::string js = (base / (stem + ".compare.json")).string();
  write_text_atomically(js, compare_json(c, sky, options));
  written.push_back(js);
  return written;
}

}  // namespace skyleaf
