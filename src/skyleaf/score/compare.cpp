#include "skyleaf/score/compare.h"

#include "skyleaf/sky/discretize.h"
#include "skyleaf/core/error.h"
#include "skyleaf/score/rank_stats.h"
#include "skyleaf/trace/visibility.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <set>

namespace skyleaf {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::vector<double> irradiances(const std::vector<double>& flux, const std::vector<double>& area) {
  std::vector<double> e(flux.size());
  for (std::size_t i = 0; i < flux.size(); ++i) e[i] = area[i] > 0.0 ? flux[i] / area[i] : 0.0;
  return e;
}

// Per-triangle sum of two traces of the same mesh (flux is linear in the lights).
FluxResult add_flux(FluxResult a, const FluxResult& b) {
  SKYLEAF_CHECK(a.triangles.size() == b.triangles.size());
  for (std::size_t t = 0; t < a.triangles.size(); ++t) {
    TriangleFlux& x = a.triangles[t];
    const TriangleFlux& y = b.triangles[t];
    x.front_w += y.front_w;
    x.back_w += y.back_w;
    x.sun_w += y.sun_w;
    x.sky_w += y.sky_w;
    x.ground_w += y.ground_w;
    x.sun_seen_w_m2 += y.sun_seen_w_m2;
  }
  a.sun_excitance_w_m2 += b.sun_excitance_w_m2;
  a.rays += b.rays;
  a.pairs_skipped += b.pairs_skipped;
  return a;
}

std::vector<double> leaf_column(const std::vector<LeafFlux>& leaves, double LeafFlux::*field) {
  std::vector<double> v;
  v.reserve(leaves.size());
  for (const LeafFlux& l : leaves) v.push_back(l.*field);
  return v;
}

}  // namespace

const char* compare_basis_name(CompareBasis basis) {
  switch (basis) {
    case CompareBasis::kDiffuseOnly: return "diffuse-only";
    case CompareBasis::kKeepSun: return "keep-sun";
    case CompareBasis::kGlobal: return "global";
  }
  return "?";
}

const char* compare_basis_description(CompareBasis basis) {
  switch (basis) {
    case CompareBasis::kDiffuseOnly:
      return "diffuse light only: the reference's sky lights against baseline lights of the same diffuse horizontal "
             "irradiance; no sun and no ground light on either side";
    case CompareBasis::kKeepSun:
      return "the baseline replaces the reference's diffuse sky lights (same diffuse horizontal irradiance) and keeps "
             "its sun and ground lights unchanged: only the diffuse part differs";
    case CompareBasis::kGlobal:
      return "the baseline replaces the reference's sky and sun lights (same global horizontal irradiance, the sun "
             "spread over the baseline's lights) and keeps its ground light unchanged";
  }
  return "?";
}

void validate(const CompareOptions& o) {
  if (o.baselines.empty()) throw InputError("give at least one --baseline (e.g. uniform:9)");
  std::set<std::string> seen;
  for (const BaselineSpec& b : o.baselines)
    if (!seen.insert(b.name()).second) throw InputError("--baseline " + b.name() + " is given twice");
  if (!(o.top_share > 0.0 && o.top_share <= 1.0)) throw InputError("the top share must be in (0, 1]");
  if (!(o.rank_move_share > 0.0 && o.rank_move_share <= 1.0)) throw InputError("the rank-move share must be in (0, 1]");
}

double relative_difference(double reference, double baseline) {
  return reference > 0.0 ? (baseline - reference) / reference : kNaN;
}

LeafComparisonStats compare_leaf_values(const std::vector<double>& ref, const std::vector<double>& base,
                                        const std::vector<double>& area, double top_share, double rank_move_share) {
  SKYLEAF_CHECK(ref.size() == base.size() && ref.size() == area.size());
  LeafComparisonStats s;
  s.leaves = ref.size();
  std::vector<double> abs_rel;
  std::size_t over = 0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    s.reference_total_w += ref[i];
    s.baseline_total_w += base[i];
    const double r = relative_difference(ref[i], base[i]);
    if (std::isnan(r)) continue;
    abs_rel.push_back(std::abs(r));
    over += r > 0.0;
  }
  s.leaves_compared = abs_rel.size();
  s.total_relative_difference = relative_difference(s.reference_total_w, s.baseline_total_w);
  s.median_abs_relative = percentile(abs_rel, 0.5);
  s.p95_abs_relative = percentile(abs_rel, 0.95);
  s.max_abs_relative = abs_rel.empty() ? kNaN : percentile(abs_rel, 1.0);
  s.share_over_scored = abs_rel.empty() ? kNaN : static_cast<double>(over) / static_cast<double>(abs_rel.size());
  // Ranks by irradiance, not flux: flux ranks mostly sort leaves by size, which no sky
  // changes, and would make every baseline look good.
  const std::vector<double> er = irradiances(ref, area), eb = irradiances(base, area);
  s.spearman = spearman(er, eb);
  s.rank_move_threshold = rank_move_share * static_cast<double>(s.leaves);
  s.share_rank_moved = share_moved(average_ranks(er), average_ranks(eb), s.rank_move_threshold);
  s.top_k = top_count(s.leaves, top_share);
  s.top_overlap = top_k_overlap(er, eb, s.top_k);
  return s;
}

ReferenceBudget reference_budget(const std::vector<Light>& lights) {
  ReferenceBudget b;
  b.diffuse_horizontal = horizontal_irradiance(lights, LightKind::kSky);
  b.direct_horizontal = horizontal_irradiance(lights, LightKind::kSun);
  for (const Light& l : lights) {
    switch (l.kind) {
      case LightKind::kSky: ++b.sky_lights; break;
      case LightKind::kSun: ++b.sun_lights; break;
      case LightKind::kGround:
        ++b.ground_lights;
        b.ground_excitance += l.excitance;
        break;
    }
  }
  return b;
}

std::vector<Light> kept_lights(const std::vector<Light>& reference, CompareBasis basis) {
  std::vector<Light> kept;
  for (const Light& l : reference) {
    const bool keep = (basis == CompareBasis::kKeepSun && l.kind != LightKind::kSky) ||
                      (basis == CompareBasis::kGlobal && l.kind == LightKind::kGround);
    if (keep) kept.push_back(l);
  }
  return kept;
}

std::vector<Light> replaced_lights(const std::vector<Light>& reference, CompareBasis basis) {
  std::vector<Light> replaced;
  for (const Light& l : reference)
    if (l.kind == LightKind::kSky || (basis == CompareBasis::kGlobal && l.kind == LightKind::kSun))
      replaced.push_back(l);
  return replaced;
}

std::vector<Light> baseline_sky(const BaselineSpec& spec, const std::vector<Light>& reference, CompareBasis basis) {
  const std::vector<Light> replaced = replaced_lights(reference, basis);
  double horizontal = 0.0;
  for (const Light& l : replaced) horizontal += l.excitance * std::max(0.0, l.direction.z);
  if (!(horizontal > 0.0))
    throw InputError(std::string("the reference sky carries no ") +
                     (basis == CompareBasis::kGlobal ? "horizontal irradiance from above" : "diffuse light") +
                     " (its sky lights' horizontal irradiance is 0): there is nothing for a baseline to spread");
  std::vector<Light> lights = baseline_lights(spec, horizontal);
  int id = static_cast<int>(lights.size());
  for (Light l : kept_lights(reference, basis)) {
    l.id = id++;
    lights.push_back(l);
  }
  return lights;
}

PlantComparison compare_mesh(Mesh mesh, std::vector<uint8_t> receiver, const std::vector<Light>& sky,
                             const VisibilityQuery& visibility, const CompareOptions& options,
                             const FluxProgress& progress) {
  validate(options);
  PlantComparison c;
  c.mesh = std::move(mesh);
  c.receiver = std::move(receiver);
  for (uint8_t r : c.receiver) c.receiver_triangles += r;
  c.basis = options.basis;
  c.budget = reference_budget(sky);
  c.visibility = visibility.name();

  // Every baseline sky first, so that an empty reference fails before any ray is cast.
  std::vector<std::vector<Light>> baseline_skies;
  for (const BaselineSpec& spec : options.baselines) baseline_skies.push_back(baseline_sky(spec, sky, options.basis));
  const std::vector<Light> kept = kept_lights(sky, options.basis);
  const std::vector<Light> replaced = replaced_lights(sky, options.basis);
  c.reference_lights = replaced;
  c.reference_lights.insert(c.reference_lights.end(), kept.begin(), kept.end());

  // Progress over all traces together: lights done of lights in all.
  std::size_t total = replaced.size() + kept.size(), done = 0;
  for (const BaselineSpec& spec : options.baselines) total += static_cast<std::size_t>(spec.lights);
  auto trace = [&](const std::vector<Light>& lights) {
    const std::size_t offset = done;
    FluxResult r = compute_flux(c.mesh, c.receiver, lights, visibility, options.score.flux,
                                [&](std::size_t d, std::size_t) {
                                  if (progress) progress(offset + d, total);
                                });
    done += lights.size();
    return r;
  };

  auto t0 = std::chrono::steady_clock::now();
  const FluxResult kept_flux = trace(kept);
  c.reference_flux = add_flux(trace(replaced), kept_flux);
  c.rays = c.reference_flux.rays;
  std::vector<FluxResult> baseline_flux;
  for (std::size_t b = 0; b < options.baselines.size(); ++b) {
    const std::vector<Light>& all = baseline_skies[b];
    const std::vector<Light> own(all.begin(), all.begin() + options.baselines[b].lights);
    baseline_flux.push_back(add_flux(trace(own), kept_flux));
    c.rays += baseline_flux.back().rays - kept_flux.rays;  // the kept lights were traced once
  }
  c.seconds.trace = seconds_since(t0);

  t0 = std::chrono::steady_clock::now();
  c.reference = leaf_fluxes(c.mesh, c.reference_flux, c.receiver);
  const std::vector<double> ref_flux = leaf_column(c.reference, &LeafFlux::flux_w);
  const std::vector<double> area = leaf_column(c.reference, &LeafFlux::leaf_area_m2);
  c.reference_ranks = average_ranks(irradiances(ref_flux, area));
  for (std::size_t b = 0; b < options.baselines.size(); ++b) {
    BaselineComparison bc;
    bc.spec = options.baselines[b];
    bc.lights = baseline_skies[b];
    bc.horizontal = horizontal_irradiance(bc.lights, LightKind::kSky);
    bc.flux = std::move(baseline_flux[b]);
    bc.leaves = leaf_fluxes(c.mesh, bc.flux, c.receiver);
    SKYLEAF_CHECK(bc.leaves.size() == c.reference.size());
    const std::vector<double> base_flux = leaf_column(bc.leaves, &LeafFlux::flux_w);
    for (std::size_t i = 0; i < ref_flux.size(); ++i) bc.relative.push_back(relative_difference(ref_flux[i], base_flux[i]));
    bc.ranks = average_ranks(irradiances(base_flux, area));
    bc.stats = compare_leaf_values(ref_flux, base_flux, area, options.top_share, options.rank_move_share);
    c.baselines.push_back(std::move(bc));
  }
  c.seconds.aggregate = seconds_since(t0);
  return c;
}

PlantComparison compare_plant(const std::string& path, const SkySource& sky, const CompareOptions& options,
                              const FluxProgress& progress) {
  validate(options);
  // Fail on an empty reference before the (possibly long) load.
  for (const BaselineSpec& spec : options.baselines) (void)baseline_sky(spec, sky.lights, options.basis);
  auto t0 = std::chrono::steady_clock::now();
  MeshLoadReport report;
  Mesh mesh = load_mesh(path, options.score.load, &report);
  std::vector<uint8_t> receiver = select_receivers(mesh, options.score.receivers);
  const double load = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  const EmbreeScene scene(mesh);
  const double bvh = seconds_since(t0);
  PlantComparison c = compare_mesh(std::move(mesh), std::move(receiver), sky.lights, scene, options, progress);
  c.plant_path = path;
  c.report = std::move(report);
  c.seconds.load = load;
  c.seconds.bvh = bvh;
  return c;
}

}  // namespace skyleaf
