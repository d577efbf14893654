#include "skyleaf/study/accuracy_study.h"

#include "skyleaf/core/error.h"
#include "skyleaf/core/table_numbers.h"
#include "skyleaf/trace/triangle_samples.h"
#include "skyleaf/trace/visibility.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace skyleaf {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Quantile q of sorted values, linear between order statistics (position q·(n − 1)).
double quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  const double pos = q * static_cast<double>(sorted.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::floor(pos));
  if (i + 1 >= sorted.size()) return sorted.back();
  const double f = pos - static_cast<double>(i);
  return sorted[i] + f * (sorted[i + 1] - sorted[i]);
}

double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return quantile(v, 0.5);
}

std::string percent(double x) {
  char buf[32];
  const double p = 100.0 * x;
  if (std::abs(p) >= 10.0) std::snprintf(buf, sizeof buf, "%.1f %%", p);
  else if (std::abs(p) >= 1.0) std::snprintf(buf, sizeof buf, "%.2f %%", p);
  else std::snprintf(buf, sizeof buf, "%.3f %%", p);
  return buf;
}


}  // namespace

static int max_samples(const ReferenceResult& r) {
  int n = 0;
  for (const TriangleReference& t : r.triangles) n = std::max(n, t.samples_per_side);
  return n;
}

ReferenceResult timed_reference(const Mesh& mesh, const std::vector<uint8_t>& receiver, const Sky& sky,
                                EmbreeScene& scene, const ReferenceOptions& options, double& seconds, int& most) {
  // One ray per call: Embree's single-ray path is the cheap one for that.
  const OcclusionMode before = scene.mode();
  scene.set_mode(OcclusionMode::kSingle);
  const auto t0 = std::chrono::steady_clock::now();
  ReferenceResult r = compute_reference_flux(mesh, receiver, sky, scene, options);
  seconds = seconds_since(t0);
  scene.set_mode(before);
  most = max_samples(r);
  r.triangles.clear();
  r.triangles.shrink_to_fit();
  return r;
}


std::vector<AccuracySky> default_accuracy_skies() {
  std::vector<AccuracySky> skies;
  AccuracySky clear;
  clear.label = "clear";
  clear.description = "CIE 12 with the sun (Bird clear-sky DHI and DNI), absolute, the instant "
                      "`--at 2026-06-21T10:00Z` at 51.97 N 5.67 E";
  clear.conditions.model = parse_sky_model("cie:12");
  clear.conditions.site = {51.97, 5.67, 0.0};
  clear.conditions.timing = SunTiming::kInstant;
  clear.conditions.at = parse_utc_time("2026-06-21T10:00Z");
  skies.push_back(clear);

  AccuracySky overcast;
  overcast.label = "overcast";
  overcast.description = "CIE 1, no sun: `--model cie:1 --dhi 150 --dni 0 --sun-zenith 50 --sun-azimuth 180`";
  overcast.conditions.model = parse_sky_model("cie:1");
  overcast.conditions.site = {51.97, 5.67, 0.0};
  overcast.conditions.timing = SunTiming::kFixed;
  overcast.conditions.sun_zenith_rad = deg_to_rad(50.0);
  overcast.conditions.sun_azimuth_rad = deg_to_rad(180.0);
  overcast.conditions.dhi_w_m2 = 150.0;
  overcast.conditions.dni_w_m2 = 0.0;
  skies.push_back(overcast);
  return skies;
}

ReferenceOptions study_reference_options() {
  ReferenceOptions o;
  o.samples_per_side = 256;
  o.ground = ReferenceGround::kSingleLight;
  o.target_relative_se = 0.0005;
  o.max_samples_per_side = 1 << 14;
  return o;
}

LeafErrorStats leaf_error_stats(const std::vector<LeafFlux>& scored, const std::vector<LeafReference>& reference,
                                double exclude_below) {
  if (scored.size() != reference.size()) throw std::logic_error("leaf_error_stats: leaf counts differ");
  std::vector<double> ref;
  for (const LeafReference& r : reference) ref.push_back(r.flux_w);
  const double floor_w = exclude_below * median_of(ref);
  LeafErrorStats s;
  std::vector<double> errors;
  double sum = 0.0, sum_ref = 0.0;
  for (std::size_t l = 0; l < scored.size(); ++l) {
    if (scored[l].leaf != reference[l].leaf) throw std::logic_error("leaf_error_stats: leaves differ");
    sum += scored[l].flux_w;
    sum_ref += reference[l].flux_w;
    if (!(reference[l].flux_w > 0.0) || reference[l].flux_w < floor_w) {
      ++s.excluded;
      continue;
    }
    errors.push_back(std::abs(scored[l].flux_w - reference[l].flux_w) / reference[l].flux_w);
  }
  std::sort(errors.begin(), errors.end());
  s.compared = errors.size();
  s.median = quantile(errors, 0.5);
  s.p95 = quantile(errors, 0.95);
  s.max = errors.empty() ? 0.0 : errors.back();
  s.total = sum_ref > 0.0 ? (sum - sum_ref) / sum_ref : 0.0;
  return s;
}

AccuracyStudy run_accuracy_study(const std::string& plant_path, const ScoreOptions& score,
                                 const AccuracyStudyOptions& options) {
  for (int p : options.lights) validate(DiscretizeOptions{p});
  for (int m : options.samples)
    if (!is_valid_sample_count(m)) throw InputError("study sample count " + std::to_string(m) + " is not a square in [1, 1024]");
  if (options.lights.empty() || options.samples.empty()) throw InputError("the study needs at least one p and one m");
  validate(options.reference);
  if (!(options.exclude_below >= 0.0 && options.exclude_below < 1.0))
    throw InputError("study exclusion fraction " + std::to_string(options.exclude_below) + " is outside [0, 1)");
  const std::vector<AccuracySky> skies = options.skies.empty() ? default_accuracy_skies() : options.skies;

  AccuracyStudy study;
  study.plant_path = plant_path;
  study.exclude_below = options.exclude_below;
  MeshLoadReport report;
  const Mesh mesh = load_mesh(plant_path, score.load, &report);
  const std::vector<uint8_t> receiver = select_receivers(mesh, score.receivers);
  study.triangles = mesh.triangle_count();
  for (uint8_t r : receiver) study.receiver_triangles += r;
  EmbreeScene scene(mesh);
  study.visibility = scene.name();

  for (const AccuracySky& sky_spec : skies) {
    AccuracySkyResult out;
    out.sky = sky_spec;
    // The reference sees the radiance, the sun and the ground light, none of which
    // depends on p (the physical ground is b·E_h), so the smallest p builds it fastest.
    DiscretizeOptions small = sky_spec.discretize;
    small.lights = 4;
    const Sky reference_sky = make_sky(sky_spec.conditions, small);
    out.global_horizontal_w_m2 = reference_sky.budget.global_horizontal;
    out.diffuse_horizontal_w_m2 = reference_sky.budget.exact_horizontal;
    out.reference = timed_reference(mesh, receiver, reference_sky, scene, options.reference, out.reference_seconds,
                                    out.reference_max_samples);
    if (study.leaves == 0) study.leaves = out.reference.leaves.size();

    std::vector<LeafFlux> finest;
    for (int p : options.lights) {
      DiscretizeOptions d = sky_spec.discretize;
      d.lights = p;
      auto t0 = std::chrono::steady_clock::now();
      const Sky sky = make_sky(sky_spec.conditions, d);
      const double sky_seconds = seconds_since(t0);
      for (int m : options.samples) {
        FluxOptions f = score.flux;
        f.samples = m;
        t0 = std::chrono::steady_clock::now();
        const FluxResult flux = compute_flux(mesh, receiver, sky.lights, scene, f);
        AccuracyRow row;
        row.trace_seconds = seconds_since(t0);
        row.sky_seconds = sky_seconds;
        row.lights = p;
        row.samples = m;
        row.rays = flux.rays;
        std::vector<LeafFlux> leaves = leaf_fluxes(mesh, flux, receiver);
        row.error = leaf_error_stats(leaves, out.reference.leaves, options.exclude_below);
        out.rows.push_back(row);
        if (p == options.lights.back() && m == options.samples.back()) finest = std::move(leaves);
      }
    }
    if (options.isotropic_ground_row) {
      ReferenceOptions iso = options.reference;
      iso.ground = ReferenceGround::kIsotropic;
      double seconds = 0.0;
      int most = 0;
      out.isotropic_reference = timed_reference(mesh, receiver, reference_sky, scene, iso, seconds, most);
      out.isotropic_error = leaf_error_stats(finest, out.isotropic_reference.leaves, options.exclude_below);
      out.has_isotropic_row = true;
    }
    study.skies.push_back(std::move(out));
  }
  return study;
}

std::string format_accuracy_table(const AccuracyStudy& study) {
  std::ostringstream os;
  os << "Plant `" << study.plant_path << "`: " << with_commas(study.triangles) << " triangles ("
     << with_commas(study.receiver_triangles) << " receivers), " << study.leaves << " receiving leaves; both leaf faces "
     << "receive; scoring back end " << study.visibility << ".\n";
  for (const AccuracySkyResult& s : study.skies) {
    const ReferenceResult& r = s.reference;
    const LeafErrorStats& first = s.rows.front().error;
    os << "\n### " << s.sky.label << ": " << s.sky.description << "\n\n";
    os << "E_h = " << fixed(s.global_horizontal_w_m2, 1) << " W/m² (diffuse " << fixed(s.diffuse_horizontal_w_m2, 1)
       << " W/m²), albedo " << s.sky.discretize.albedo << ".\n";
    os << "Reference (ground: " << reference_ground_name(r.ground)
       << "): " << with_commas(r.rays) << " rays, " << with_commas(r.samples) << " samples, up to "
       << s.reference_max_samples << " per triangle side in " << r.rounds << (r.rounds == 1 ? " round, " : " rounds, ")
       << fixed(s.reference_seconds, 1) << " s; largest per-leaf relative standard error "
       << percent(r.max_relative_se) << (r.converged ? "" : " (target not reached)") << ".\n";
    os << "Leaves compared: " << first.compared << "; excluded (reference flux < " << study.exclude_below << " of the median leaf): "
       << first.excluded << ".\n\n";
    os << "| p | m | median | p95 | max | total canopy | rays | trace s | sky s |\n";
    os << "|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const AccuracyRow& row : s.rows)
      os << "| " << row.lights << " | " << row.samples << " | " << percent(row.error.median) << " | "
         << percent(row.error.p95) << " | " << percent(row.error.max) << " | " << percent(row.error.total) << " | "
         << with_commas(row.rays) << " | " << fixed(row.trace_seconds, 2) << " | " << fixed(row.sky_seconds, 2)
         << " |\n";
    if (s.has_isotropic_row) {
      const AccuracyRow& last = s.rows.back();
      const LeafErrorStats& e = s.isotropic_error;
      os << "\nAgainst a reference with the isotropic (Lambertian) ground instead ("
         << with_commas(s.isotropic_reference.rays) << " rays, largest per-leaf relative standard error "
         << percent(s.isotropic_reference.max_relative_se) << "), p = " << last.lights << ", m = " << last.samples
         << " has median " << percent(e.median) << ", p95 " << percent(e.p95) << ", max " << percent(e.max)
         << ", total canopy " << percent(e.total) << ": the cost of the single upward ground light.\n";
    }
  }
  return os.str();
}

std::string accuracy_reading(const AccuracyStudy& study, double median_target, double p95_target) {
  std::ostringstream os;
  os << "\n## Reading\n\nTargets: median ≤ " << percent(median_target) << " and p95 ≤ " << percent(p95_target)
     << " per-leaf relative error.\n\n";
  for (const AccuracySkyResult& s : study.skies) {
    std::vector<int> ms;
    for (const AccuracyRow& r : s.rows)
      if (std::find(ms.begin(), ms.end(), r.samples) == ms.end()) ms.push_back(r.samples);
    os << "- **" << s.sky.label << "**:";
    for (int m : ms) {
      int p_median = 0, p_p95 = 0;
      for (const AccuracyRow& r : s.rows) {
        if (r.samples != m) continue;
        if (!p_median && r.error.median <= median_target) p_median = r.lights;
        if (!p_p95 && r.error.p95 <= p95_target) p_p95 = r.lights;
      }
      os << " m = " << m << ": median from p = " << (p_median ? std::to_string(p_median) : "— (never)")
         << ", p95 from p = " << (p_p95 ? std::to_string(p_p95) : "— (never)") << ";";
    }
    const AccuracyRow* cheapest = nullptr;
    for (const AccuracyRow& r : s.rows)
      if (r.error.median <= median_target && r.error.p95 <= p95_target && (!cheapest || r.rays < cheapest->rays))
        cheapest = &r;
    // How much m matters: the largest spread of the median over m at one p.
    double spread = 0.0;
    int spread_p = 0;
    for (const AccuracyRow& a : s.rows)
      for (const AccuracyRow& b : s.rows)
        if (a.lights == b.lights && b.error.median - a.error.median > spread) {
          spread = b.error.median - a.error.median;
          spread_p = a.lights;
        }
    if (ms.size() > 1)
      os << " across m at one p the median moves by at most " << percent(spread) << " (p = " << spread_p << ");";
    if (cheapest)
      os << " cheapest meeting both: p = " << cheapest->lights << ", m = " << cheapest->samples << " ("
         << with_commas(cheapest->rays) << " rays, " << fixed(cheapest->trace_seconds, 2) << " s; median "
         << percent(cheapest->error.median) << ", p95 " << percent(cheapest->error.p95) << ").\n";
    else
      os << " no row meets both.\n";
  }
  return os.str();
}

std::string score_accuracy_table(const std::string& plant_path, const ScoreOptions& score,
                                 const AccuracyStudyOptions& options) {
  return format_accuracy_table(run_accuracy_study(plant_path, score, options));
}

}  // namespace skyleaf
